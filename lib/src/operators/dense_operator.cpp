#include "bladerow/operators/dense_operator.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "bladerow/operators/singular_system_error.hpp"

namespace bladerow {

DenseShiftSolver::DenseShiftSolver(const Eigen::MatrixXcd& matrix, std::complex<double> sigma)
    : sigma_(sigma) {
  if (!std::isfinite(sigma.real()) || !std::isfinite(sigma.imag())) {
    throw std::invalid_argument("DenseShiftSolver: shift sigma must be finite");
  }
  Eigen::MatrixXcd shifted = matrix;
  shifted.diagonal().array() -= sigma;
  lu_.compute(shifted);
  // Condition measured against the scale of the data, ||M||_1 + |sigma|, not of M - sigma I
  // (whose norm itself vanishes at a resonance of a 1x1 problem):
  //   rcond = 1 / (||(M - sigma I)^{-1}||_1 (||M||_1 + |sigma|)).
  const double norm_m = matrix.cwiseAbs().colwise().sum().maxCoeff();
  const double norm_shifted = shifted.cwiseAbs().colwise().sum().maxCoeff();
  rcond_ = lu_.rcond() * norm_shifted / (norm_m + std::abs(sigma));
  const double n = static_cast<double>(matrix.rows());
  // Singular to working precision: the computed solution would carry no correct digits
  // (or be Inf/NaN). The threshold n * eps is the usual backward-error scale of LU.
  if (!(rcond_ > n * std::numeric_limits<double>::epsilon()) || !lu_.matrixLU().allFinite()) {
    std::ostringstream os;
    os.precision(17);
    os << "singular system: P - gamma I is singular to working precision at gamma = "
       << sigma.real() << (sigma.imag() < 0 ? " - " : " + ") << std::abs(sigma.imag())
       << "i (reciprocal condition " << rcond_
       << "): an undamped resonance; add structural damping or move off the resonance";
    throw SingularSystemError(os.str());
  }
}

Eigen::MatrixXcd DenseShiftSolver::solve(const Eigen::Ref<const Eigen::MatrixXcd>& b) const {
  if (b.rows() != lu_.rows()) {
    throw std::invalid_argument("DenseShiftSolver::solve: right-hand side has " +
                                std::to_string(b.rows()) + " rows, expected " +
                                std::to_string(lu_.rows()));
  }
  return lu_.solve(b);
}

DenseOperator::DenseOperator(Eigen::MatrixXcd matrix) : matrix_(std::move(matrix)) {
  if (matrix_.rows() == 0 || matrix_.rows() != matrix_.cols()) {
    throw std::invalid_argument("DenseOperator: matrix must be square and non-empty (got " +
                                std::to_string(matrix_.rows()) + " x " +
                                std::to_string(matrix_.cols()) + ")");
  }
  if (!matrix_.allFinite()) throw std::invalid_argument("DenseOperator: matrix is not finite");
}

void DenseOperator::perform_op(const Eigen::Ref<const Eigen::VectorXcd>& x,
                               Eigen::Ref<Eigen::VectorXcd> y) const {
  if (x.size() != matrix_.cols() || y.size() != matrix_.rows()) {
    throw std::invalid_argument("DenseOperator::perform_op: vector sizes do not match the " +
                                std::to_string(matrix_.rows()) + " x " +
                                std::to_string(matrix_.cols()) + " operator");
  }
  y.noalias() = matrix_ * x;
}

}  // namespace bladerow
