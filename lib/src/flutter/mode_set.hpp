#pragma once
// Internal: the per-group eigen-solutions (spectral_model.hpp) in the form the branch tracker
// consumes, and the running cost counters of one search.
#include <vector>

#include "bladerow/flutter/aero_cache.hpp"
#include "flutter/spectral_model.hpp"

namespace bladerow::detail {

/// Running cost counters of one search.
struct SolveCounters {
  int eigen_solves = 0;  ///< whole-row solves (every group at one k) and single-group solves
  int local_solves = 0;  ///< single-branch continuations (crossing_refinement.hpp)
  int value_solves = 0;  ///< eigenvalue-only solves (critical_scan.hpp), also in eigen_solves
  double eigen_seconds = 0.0;
};

/// Every group at k with the cached table; throws std::runtime_error when a group returns no
/// modes or (expected non-empty) a mode count other than expected[g].
std::vector<ModeSet> solve_row(const SpectralModel& model, AeroCache& aero, double k,
                               const std::vector<int>& expected, SolveCounters& counters);

/// One group at k with that k's table (the refinement's trial points), with the same checks.
ModeSet solve_group(const SpectralModel& model, const AeroTable& table, int group, double k,
                    int expected, SolveCounters& counters);

/// The same set with its modes in the order `order` (order[b] = index of branch b's mode).
ModeSet reorder(ModeSet set, const std::vector<int>& order);

}  // namespace bladerow::detail
