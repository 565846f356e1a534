#include "bladerow/aero/whitehead.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "aero/cascade_phase.hpp"
#include "aero/cascade_pressure.hpp"
#include "aero/resolution.hpp"
#include "aero/upstream_rule.hpp"
#include "bladerow/aero/admissible_domain.hpp"

namespace bladerow {

namespace {

// The beta-independent terms of the last (k, grid, near rule) per thread: a sweep over beta at
// fixed k that calls cascade_coefficients once per beta reuses them.
const detail::FrequencyTerms& frequency_terms(const detail::CollocationGrid& grid,
                                              const detail::UpstreamRule& rule, double k) {
  thread_local std::unique_ptr<detail::FrequencyTerms> last;
  if (!last || last->k() != k || last->terms() != grid.M || last->near_nodes() != rule.size() ||
      last->near_start() != rule.X) {
    last = std::make_unique<detail::FrequencyTerms>(grid, rule, k);
  }
  return *last;
}

}  // namespace

void AeroOptions::validate() const {
  if (terms < 0 || terms > 512 || (terms > 0 && terms < 4)) {
    std::ostringstream os;
    os << "AeroOptions.terms must be 0 (automatic) or in [4, 512] (got " << terms << ")";
    throw std::invalid_argument(os.str());
  }
}

AeroCoefficients cascade_coefficients(const CascadeGeometry& geometry, double k, double beta,
                                      double elastic_axis, const AeroOptions& options) {
  detail::check_cascade_input(geometry, k, beta, elastic_axis, options);
  const double s = 2.0 * geometry.gap_chord;  // gap in semichords
  const int M = detail::resolve_terms(options, s, geometry.stagger, k);
  const detail::CollocationGrid& grid = detail::collocation_grid(M);
  const detail::UpstreamRule rule = detail::upstream_rule(s, geometry.stagger, k);
  const detail::FrequencyTerms& terms = frequency_terms(grid, rule, k);
  const detail::CascadePhase phase(grid, detail::RowKernel(s, geometry.stagger, beta), rule);
  return detail::coefficients_from_forces(phase.forces(terms), k, elastic_axis);
}

std::vector<AeroCoefficients> cascade_coefficients_all(const CascadeGeometry& geometry, double k,
                                                       int blades, double elastic_axis,
                                                       const AeroOptions& options) {
  if (blades < 1) {
    std::ostringstream os;
    os << "blades (N) must be >= 1 (got " << blades << ")";
    throw std::invalid_argument(os.str());
  }
  require_domain(check_blades_domain(blades));
  detail::check_cascade_input(geometry, k, 0.0, elastic_axis, options);
  const double s = 2.0 * geometry.gap_chord;
  const int M = detail::resolve_terms(options, s, geometry.stagger, k);
  const detail::CollocationGrid& grid = detail::collocation_grid(M);
  const detail::UpstreamRule rule = detail::upstream_rule(s, geometry.stagger, k);
  const detail::FrequencyTerms& terms = frequency_terms(grid, rule, k);
  std::vector<AeroCoefficients> out(blades);
  detail::for_each_row_phase(
      grid, s, geometry.stagger, blades, rule, [&](int r, const detail::CascadePhase& phase) {
        out[r] = detail::coefficients_from_forces(phase.forces(terms), k, elastic_axis);
      });
  return out;
}

double steady_lift_slope(const CascadeGeometry& geometry, const AeroOptions& options) {
  geometry.validate();
  options.validate();
  require_domain(check_geometry_domain(geometry));
  const double s = 2.0 * geometry.gap_chord;
  const int M = detail::resolve_terms(options, s, geometry.stagger, 0.0);
  const detail::CollocationGrid& grid = detail::collocation_grid(M);
  const detail::RowKernel kernel(s, geometry.stagger, 0.0);
  // The cotangent (symmetric) row sum is the beta -> 0+ kernel minus the constant
  // (i/2) sin(xi)/s (f_0 - pi cot(pi z) = -i pi); it is real, and imposes the vector-mean flow.
  Eigen::MatrixXcd B = detail::steady_row_operator(grid, kernel);
  B.array() -= detail::cdouble(0.0, 0.5 * std::sin(geometry.stagger) / s) * (M_PI / M);
  const Eigen::VectorXcd q = B.partialPivLu().solve(Eigen::VectorXcd::Constant(M, -1.0));
  // Lift per unit pitch per (1/2 rho V^2 c) = int p dx (c = 2b).
  return (M_PI / M * q.sum()).real();
}

}  // namespace bladerow
