#include "linalg/dense_product.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "linalg/lapack.hpp"

namespace bladerow::detail {

void dense_product(const Eigen::Ref<const Eigen::MatrixXcd>& a,
                   const Eigen::Ref<const Eigen::MatrixXcd>& b, Eigen::Ref<Eigen::MatrixXcd> c,
                   std::complex<double> alpha, std::complex<double> beta) {
  if (a.cols() != b.rows() || c.rows() != a.rows() || c.cols() != b.cols()) {
    throw std::invalid_argument("dense_product: shapes do not match (A " +
                                std::to_string(a.rows()) + " x " + std::to_string(a.cols()) +
                                ", B " + std::to_string(b.rows()) + " x " +
                                std::to_string(b.cols()) + ", C " + std::to_string(c.rows()) +
                                " x " + std::to_string(c.cols()) + ")");
  }
  const char* caller = "dense_product";
  const int m = lapack_dimension(caller, c.rows()), n = lapack_dimension(caller, c.cols());
  const int k = lapack_dimension(caller, a.cols());
  if (m == 0 || n == 0) return;
  if (k == 0) {  // C = beta C; beta = 0 overwrites C (as BLAS does: C need not be set)
    if (beta == 0.0) {
      c.setZero();
    } else {
      c *= beta;
    }
    return;
  }
  // Leading dimensions >= max(1, rows) as zgemm requires, also for a one-column block.
  const int lda = std::max<int>(m, static_cast<int>(a.outerStride()));
  const int ldb = std::max<int>(k, static_cast<int>(b.outerStride()));
  const int ldc = std::max<int>(m, static_cast<int>(c.outerStride()));
  const auto lock = lapack_lock();
  zgemm_("N", "N", &m, &n, &k, &alpha, a.data(), &lda, b.data(), &ldb, &beta, c.data(), &ldc, 1, 1);
}

}  // namespace bladerow::detail
