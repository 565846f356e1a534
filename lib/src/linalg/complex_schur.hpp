#pragma once
// Internal: the complex Schur form H = U T U^H of a dense complex matrix by LAPACK's zgees
// (OpenBLAS): permutation balancing only (so U stays unitary), Hessenberg reduction, the
// multishift QR iteration. U unitary, T upper triangular with the eigenvalues on its diagonal
// (LAPACK's order, not sorted). O(n^3); faster than Eigen::ComplexSchur except for the
// smallest matrices (bench/bench_dense_eigen.cpp). Backward stable: U T U^H = H + E with
// ||E|| ~ eps ||H||.
#include <Eigen/Core>

namespace bladerow::detail {

struct ComplexSchurForm {
  Eigen::MatrixXcd t;  ///< upper triangular (entries below the diagonal exactly zero)
  Eigen::MatrixXcd u;  ///< unitary Schur vectors
};

/// Throws std::invalid_argument for a non-square matrix or a non-finite entry, LapackError
/// (lapack.hpp, a std::runtime_error) when the QR iteration does not converge.
ComplexSchurForm complex_schur(const Eigen::MatrixXcd& h);

}  // namespace bladerow::detail
