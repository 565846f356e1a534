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

/// The point between k_lo and k_hi that bisects the step in the grid's own measure:
/// sqrt(k_lo k_hi) (Logarithmic) or (k_lo + k_hi)/2 (Linear).
double k_midpoint(double k_lo, double k_hi, KSpacing spacing);

}  // namespace bladerow
