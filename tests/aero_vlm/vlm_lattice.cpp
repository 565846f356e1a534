#include "vlm_lattice.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vlm {
namespace {
constexpr double kPi = 3.14159265358979323846;
const cplx kI{0.0, 1.0};
}  // namespace

std::vector<Coefficients> solve_lattice(const CascadeKernel& kernel, const WakeIntegral& far_wake,
                                        double k, int n, double near_wake,
                                        const std::vector<double>& axes) {
  const double h = 2.0 / n;
  const int nw = static_cast<int>(std::lround(near_wake / h));
  if (n < 2 || std::abs(nw * h - near_wake) > 1e-12 ||
      std::abs(far_wake.start() - 1.0 - near_wake) > 1e-12)
    throw std::invalid_argument("vlm::solve_lattice: near wake must be a whole number of panels");
  std::vector<double> xv(n), xc(n);
  for (int j = 0; j < n; ++j) {
    xv[j] = -1.0 + (j + 0.25) * h;
    xc[j] = -1.0 + (j + 0.75) * h;
  }
  // c_i - x_j = (i - j + 1/2) h and c_i - x^w_m = (i - n - m + 1/2) h: Toeplitz, so only
  // 2n + nw - 1 kernel values are needed.
  const int off = n + nw - 1;
  std::vector<cplx> kt(2 * n + nw - 1);
  for (int m = -off; m <= n - 1; ++m) kt[m + off] = kernel((m + 0.5) * h);
  std::vector<cplx> sw(nw);  // -ik s_m
  for (int m = 0; m < nw; ++m) sw[m] = -std::exp(-kI * k * (m * h)) * (1.0 - std::exp(-kI * k * h));

  Eigen::MatrixXcd A(n, n);
  Eigen::MatrixXcd rhs(n, 3);
  for (int i = 0; i < n; ++i) {
    cplx wk = -kI * k * far_wake(xc[i]);
    for (int m = 0; m < nw; ++m) wk += kt[i - n - m + off] * sw[m];
    for (int j = 0; j < n; ++j) A(i, j) = kt[i - j + off] + wk;
    rhs(i, 0) = -kI * k;                     // bending h/b = 1 (down)
    rhs(i, 1) = -(1.0 + kI * k * xc[i]);     // pitch alpha = 1 about mid-chord
    rhs(i, 2) = -std::exp(-kI * k * xc[i]);  // unit gust
  }
  const Eigen::MatrixXcd g = A.partialPivLu().solve(rhs);

  std::vector<Coefficients> out;
  const double scale = -1.0 / (kPi * k * k);
  for (const double a : axes) {
    // Pitch about a: w = -(1 + ik(x - a)) = w_pitch(0) + a * (ik) = w_pitch(0) - a * w_bend.
    Eigen::MatrixXcd gg(n, 3);
    gg.col(0) = g.col(0);
    gg.col(1) = g.col(1) - a * g.col(0);
    gg.col(2) = g.col(2);
    Coefficients c{};
    for (int col = 0; col < 3; ++col) {
      cplx lift{0.0, 0.0}, moment{0.0, 0.0};
      for (int j = 0; j < n; ++j) {
        const double e = xv[j];
        lift += gg(j, col) * (1.0 + kI * k * (1.0 - e));
        moment +=
            gg(j, col) * ((e - a) + 0.5 * kI * k * ((1.0 - a) * (1.0 - a) - (e - a) * (e - a)));
      }
      const int lift_index = col == 2 ? 4 : col;        // l_hh, l_ha, l_wh
      const int moment_index = col == 2 ? 5 : col + 2;  // l_ah, l_aa, l_wa
      c[lift_index] = scale * lift;
      c[moment_index] = scale * moment;
    }
    out.push_back(c);
  }
  return out;
}

VlmResult vlm_coefficients(double gap_chord, double stagger, double k, double beta,
                           const std::vector<double>& axes, const VlmOptions& options) {
  if (options.levels < 1 || options.coarsest < 2)
    throw std::invalid_argument("vlm::vlm_coefficients: bad options");
  const CascadeKernel kernel(gap_chord, stagger, beta, options.blades);
  const WakeIntegral far_wake(kernel, k, 1.0 + options.near_wake);
  const int L = options.levels;
  const std::size_t na = axes.size();
  // tableau[l][j]: column j has the h^1 .. h^j terms removed.
  std::vector<std::vector<std::vector<Coefficients>>> t(L);
  for (int l = 0; l < L; ++l) {
    t[l].push_back(
        solve_lattice(kernel, far_wake, k, options.coarsest << l, options.near_wake, axes));
    for (int j = 1; j <= l; ++j) {
      const double f = std::ldexp(1.0, j);  // 2^j
      std::vector<Coefficients> r(na);
      for (std::size_t ia = 0; ia < na; ++ia)
        for (int q = 0; q < 6; ++q)
          r[ia][q] = (f * t[l][j - 1][ia][q] - t[l - 1][j - 1][ia][q]) / (f - 1.0);
      t[l].push_back(r);
    }
  }
  VlmResult res;
  res.coefficients = t[L - 1][L - 1];
  if (L >= 2) {
    for (std::size_t ia = 0; ia < na; ++ia)
      for (int q = 0; q < 6; ++q)
        res.error_estimate =
            std::max(res.error_estimate, std::abs(t[L - 1][L - 1][ia][q] - t[L - 1][L - 2][ia][q]) /
                                             std::abs(t[L - 1][L - 1][ia][q]));
  }
  return res;
}

}  // namespace vlm
