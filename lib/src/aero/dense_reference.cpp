#include "aero/dense_reference.hpp"

#include <cmath>

#include "aero/cascade_phase.hpp"
#include "aero/cascade_pressure.hpp"
#include "aero/resolution.hpp"

namespace bladerow::detail {

AeroCoefficients dense_cascade_coefficients(const CascadeGeometry& geometry, double k, double beta,
                                            double elastic_axis, const AeroOptions& options) {
  check_cascade_input(geometry, k, beta, elastic_axis, options);
  const double s = 2.0 * geometry.gap_chord;  // gap in semichords
  const int M = resolve_terms(options, s, geometry.stagger, k);
  const CollocationGrid& grid = collocation_grid(M);
  const RowKernel kernel(s, geometry.stagger, beta);
  const Eigen::MatrixXcd q = solve_cascade_pressure(grid, kernel, k);
  // Force integrals (exact on the grid): F = int p dx, X = int p x dx.
  const double w = M_PI / M;
  CanonicalForces forces;
  for (int c = 0; c < 3; ++c) {
    forces.F(c) = w * q.col(c).sum();
    forces.X(c) = w * (q.col(c).array() * grid.x.array()).sum();
  }
  return coefficients_from_forces(forces, k, elastic_axis);
}

}  // namespace bladerow::detail
