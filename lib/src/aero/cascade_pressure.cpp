#include "aero/cascade_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "aero/exp_integral.hpp"
#include "aero/gauss_legendre.hpp"
#include "aero/isolated_upstream.hpp"

namespace bladerow::detail {

namespace {
constexpr double kPi = M_PI;
const cdouble kI(0.0, 1.0);
}  // namespace

// (A RowKernel member, defined here beside its one user, upstream_functional.)
void RowKernel::far_upstream_block(double X, const double* sources, int n_sources, double k,
                                   Eigen::VectorXcd& out) const {
  // As far_upstream_integral, with lambda_m = lambda_0 + m (2 pi i/d), mu_m = mu_0 - m (2 pi i/
  // conj d): e^{lambda_m (X - x')} = e^{lambda_0 (X - x')} (e^{2 pi i (X - x')/d})^m.
  out.resize(n_sources);
  const cdouble ik(0.0, k);
  const cdouble step_l = 2.0 * kPi * kI / d_, step_m = -2.0 * kPi * kI / dbar_;
  const cdouble lam0 = kI * beta_ / d_, mu0 = kI * beta_ / dbar_;
  const cdouble eikx = std::exp(ik * X);
  for (int q = 0; q < n_sources; ++q) {
    const double D = X - sources[q];
    const cdouble rl = std::exp(step_l * D), rm = std::exp(step_m * D);
    const double decay = std::abs(rl);  // |e^{2 pi i D/d}| = e^{-2 pi |D| cos(xi)/s}
    cdouble el = std::exp(lam0 * D), em = std::exp(mu0 * D) * rm;
    cdouble series = el / ((ik + lam0) * d_);
    double bound = 1.0;
    for (int m = 1; m < 100000; ++m) {
      el *= rl;
      const cdouble lam = lam0 + static_cast<double>(m) * step_l;
      const cdouble mu = mu0 + static_cast<double>(m) * step_m;
      const cdouble t = el / ((ik + lam) * d_) - em / ((ik + mu) * dbar_);
      series += t;
      em *= rm;
      bound *= decay;
      if (bound < 1e-18 || std::abs(t) < 1e-17 * std::abs(series)) break;
    }
    const cdouble tail =
        std::exp(ik * sources[q]) * exp_integral_e1_imag(k * (sources[q] - X)) / (2.0 * kPi);
    out(q) = 0.5 * kI * eikx * series - tail;
  }
}

Eigen::MatrixXcd steady_row_operator(const CollocationGrid& grid, const RowKernel& kernel) {
  const int M = grid.M;
  Eigen::MatrixXcd K;
  kernel.regular_block(grid.x.data(), M, grid.x.data(), M, K);
  // Midpoint rule in theta; dx = sin(theta) dtheta is inside the nodal unknowns q.
  return grid.isolated_steady.cast<cdouble>() + (M_PI / M) * K;
}

Eigen::VectorXcd upstream_functional(const CollocationGrid& grid, const RowKernel& kernel,
                                     double k) {
  const int M = grid.M;
  // Isolated part: Glauert-basis functional -> nodal weights via T^T u = U_glauert.
  // It depends on (k, M) only: remember the last one per thread (a sweep over beta at fixed k,
  // as cascade_coefficients_all does, reuses it).
  thread_local double cached_k = -1.0;
  thread_local int cached_M = 0;
  thread_local Eigen::VectorXcd cached_u;
  if (cached_k != k || cached_M != M) {
    const std::vector<cdouble> Ug = isolated_upstream_functional(k, M);
    Eigen::VectorXcd ug(M);
    for (int l = 0; l < M; ++l) ug(l) = Ug[l];
    cached_u = grid.transposed_lu.solve(ug);
    cached_k = k;
    cached_M = M;
  }
  Eigen::VectorXcd u = cached_u;

  // Regular part: U_reg[p] = int p(x') Q(x') dx' = (pi/M) sum_q q_q Q(x_q), with
  //   Q(x') = int_{-inf}^{-1} e^{ikx} K_reg(x - x') dx
  //         = int_{X}^{-1} (composite Gauss-Legendre) + far_upstream_integral(X, x').
  const double s = kernel.gap(), c = std::cos(kernel.stagger());
  // Near-region length: the far series wants L ~ s/cos(xi); for very wide gaps balance it
  // against the number of oscillations of e^{ikx} in the near region.
  const double L = std::min(s / c, std::max(4.0, 3.0 * std::sqrt(s / (k * c))));
  const double X = -1.0 - L;
  const double panel = std::min({s * c, 6.0 / k, 2.0});
  const int panels = static_cast<int>(std::ceil(L / panel));
  const double h = L / panels;
  const QuadratureRule& gl = gauss_legendre(16);
  Eigen::VectorXd xs(panels * 16);
  Eigen::VectorXcd ws(panels * 16);
  for (int p = 0; p < panels; ++p) {
    for (int i = 0; i < 16; ++i) {
      const double x = X + h * (p + 0.5 * (gl.nodes[i] + 1.0));
      xs(16 * p + i) = x;
      ws(16 * p + i) = 0.5 * h * gl.weights[i] * std::exp(cdouble(0.0, k * x));
    }
  }
  Eigen::MatrixXcd Kn;
  kernel.regular_block(xs.data(), static_cast<int>(xs.size()), grid.x.data(), M, Kn);
  Eigen::VectorXcd far;
  kernel.far_upstream_block(X, grid.x.data(), M, k, far);
  u += (M_PI / M) * (Kn.transpose() * ws + far);
  return u;
}

Eigen::MatrixXcd solve_cascade_pressure(const CollocationGrid& grid, const RowKernel& kernel,
                                        double k) {
  const int M = grid.M;
  const cdouble ik(0.0, k);
  const cdouble eik = std::exp(ik);
  Eigen::MatrixXcd B = steady_row_operator(grid, kernel);
  const Eigen::VectorXcd u = upstream_functional(grid, kernel, k);
  B.noalias() -= (ik * eik) * Eigen::VectorXcd::Ones(M) * u.transpose();

  // Right-hand sides w~ = w + ik int_{-1}^{x} w (semichords, V = 1, omega = k):
  //  heave (h/b = 1, down):   w = -ik                 -> w~ = -ik + k^2 (x + 1)
  //  pitch about mid-chord:   w = -(1 + ik x)         -> w~ = -1 - ik x - ik (x + 1)
  //                                                          + k^2 (x^2 - 1)/2
  //  gust, upwash e^{-ikx}:   w = -e^{-ikx}           -> w~ = -e^{ik}   (constant!)
  Eigen::MatrixXcd rhs(M, 3);
  for (int j = 0; j < M; ++j) {
    const double x = grid.x(j);
    rhs(j, 0) = -ik + k * k * (x + 1.0);
    rhs(j, 1) = -1.0 - ik * x - ik * (x + 1.0) + 0.5 * k * k * (x * x - 1.0);
    rhs(j, 2) = -eik;
  }
  return B.partialPivLu().solve(rhs);
}

}  // namespace bladerow::detail
