#include "bladerow/fast/mistuned_eigen_operator.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace bladerow {

MistunedShiftSolver::MistunedShiftSolver(std::shared_ptr<const KrylovSolver> solver,
                                         KrylovFactor factor)
    : solver_(std::move(solver)), factor_(std::move(factor)), stats_(std::make_shared<Stats>()) {}

Eigen::MatrixXcd MistunedShiftSolver::solve(const Eigen::Ref<const Eigen::MatrixXcd>& b) const {
  const RowImpedance& model = solver_->model();
  if (b.rows() != model.size()) {
    throw std::invalid_argument("MistunedShiftSolver::solve: right-hand side has " +
                                std::to_string(b.rows()) +
                                " rows, expected N d = " + std::to_string(model.size()));
  }
  Eigen::MatrixXcd out(b.rows(), b.cols());
  Eigen::VectorXcd kb(b.rows()), x;
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    model.apply_stiffness(b.col(j), kb);  // (H - sigma)^{-1} b = Z(sigma)^{-1} K b
    x.resize(0);
    const KrylovSummary s = factor_.solve(kb, x);
    ++stats_->solves;
    stats_->iterations += s.gmres.iterations;
    stats_->worst_residual = std::max(stats_->worst_residual, s.gmres.relative_residual);
    // Near an eigenvalue Z(sigma) is ill-conditioned and the relative residual's rounding
    // floor is about eps cond(Z); a stagnated solve is accepted down to 1e-6 (the Arnoldi
    // relation then holds to that accuracy, recorded in worst_residual; the eigenpairs are
    // checked on the exact operator).
    if (!s.gmres.converged() && !(s.gmres.relative_residual <= 1e-6)) {
      throw std::runtime_error("MistunedShiftSolver: " + s.BriefReport());
    }
    out.col(j) = x;
  }
  return out;
}

MistunedEigenOperator::MistunedEigenOperator(std::shared_ptr<const KrylovSolver> solver)
    : solver_(std::move(solver)) {
  if (!solver_) throw std::invalid_argument("MistunedEigenOperator: null solver");
}

void MistunedEigenOperator::perform_op(const Eigen::Ref<const Eigen::VectorXcd>& x,
                                       Eigen::Ref<Eigen::VectorXcd> y) const {
  const RowImpedance& model = solver_->model();
  Eigen::VectorXcd z(model.size());
  model.apply(0.0, x, z);  // Z(0) x = (M + A) x
  model.apply_stiffness_inverse(z, y);
}

MistunedShiftSolver MistunedEigenOperator::shift_solver(std::complex<double> sigma) const {
  return MistunedShiftSolver(solver_, solver_->factor(sigma));
}

}  // namespace bladerow
