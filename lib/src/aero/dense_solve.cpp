#include "aero/dense_solve.hpp"

#include "aero/simd_clones.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace bladerow::detail {

BLADEROW_SIMD_CLONES
Eigen::MatrixXcd solve_dense(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  if (A.cols() != n || B.rows() != n) throw std::invalid_argument("solve_dense: shapes");
  const int cols = n + m;
  // [A | B], column j at offset j n.
  std::vector<double> re(static_cast<std::size_t>(n) * cols), im(re.size());
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::complex<double> v = j < n ? A(i, j) : B(i, j - n);
      re[static_cast<std::size_t>(j) * n + i] = v.real();
      im[static_cast<std::size_t>(j) * n + i] = v.imag();
    }
  }
  auto col_re = [&](int j) { return re.data() + static_cast<std::size_t>(j) * n; };
  auto col_im = [&](int j) { return im.data() + static_cast<std::size_t>(j) * n; };

  for (int k = 0; k < n; ++k) {
    double* __restrict lr = col_re(k);
    double* __restrict li = col_im(k);
    int p = k;
    double best = std::abs(lr[k]) + std::abs(li[k]);
    for (int i = k + 1; i < n; ++i) {
      const double v = std::abs(lr[i]) + std::abs(li[i]);
      if (v > best) {
        best = v;
        p = i;
      }
    }
    if (best == 0.0) throw std::runtime_error("solve_dense: singular matrix");
    if (p != k) {
      for (int j = k; j < cols; ++j) {
        std::swap(col_re(j)[k], col_re(j)[p]);
        std::swap(col_im(j)[k], col_im(j)[p]);
      }
    }
    // Multipliers l_i = a_ik / a_kk, stored in column k below the diagonal.
    const double pr = lr[k], pi = li[k], s = 1.0 / (pr * pr + pi * pi);
    const double ir = pr * s, ii = -pi * s;
    for (int i = k + 1; i < n; ++i) {
      const double a = lr[i], b = li[i];
      lr[i] = a * ir - b * ii;
      li[i] = a * ii + b * ir;
    }
    for (int j = k + 1; j < cols; ++j) {
      double* __restrict cr = col_re(j);
      double* __restrict ci = col_im(j);
      const double fr = cr[k], fi = ci[k];
      if (fr == 0.0 && fi == 0.0) continue;
      for (int i = k + 1; i < n; ++i) {
        cr[i] -= lr[i] * fr - li[i] * fi;
        ci[i] -= lr[i] * fi + li[i] * fr;
      }
    }
  }
  // Back substitution, column by column of the eliminated B: x_k = b_k / u_kk, then
  // b_i -= u_ik x_k for i < k (column k of U, contiguous).
  Eigen::MatrixXcd X(n, m);
  for (int c = 0; c < m; ++c) {
    double* __restrict br = col_re(n + c);
    double* __restrict bi = col_im(n + c);
    for (int k = n - 1; k >= 0; --k) {
      const double* __restrict ur = col_re(k);
      const double* __restrict ui = col_im(k);
      const double pr = ur[k], pi = ui[k], s = 1.0 / (pr * pr + pi * pi);
      const double xr = (br[k] * pr + bi[k] * pi) * s, xi = (bi[k] * pr - br[k] * pi) * s;
      br[k] = xr;
      bi[k] = xi;
      for (int i = 0; i < k; ++i) {
        br[i] -= ur[i] * xr - ui[i] * xi;
        bi[i] -= ur[i] * xi + ui[i] * xr;
      }
    }
    for (int i = 0; i < n; ++i) X(i, c) = std::complex<double>(br[i], bi[i]);
  }
  return X;
}

}  // namespace bladerow::detail
