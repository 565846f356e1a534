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

}  // namespace bladerow::detail
