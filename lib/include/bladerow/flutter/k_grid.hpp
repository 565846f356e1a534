#pragma once
// The initial reduced-frequency grid of a root locus.
//
// Low k = high speed (V/(b omega0) = nu_bar / k, eq. 13) and the eigenvalues move like 1/k^2
// there, so logarithmic spacing (equal steps in ln k) is the default.
#include <string>
#include <vector>

namespace bladerow {

enum class KSpacing { Logarithmic, Linear };

/// "logarithmic", "linear".
std::string ToString(KSpacing spacing);
/// Inverse of ToString ("log" is accepted too); throws std::invalid_argument listing the names.
KSpacing KSpacingFromString(const std::string& name);

/// `points` >= 2 values from k_min to k_max inclusive (0 < k_min < k_max, finite), ascending.
/// The end points are exact. Throws std::invalid_argument naming the argument.
std::vector<double> make_k_grid(double k_min, double k_max, int points,
                                KSpacing spacing = KSpacing::Logarithmic);

/// Relative offset of the grid point beside a breakpoint: b (1 - offset).
constexpr double kBreakpointOffset = 1e-6;

/// make_k_grid(k_min, k_max, points, spacing) plus, for every breakpoint b with
/// k_min < b < k_max, the point b (1 - kBreakpointOffset) when it lies inside the range, merged
/// ascending (a point within 1e-12 relative of one already there is dropped). Breakpoints are
/// the k where the tables are not smooth in k — a subsonic source's acoustic resonances
/// (aero/subsonic_source.hpp row_resonant_frequencies), where a coefficient has a square-root
/// cusp l_res + C_-/+ sqrt(|k - b|) (continuous, the same l_res from both sides) and mu_bar of a
/// branch its extreme: the locus's step rule assumes smooth tables between grid points, which
/// holds on each side of a cusp but not across it. The point beside b samples the cusp's tip to
/// O(|C| sqrt(1e-6)); the step from it to the next point up then holds the tip at its lower end
/// and one monotone side of the cusp, as the step from b (1 + 1e-6) would (within the same
/// O(|C| sqrt(1e-6))), so one point per breakpoint serves both sides (docs/compressible.md §9).
/// Throws std::invalid_argument as make_k_grid, or naming `breakpoints` for a non-finite value.
std::vector<double> make_k_grid(double k_min, double k_max, int points, KSpacing spacing,
                                const std::vector<double>& breakpoints);

/// The point between k_lo and k_hi that bisects the step in the grid's own measure:
/// sqrt(k_lo k_hi) (Logarithmic) or (k_lo + k_hi)/2 (Linear).
double k_midpoint(double k_lo, double k_hi, KSpacing spacing);

}  // namespace bladerow
