#pragma once
// detail: a small dense complex solve for the collocation systems (M <= 512).
//
// Gaussian elimination with partial pivoting, the pivot chosen by |Re| + |Im| (LAPACK's
// cabs1; Eigen's PartialPivLU takes |z|, one hypot per candidate, which at M ~ 30 costs as much
// as the elimination). The matrix is held in split storage (real and imaginary parts apart,
// column-major) so the elimination and substitution loops are plain real arithmetic.
#include <Eigen/Core>

namespace bladerow::detail {

/// X with A X = B, A square (n x n), B n x m. Throws std::runtime_error if a pivot is exactly
/// zero (A singular).
Eigen::MatrixXcd solve_dense(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B);

/// The leading dimension of solve_dense_split's storage for n unknowns: n rounded up to 4.
inline int dense_split_ld(int n) {
  return (n + 3) & ~3;
}

/// The same elimination on [A | B] given in split storage: re, im column-major, column j at
/// j * dense_split_ld(n), n + m columns, the padding rows 0 (both arrays are overwritten).
/// X (n x m) as solve_dense; throws std::runtime_error if a pivot is exactly zero.
void solve_dense_split(int n, int m, double* re, double* im, Eigen::MatrixXcd& X);

}  // namespace bladerow::detail
