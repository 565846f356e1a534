#include "aero/dense_solve.hpp"

#include "aero/simd_clones.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace bladerow::detail {

Eigen::MatrixXcd solve_dense(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  if (A.cols() != n || B.rows() != n) throw std::invalid_argument("solve_dense: shapes");
  const int cols = n + m;
  // [A | B], column j at offset j ld, ld = n rounded up to 4 doubles (the padding rows stay 0).
  const int ld = dense_split_ld(n);
  std::vector<double> re(static_cast<std::size_t>(ld) * cols, 0.0), im(re.size(), 0.0);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::complex<double> v = j < n ? A(i, j) : B(i, j - n);
      re[static_cast<std::size_t>(j) * ld + i] = v.real();
      im[static_cast<std::size_t>(j) * ld + i] = v.imag();
    }
  }
  Eigen::MatrixXcd X;
  solve_dense_split(n, m, re.data(), im.data(), X);
  return X;
}

BLADEROW_SIMD_CLONES
void solve_dense_split(int n, int m, double* re, double* im, Eigen::MatrixXcd& X) {
  const int cols = n + m, ld = dense_split_ld(n);
  auto col_re = [&](int j) { return re + static_cast<std::size_t>(j) * ld; };
  auto col_im = [&](int j) { return im + static_cast<std::size_t>(j) * ld; };
  // The multipliers of the current step, 0 at and above the pivot row and in the padding: the
  // update below runs over whole 4-row blocks from the one holding row k + 1 (rows <= k get
  // c - 0 f = c, exactly), so its loops have no remainder. L itself is not kept (the right-hand
  // sides are eliminated with A).
  std::vector<double> mult_re(ld, 0.0), mult_im(ld, 0.0);
  double* __restrict Lr = mult_re.data();
  double* __restrict Li = mult_im.data();

  for (int k = 0; k < n; ++k) {
    const double* lr = col_re(k);
    const double* li = col_im(k);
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
    // Multipliers l_i = a_ik / a_kk.
    const double pr = lr[k], pi = li[k], s = 1.0 / (pr * pr + pi * pi);
    const double ir = pr * s, ii = -pi * s;
    Lr[k] = 0.0, Li[k] = 0.0;
    for (int i = k + 1; i < n; ++i) {
      const double a = lr[i], b = li[i];
      Lr[i] = a * ir - b * ii;
      Li[i] = a * ii + b * ir;
    }
    // c_i -= l_i c_k for the columns right of k, two at a time (one load of l for both).
    const int i0 = (k + 1) & ~3;
    int j = k + 1;
    for (; j + 1 < cols; j += 2) {
      double* __restrict ar = col_re(j);
      double* __restrict ai = col_im(j);
      double* __restrict br = col_re(j + 1);
      double* __restrict bi = col_im(j + 1);
      const double fr = ar[k], fi = ai[k], gr = br[k], gi = bi[k];
      for (int i = i0; i < ld; ++i) {
        const double l_r = Lr[i], l_i = Li[i];
        ar[i] -= l_r * fr - l_i * fi;
        ai[i] -= l_r * fi + l_i * fr;
        br[i] -= l_r * gr - l_i * gi;
        bi[i] -= l_r * gi + l_i * gr;
      }
    }
    for (; j < cols; ++j) {
      double* __restrict ar = col_re(j);
      double* __restrict ai = col_im(j);
      const double fr = ar[k], fi = ai[k];
      for (int i = i0; i < ld; ++i) {
        ar[i] -= Lr[i] * fr - Li[i] * fi;
        ai[i] -= Lr[i] * fi + Li[i] * fr;
      }
    }
  }
  // Back substitution, column by column of the eliminated B: x_k = b_k / u_kk, then
  // b_i -= u_ik x_k for i < k (column k of U, contiguous).
  X.resize(n, m);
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
}

}  // namespace bladerow::detail
