#pragma once
// Whitehead's incompressible flat-plate cascade theory: motion and wake coefficients.
// See cascade_geometry.hpp and coefficients.hpp for every convention; docs/aero.md for the
// derivation of the method.
#include <vector>

#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/aero/coefficients.hpp"

namespace bladerow {

struct AeroOptions {
  /// Number of pressure modes (= collocation points) on the reference blade.
  /// 0 picks the default resolution from the geometry and k (converged to ~1e-10).
  int terms = 0;

  /// Throws std::invalid_argument if terms is negative or absurdly large.
  void validate() const;
};

/// Six coefficients of Kaza & Kielb eq. (9) for one (k, beta).
///   k      reduced frequency omega b / V, > 0, finite
///   beta   interblade phase angle [rad], any finite value (2 pi periodic)
///   elastic_axis   a, semichords aft of mid-chord (finite)
/// Throws std::invalid_argument naming the parameter on bad input.
AeroCoefficients cascade_coefficients(const CascadeGeometry& geometry, double k, double beta,
                                      double elastic_axis, const AeroOptions& options = {});

/// Coefficients for beta_r = 2 pi r / N, r = 0 .. N-1 (N >= 1): the per-r table the
/// blade-row solvers consume. The beta-independent terms (the isolated blade's upstream
/// functional, the far-field tail, the near-region phase factors) are computed once for all r.
/// For many k on one row, see aero_interpolant.hpp.
std::vector<AeroCoefficients> cascade_coefficients_all(const CascadeGeometry& geometry, double k,
                                                       int blades, double elastic_axis,
                                                       const AeroOptions& options = {});

/// Purely steady cascade (no shed wake, cotangent kernel, V = vector-mean velocity):
/// lift per unit pitch angle per (1/2 rho V^2 c). At zero stagger this is
/// 4 (s/c) tanh(pi c / (2 s)) (closed form).
double steady_lift_slope(const CascadeGeometry& geometry, const AeroOptions& options = {});

}  // namespace bladerow
