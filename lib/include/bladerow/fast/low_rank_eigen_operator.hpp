#pragma once
// The eigen-operator H = K^{-1}(M + A_phys) of a row with m mistuned blades as a
// LinearOperator (operators/linear_operator.hpp) whose shift-invert solves are exact and
// direct: (H - sigma I)^{-1} b = Z(sigma)^{-1} K b by the Woodbury identity
// (woodbury_solver.hpp), O(N log N + (m d)^3) per right-hand side. With it any generic
// eigen-solver written against the concept (e.g. shift-invert Arnoldi) runs on the
// FFT-inverted tuned part plus its low-rank correction.
#include <Eigen/Core>
#include <complex>
#include <memory>

#include "bladerow/fast/woodbury_solver.hpp"

namespace bladerow {

class LowRankShiftSolver {
 public:
  /// (H - sigma I)^{-1} b, column by column (SingularSystemError if Z(sigma) is singular).
  Eigen::MatrixXcd solve(const Eigen::Ref<const Eigen::MatrixXcd>& b) const;
  std::complex<double> shift() const { return sigma_; }

 private:
  friend class LowRankEigenOperator;
  LowRankShiftSolver(std::shared_ptr<const WoodburySolver> solver, std::complex<double> sigma)
      : solver_(std::move(solver)), sigma_(sigma) {}
  std::shared_ptr<const WoodburySolver> solver_;
  std::complex<double> sigma_;
};

class LowRankEigenOperator {
 public:
  explicit LowRankEigenOperator(std::shared_ptr<const WoodburySolver> solver);

  Eigen::Index rows() const { return solver_->model().size(); }
  Eigen::Index cols() const { return rows(); }
  /// y = K^{-1}(M + A) x, by FFT.
  void perform_op(const Eigen::Ref<const Eigen::VectorXcd>& x,
                  Eigen::Ref<Eigen::VectorXcd> y) const;
  LowRankShiftSolver shift_solver(std::complex<double> sigma) const;

 private:
  std::shared_ptr<const WoodburySolver> solver_;
};

}  // namespace bladerow
