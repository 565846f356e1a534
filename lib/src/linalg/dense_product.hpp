#pragma once
// Internal: the dense complex matrix product C = alpha A B + beta C by BLAS zgemm (OpenBLAS,
// whose kernels are chosen for the running CPU at load time; Eigen's own product is compiled
// for the build's instruction set, SSE2 without -march). For the O(n^2 F) products of the
// Schur sweep (fast/schur_sweep.cpp). Blocks of column-major matrices (inner stride 1) are
// accepted without copies.
#include <Eigen/Core>
#include <complex>

namespace bladerow::detail {

/// C = alpha A B + beta C. Throws std::invalid_argument when the shapes do not match; C must
/// not overlap A or B.
void dense_product(const Eigen::Ref<const Eigen::MatrixXcd>& a,
                   const Eigen::Ref<const Eigen::MatrixXcd>& b, Eigen::Ref<Eigen::MatrixXcd> c,
                   std::complex<double> alpha = 1.0, std::complex<double> beta = 0.0);

}  // namespace bladerow::detail
