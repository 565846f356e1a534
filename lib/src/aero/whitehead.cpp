#include "bladerow/aero/whitehead.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "aero/cascade_pressure.hpp"

namespace bladerow {

namespace {

using detail::cdouble;

void require_finite(double v, const char* name) {
  if (!std::isfinite(v)) {
    std::ostringstream os;
    os << name << " must be finite (got " << v << ")";
    throw std::invalid_argument(os.str());
  }
}

// Default number of pressure modes. The solution is analytic in a strip around the chord whose
// half-width is the normal distance to the neighbouring blades, h = s cos(xi) (semichords); its
// Chebyshev coefficients then fall like rho^-n with rho = h + sqrt(1 + h^2) (Bernstein ellipse
// through the nearest singularity). kModeFactor/ln(rho) modes reach ~1e-12 (measured in
// tests/aero/test_convergence.cpp); large k adds oscillation.
constexpr double kModeFactor = 18.0;
int default_terms(double gap_semichords, double stagger, double k) {
  const double h = gap_semichords * std::cos(stagger);
  const double rho = h + std::sqrt(1.0 + h * h);
  const double n = std::max(kModeFactor / std::log(rho), 16.0) + 2.0 * k;
  return std::clamp(static_cast<int>(std::ceil(n)), 16, 256);
}

int resolve_terms(const AeroOptions& options, double gap_semichords, double stagger, double k) {
  return options.terms > 0 ? options.terms : default_terms(gap_semichords, stagger, k);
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
  geometry.validate();
  options.validate();
  require_finite(k, "k (reduced frequency)");
  if (k <= 0.0) {
    std::ostringstream os;
    os << "k (reduced frequency) must be > 0 (got " << k << ")";
    throw std::invalid_argument(os.str());
  }
  require_finite(beta, "beta (interblade phase angle)");
  require_finite(elastic_axis, "elastic_axis (a)");

  const double s = 2.0 * geometry.gap_chord;  // gap in semichords
  const int M = resolve_terms(options, s, geometry.stagger, k);
  const detail::CollocationGrid& grid = detail::collocation_grid(M);
  const detail::RowKernel kernel(s, geometry.stagger, beta);
  const Eigen::MatrixXcd q = detail::solve_cascade_pressure(grid, kernel, k);

  // Force integrals (exact on the grid): F = int p dx, X = int p x dx.
  const double w = M_PI / M;
  Eigen::Vector3cd F, Xm;
  for (int c = 0; c < 3; ++c) {
    F(c) = w * q.col(c).sum();
    Xm(c) = w * (q.col(c).array() * grid.x.array()).sum();
  }
  // Lift = rho V^2 b int p dx (up), moment about a = -rho V^2 b^2 int p (x - a) dx (nose up);
  // eq. (8): l = -(1/(pi k^2)) int p [1 or (x - a)] dx per unit h/b, alpha, w/V.
  // Pitch about a = pitch about mid-chord plus a downward heave of -a alpha at mid-chord.
  const double a = elastic_axis;
  const cdouble F_h = F(0), X_h = Xm(0);
  const cdouble F_a = F(1) - a * F(0), X_a = Xm(1) - a * Xm(0);
  const cdouble F_w = F(2), X_w = Xm(2);
  const double scale = -1.0 / (M_PI * k * k);
  AeroCoefficients out;
  out.motion(0, 0) = scale * F_h;
  out.motion(0, 1) = scale * F_a;
  out.motion(1, 0) = scale * (X_h - a * F_h);
  out.motion(1, 1) = scale * (X_a - a * F_a);
  out.wake(0) = scale * F_w;
  out.wake(1) = scale * (X_w - a * F_w);
  return out;
}

std::vector<AeroCoefficients> cascade_coefficients_all(const CascadeGeometry& geometry, double k,
                                                       int blades, double elastic_axis,
                                                       const AeroOptions& options) {
  if (blades < 1) {
    std::ostringstream os;
    os << "blades (N) must be >= 1 (got " << blades << ")";
    throw std::invalid_argument(os.str());
  }
  std::vector<AeroCoefficients> out;
  out.reserve(blades);
  for (int r = 0; r < blades; ++r) {
    out.push_back(
        cascade_coefficients(geometry, k, 2.0 * M_PI * r / blades, elastic_axis, options));
  }
  return out;
}

double steady_lift_slope(const CascadeGeometry& geometry, const AeroOptions& options) {
  geometry.validate();
  options.validate();
  const double s = 2.0 * geometry.gap_chord;
  const int M = resolve_terms(options, s, geometry.stagger, 0.0);
  const detail::CollocationGrid& grid = detail::collocation_grid(M);
  const detail::RowKernel kernel(s, geometry.stagger, 0.0);
  // The cotangent (symmetric) row sum is the beta -> 0+ kernel minus the constant
  // (i/2) sin(xi)/s (f_0 - pi cot(pi z) = -i pi); it is real, and imposes the vector-mean flow.
  Eigen::MatrixXcd B = detail::steady_row_operator(grid, kernel);
  B.array() -= cdouble(0.0, 0.5 * std::sin(geometry.stagger) / s) * (M_PI / M);
  const Eigen::VectorXcd q = B.partialPivLu().solve(Eigen::VectorXcd::Constant(M, -1.0));
  // Lift per unit pitch per (1/2 rho V^2 c) = int p dx (c = 2b).
  return (M_PI / M * q.sum()).real();
}

}  // namespace bladerow
