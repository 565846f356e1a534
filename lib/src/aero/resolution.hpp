#pragma once
// detail: the chordwise resolution (number of pressure modes M) and the input checks shared by
// the fast path, the dense reference and the interpolant.
#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/aero/whitehead.hpp"

namespace bladerow::detail {

/// Default number of pressure modes. The solution is analytic in a strip around the chord whose
/// half-width is the normal distance to the neighbouring blades, h = s cos(xi) (semichords); its
/// Chebyshev coefficients then fall like rho^-n with rho = h + sqrt(1 + h^2) (Bernstein ellipse
/// through the nearest singularity). 18/ln(rho) modes reach ~1e-12 (measured in
/// tests/aero/test_convergence.cpp); large k adds oscillation (+ 2k).
int default_terms(double gap_semichords, double stagger, double k);

/// options.terms if set, else default_terms.
int resolve_terms(const AeroOptions& options, double gap_semichords, double stagger, double k);

/// Validates geometry, options, k, beta (finite) and the elastic axis against the admissible
/// domain (bladerow/aero/admissible_domain.hpp; k_max > 0: the range [k, k_max] of one
/// discretisation, as AeroInterpolant); throws std::invalid_argument naming the parameter.
void check_cascade_input(const CascadeGeometry& geometry, double k, double beta,
                         double elastic_axis, const AeroOptions& options, double k_max = 0.0);

}  // namespace bladerow::detail
