#pragma once
// Internal: the root-locus tracer shared by compute_root_locus and find_flutter.
//
// Branches are tracked within each group of the spectral model (spectral_model.hpp): groups
// are exactly decoupled, so a branch never leaves its group, and matching a group of n modes
// costs O(n^3) instead of O((N d)^3) for the whole row. The k steps are common to all groups
// (one aerodynamic table per k); a step is halved when any group's match is ambiguous
// (branch_tracking.hpp). Global branch ids: at k_max every mode of every group, least stable
// first (mu_bar descending, then nu_bar descending).
#include <functional>
#include <vector>

#include "bladerow/flutter/root_locus.hpp"
#include "flutter/mode_set.hpp"

namespace bladerow::detail {

/// Called for every accepted step and every group, both sets in branch order (ids[i] = the
/// global branch id of mode i), higher k first.
using StepCallback = std::function<void(const ModeSet& higher_k, const ModeSet& lower_k,
                                        const std::vector<int>& ids)>;

struct LocusTrace {
  RootLocus locus;
  std::vector<std::vector<int>> ids;  ///< ids[g][i]: global branch id of group g's mode i
  std::vector<int> group_sizes;       ///< modes per group
  bool stopped = false;               ///< `stop` ended the trace above k_min
};

/// Asked after each grid point is reached (its k): true ends the trace there.
using StopRule = std::function<bool(double k)>;

/// Traces the locus (root_locus.hpp), calling on_step (if set) for every accepted step.
/// Options and row must be valid. Cost counters accumulate into `counters`.
///
/// stability_only (the flutter search): a step is halved only for ambiguities that can change
/// which eigenvalues have mu_bar > 0 along a branch, i.e. where the branch's previous mu_bar or
/// one of the new eigenvalues it could be confused with (within twice the matched distance of
/// its prediction) lies on the other side of mu_bar = 0 from the matched one. Two stable (or
/// two unstable) branches may then exchange identities within a step: the brackets (sign
/// changes along branches) are the same, the branch numbering of the locus is not continuous
/// there. compute_root_locus keeps every branch continuous (false).
///
/// stop (if set) is asked at every grid point reached; when it returns true the trace ends
/// there (LocusTrace::stopped; the locus then covers [k, k_max] only).
LocusTrace trace_locus(const SpectralModel& model, AeroCache& aero, const RootLocusOptions& options,
                       const StepCallback& on_step, SolveCounters& counters,
                       bool stability_only = false, const StopRule& stop = {});

}  // namespace bladerow::detail
