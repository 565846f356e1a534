#pragma once
// Internal: every eigenvalue of a dense complex matrix H, optionally with its left and right
// eigenvectors, by LAPACK's zgeev (OpenBLAS): balancing (permutation and diagonal scaling),
// Hessenberg reduction, the multishift QR iteration with aggressive early deflation, then
// triangular back-substitution (ztrevc3) and back-transformation. O(n^3); faster than
// Eigen::ComplexEigenSolver except for the smallest matrices (bench/bench_dense_eigen.cpp,
// bench/RESULTS.md). The E-matrix reference path (solvers/eigen_solve.hpp) keeps Eigen's
// solver as an independent implementation.
#include <Eigen/Core>

namespace bladerow::detail {

/// Which eigenvectors dense_eigen computes.
enum class EigenvectorSides {
  None,          ///< eigenvalues only
  Right,         ///< H v = lambda v
  LeftAndRight,  ///< also w^H H = lambda w^H (eigenvalue derivatives, condition numbers)
};

/// Eigenvalues lambda_j (LAPACK's order, unsorted) and, as asked, the eigenvectors:
///   right.col(j) = v_j with H v_j = lambda_j v_j,
///   left.col(j)  = w_j with w_j^H H = lambda_j w_j^H,
/// each of unit 2-norm with its largest component real (zgeev's normalisation); a side not
/// asked for is an empty matrix. For a simple eigenvalue w_j^H v_j != 0, the derivative along a
/// family H(k) is dlambda_j/dk = w_j^H H'(k) v_j / (w_j^H v_j), and |w_j^H v_j|^{-1} is the
/// condition number of lambda_j.
struct DenseEigenDecomposition {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd right;
  Eigen::MatrixXcd left;
};

/// Throws std::invalid_argument for a non-square matrix or a non-finite entry, LapackError
/// (lapack.hpp, a std::runtime_error) when the QR iteration does not converge.
DenseEigenDecomposition dense_eigen(const Eigen::MatrixXcd& h, EigenvectorSides sides);

}  // namespace bladerow::detail
