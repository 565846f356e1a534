#include "aero/cascade_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "aero/gauss_legendre.hpp"
#include "aero/isolated_upstream.hpp"

namespace bladerow::detail {

Eigen::MatrixXcd steady_row_operator(const CollocationGrid& grid, const RowKernel& kernel) {
  const int M = grid.M;
  Eigen::MatrixXcd B = grid.isolated_steady.cast<cdouble>();
  const double w = M_PI / M;  // midpoint rule in theta; dx = sin(theta) dtheta is in q
  for (int q = 0; q < M; ++q) {
    for (int j = 0; j < M; ++j) B(j, q) += w * kernel.regular(grid.x(j) - grid.x(q));
  }
  return B;
}

Eigen::VectorXcd upstream_functional(const CollocationGrid& grid, const RowKernel& kernel,
                                     double k) {
  const int M = grid.M;
  // Isolated part: Glauert-basis functional -> nodal weights via T^T u = U_glauert.
  const std::vector<cdouble> Ug = isolated_upstream_functional(k, M);
  Eigen::VectorXcd ug(M);
  for (int l = 0; l < M; ++l) ug(l) = Ug[l];
  Eigen::VectorXcd u = grid.transposed_lu.solve(ug);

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
  std::vector<double> xs;
  std::vector<cdouble> ws;
  xs.reserve(panels * 16);
  ws.reserve(panels * 16);
  for (int p = 0; p < panels; ++p) {
    for (int i = 0; i < 16; ++i) {
      const double x = X + h * (p + 0.5 * (gl.nodes[i] + 1.0));
      xs.push_back(x);
      ws.push_back(0.5 * h * gl.weights[i] * std::exp(cdouble(0.0, k * x)));
    }
  }
  const double wq = M_PI / M;
  for (int q = 0; q < M; ++q) {
    const double xq = grid.x(q);
    cdouble Q = kernel.far_upstream_integral(X, xq, k);
    for (std::size_t i = 0; i < xs.size(); ++i) Q += ws[i] * kernel.regular(xs[i] - xq);
    u(q) += wq * Q;
  }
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
