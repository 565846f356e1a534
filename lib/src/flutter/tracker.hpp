#pragma once
// Internal: the root-locus tracer shared by compute_root_locus and find_flutter.
#include <functional>

#include "bladerow/flutter/root_locus.hpp"
#include "flutter/mode_set.hpp"

namespace bladerow::detail {

/// Called for every accepted step, both sets in branch order, higher k first.
using StepCallback = std::function<void(const ModeSet& higher_k, const ModeSet& lower_k)>;

/// Traces the locus (root_locus.hpp), calling on_step (if set) for every accepted step.
/// Options and row must be valid. Cost counters accumulate into `counters`.
RootLocus trace_locus(const BladeRow& row, AeroCache& aero, const RootLocusOptions& options,
                      const StepCallback& on_step, SolveCounters& counters);

}  // namespace bladerow::detail
