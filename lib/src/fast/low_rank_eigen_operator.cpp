#include "bladerow/fast/low_rank_eigen_operator.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace bladerow {

Eigen::MatrixXcd LowRankShiftSolver::solve(const Eigen::Ref<const Eigen::MatrixXcd>& b) const {
  const RowImpedance& model = solver_->model();
  if (b.rows() != model.size()) {
    throw std::invalid_argument("LowRankShiftSolver::solve: right-hand side has " +
                                std::to_string(b.rows()) +
                                " rows, expected N d = " + std::to_string(model.size()));
  }
  Eigen::MatrixXcd out(b.rows(), b.cols());
  Eigen::VectorXcd kb(b.rows());
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    model.apply_stiffness(b.col(j), kb);  // (H - sigma)^{-1} b = Z(sigma)^{-1} K b
    out.col(j) = solver_->solve(sigma_, kb);
  }
  return out;
}

LowRankEigenOperator::LowRankEigenOperator(std::shared_ptr<const WoodburySolver> solver)
    : solver_(std::move(solver)) {
  if (!solver_) throw std::invalid_argument("LowRankEigenOperator: null solver");
}

void LowRankEigenOperator::perform_op(const Eigen::Ref<const Eigen::VectorXcd>& x,
                                      Eigen::Ref<Eigen::VectorXcd> y) const {
  const RowImpedance& model = solver_->model();
  Eigen::VectorXcd z(model.size());
  model.apply(0.0, x, z);
  model.apply_stiffness_inverse(z, y);
}

LowRankShiftSolver LowRankEigenOperator::shift_solver(std::complex<double> sigma) const {
  return LowRankShiftSolver(solver_, sigma);
}

}  // namespace bladerow
