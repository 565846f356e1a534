#pragma once
// Internal: the two rules every search applies at a breakpoint b of the tables
// (RootLocusOptions::breakpoints, a subsonic source's acoustic resonances; docs/compressible.md
// §9): the grid's sample beside b, and the gap around b inside which no table is asked for.
#include <cmath>
#include <limits>
#include <vector>

#include "bladerow/flutter/k_grid.hpp"

namespace bladerow::detail {

/// The grid's point beside b: b (1 - kBreakpointOffset) (make_k_grid; the tail certificate's
/// and the cusp-side screen's samples are the same point).
inline double point_beside(double b) {
  return b * (1.0 - kBreakpointOffset);
}

/// Relative distance kept between an evaluated k and a breakpoint: a subsonic source refuses
/// a k on an acoustic resonance (AcousticResonanceError, |beta - beta_res| < 1e-9 rad; beta_res
/// is proportional to k, so 1e-7 relative is >= 1e-9 rad for every resonant angle above
/// 0.01 rad).
constexpr double kBreakpointGap = 1e-7;

/// The breakpoint within kBreakpointGap (relative) of k, or NaN.
inline double breakpoint_near(double k, const std::vector<double>& breakpoints) {
  for (const double p : breakpoints) {
    if (std::abs(k - p) <= kBreakpointGap * p * (1.0 + 1e-9)) return p;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace bladerow::detail
