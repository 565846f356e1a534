#pragma once
// The aeroelastic eigen-operator of a mistuned row, H = K^{-1}(M + A_phys) (= D + G A_phys of
// solvers/physical_system.hpp), as a LinearOperator (operators/linear_operator.hpp) whose
// products cost O(N log N) (row_impedance.hpp) and whose shift-invert solves
//   (H - sigma I)^{-1} b = Z(sigma)^{-1} K b
// run GMRES on the exact Z(sigma), preconditioned by the KLU factors of Z_q(sigma)
// (krylov_solver.hpp). The factorisation is done once per shift; each solve reports its GMRES
// statistics, accumulated in the solver (operator_solves, iterations, worst residual).
#include <Eigen/Core>
#include <complex>
#include <memory>

#include "bladerow/fast/krylov_solver.hpp"

namespace bladerow {

class MistunedShiftSolver {
 public:
  /// (H - sigma I)^{-1} b, column by column. A solve that stagnates above the GMRES
  /// tolerance (rounding floor eps cond(Z(sigma)) near an eigenvalue) is accepted down to a
  /// relative residual of 1e-6 (reported by worst_residual()); std::runtime_error beyond.
  Eigen::MatrixXcd solve(const Eigen::Ref<const Eigen::MatrixXcd>& b) const;
  std::complex<double> shift() const { return factor_.gamma(); }

  int operator_solves() const { return stats_->solves; }
  int gmres_iterations() const { return stats_->iterations; }
  double worst_residual() const { return stats_->worst_residual; }

 private:
  friend class MistunedEigenOperator;
  struct Stats {
    int solves = 0;
    int iterations = 0;
    double worst_residual = 0.0;
  };
  MistunedShiftSolver(std::shared_ptr<const KrylovSolver> solver, KrylovFactor factor);
  std::shared_ptr<const KrylovSolver> solver_;
  KrylovFactor factor_;
  std::shared_ptr<Stats> stats_;
};

class MistunedEigenOperator {
 public:
  explicit MistunedEigenOperator(std::shared_ptr<const KrylovSolver> solver);

  Eigen::Index rows() const { return solver_->model().size(); }
  Eigen::Index cols() const { return rows(); }
  /// y = K^{-1}(M + A) x.
  void perform_op(const Eigen::Ref<const Eigen::VectorXcd>& x,
                  Eigen::Ref<Eigen::VectorXcd> y) const;
  /// Factorises the preconditioner at sigma (SingularSystemError if Z_q(sigma) is singular).
  MistunedShiftSolver shift_solver(std::complex<double> sigma) const;

  const KrylovSolver& solver() const { return *solver_; }

 private:
  std::shared_ptr<const KrylovSolver> solver_;
};

}  // namespace bladerow
