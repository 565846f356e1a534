#pragma once
// The outcome of a flutter search (flutter_search.hpp). These are results, not errors:
// misuse (bad options, an invalid row) throws std::invalid_argument instead.
#include <string>

namespace bladerow {

enum class FlutterStatus {
  /// A branch crosses mu_bar = 0 from stable to unstable as k decreases (speed increases);
  /// the critical crossing (lowest V_F/(b omega0)) is refined to tolerance.
  Flutter,
  /// No branch crosses mu_bar = 0 and every branch is stable at every k of the range:
  /// "stable over k in [k_min, k_max]".
  StableOverRange,
  /// Some branch is already unstable at k_max, the lowest speed of the range: the flutter
  /// speed lies below the range (crossings inside the range are still reported).
  UnstableAtKMax,
  /// No crossing, but some branch is unstable over the whole range (it never restabilises).
  UnstableOverRange,
  /// The critical crossing was bracketed but not refined to tolerance (see the crossing).
  NotConverged,
};

/// "flutter", "stable-over-range", "unstable-at-k-max", "unstable-over-range",
/// "not-converged".
std::string ToString(FlutterStatus status);
/// Inverse of ToString; throws std::invalid_argument listing the admissible names.
FlutterStatus FlutterStatusFromString(const std::string& name);

/// Direction of a crossing as k DECREASES (the speed increases along the branch):
/// Onset: mu_bar goes from <= 0 to > 0 (the branch becomes unstable); Recovery: back to <= 0.
enum class CrossingDirection { Onset, Recovery };

/// "onset", "recovery".
std::string ToString(CrossingDirection direction);
CrossingDirection CrossingDirectionFromString(const std::string& name);

}  // namespace bladerow
