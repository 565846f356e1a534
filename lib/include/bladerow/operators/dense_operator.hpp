#pragma once
// A dense complex square matrix as a LinearOperator (linear_operator.hpp). The reference
// implementation against which every structured operator is tested.
#include <Eigen/Core>
#include <Eigen/LU>
#include <complex>

namespace bladerow {

/// LU factorisation (partial pivoting) of M - sigma I, checked for singularity.
class DenseShiftSolver {
 public:
  /// Throws SingularSystemError when rcond() (below) is below
  /// n * machine epsilon (singular to working precision) or the factors are not finite.
  DenseShiftSolver(const Eigen::MatrixXcd& matrix, std::complex<double> sigma);

  /// (M - sigma I)^{-1} b for one or more right-hand sides (columns of b).
  Eigen::MatrixXcd solve(const Eigen::Ref<const Eigen::MatrixXcd>& b) const;

  std::complex<double> shift() const { return sigma_; }
  /// Estimate of 1 / (||(M - sigma I)^{-1}||_1 (||M||_1 + |sigma|)): the distance to
  /// singularity relative to the size of the data.
  double rcond() const { return rcond_; }

 private:
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu_;
  std::complex<double> sigma_;
  double rcond_ = 0.0;
};

class DenseOperator {
 public:
  /// `matrix` must be square, non-empty and finite (std::invalid_argument otherwise).
  explicit DenseOperator(Eigen::MatrixXcd matrix);

  Eigen::Index rows() const { return matrix_.rows(); }
  Eigen::Index cols() const { return matrix_.cols(); }
  /// y = M x.
  void perform_op(const Eigen::Ref<const Eigen::VectorXcd>& x,
                  Eigen::Ref<Eigen::VectorXcd> y) const;
  /// Factorises M - sigma I.
  DenseShiftSolver shift_solver(std::complex<double> sigma) const {
    return DenseShiftSolver(matrix_, sigma);
  }
  /// The matrix itself (for dense eigen-solves and tests).
  const Eigen::MatrixXcd& dense() const { return matrix_; }

 private:
  Eigen::MatrixXcd matrix_;
};

}  // namespace bladerow
