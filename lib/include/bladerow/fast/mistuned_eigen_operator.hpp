#pragma once
// The aeroelastic eigen-operator of a mistuned row, H = K^{-1}(M + A_phys) (= D + G A_phys of
// solvers/physical_system.hpp), as a LinearOperator (operators/linear_operator.hpp) whose
// products cost O(N log N) (row_impedance.hpp) and whose shift-invert solves
//   (H - sigma I)^{-1} b = Z(sigma)^{-1} K b
// run GMRES on the exact Z(sigma), right-preconditioned by one of (set up once per shift)
//  * Truncated: the KLU factors of Z_q(sigma), q neighbours of aerodynamic coupling plus the
//    exact mistuning (krylov_solver.hpp, truncated_impedance.hpp);
//  * Circulant: the exact aerodynamics with the mean structure, plus the mistuning coupling
//    among the coarse waves nearest singular (circulant_preconditioner.hpp);
//  * Reduced (rows mistuned in one DOF of two, e.g. omega_alpha of a coupled row, one elastic
//    axis; fast/reduced_preconditioner.hpp): the tuned DOF eliminated exactly in waves, GMRES
//    on the N x N Schur complement (circulant part by FFT, the mistuning exact), the KLU
//    factors of its truncation to 2q neighbours as the preconditioner; the true residual is
//    checked on Z. Where the mistuning dominates (the torsion shifts of the flutter search's
//    row) it needs as few iterations as the truncated one at a fraction of the cost.
//  * Auto: on the first solve the circulant one is tried first with at most 50 iterations;
//    if it does not converge, the reduced one (where the row allows it, else the truncated
//    one) is kept; if it does, the truncated one is tried with at most one iteration fewer
//    than the circulant one needed and the one that converged in fewer iterations is kept for
//    every later solve (deterministic). A preconditioner whose setup is singular at sigma is
//    skipped. Should a later solve fail with the kept one (above the accepted stagnation
//    residual, solve() below), the truncated one (the circulant one if the truncated one
//    failed) is tried and, if it succeeds, kept from then on (counted in switches()).
// Each solve reports its GMRES statistics, accumulated in the solver (operator_solves,
// iterations, worst residual, the preconditioner in use).
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <optional>
#include <string>

#include "bladerow/fast/circulant_preconditioner.hpp"
#include "bladerow/fast/krylov_solver.hpp"

namespace bladerow {

namespace detail {
class ReducedPreconditioner;
}

enum class ShiftPreconditioner { Auto, Truncated, Circulant, Reduced };
/// "auto", "truncated", "circulant", "reduced".
std::string ToString(ShiftPreconditioner p);

class MistunedShiftSolver {
 public:
  /// (H - sigma I)^{-1} b, column by column. A solve that stagnates above the GMRES
  /// tolerance (rounding floor eps cond(Z(sigma)) near an eigenvalue) is accepted down to a
  /// relative residual of 1e-6 (reported by worst_residual()); std::runtime_error beyond.
  Eigen::MatrixXcd solve(const Eigen::Ref<const Eigen::MatrixXcd>& b) const;

  std::complex<double> shift() const { return sigma_; }

  int operator_solves() const { return stats_->solves; }
  /// Every GMRES iteration, the Auto trial's included.
  int gmres_iterations() const { return stats_->iterations; }
  double worst_residual() const { return stats_->worst_residual; }
  /// Truncated, Circulant or Reduced once decided; Auto before the first solve of an Auto
  /// solver.
  ShiftPreconditioner preconditioner() const { return stats_->chosen; }
  /// Times a failed solve moved an Auto solver to the other preconditioner.
  int switches() const { return stats_->switches; }

 private:
  friend class MistunedEigenOperator;
  struct Stats {
    int solves = 0;
    int iterations = 0;
    double worst_residual = 0.0;
    ShiftPreconditioner chosen = ShiftPreconditioner::Auto;
    int switches = 0;
  };
  MistunedShiftSolver(std::shared_ptr<const KrylovSolver> solver, std::complex<double> sigma,
                      ShiftPreconditioner which, int coarse_waves);
  // GMRES from zero with `which` (set up) and at most max_iterations iterations.
  GmresSummary solve_with(ShiftPreconditioner which, const Eigen::VectorXcd& kb,
                          Eigen::VectorXcd& x, int max_iterations) const;
  GmresSummary solve_one(const Eigen::VectorXcd& kb, Eigen::VectorXcd& x) const;
  int reduced_neighbours() const;
  std::shared_ptr<const KrylovSolver> solver_;
  std::complex<double> sigma_;
  // Set up on demand as the fall-back of a Reduced solver (solve_one), hence mutable.
  mutable std::shared_ptr<const KrylovFactor> truncated_;
  std::shared_ptr<const CirculantPreconditioner> circulant_;
  std::shared_ptr<const detail::ReducedPreconditioner> reduced_;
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
  /// Sets up the preconditioner at sigma: the truncated one (the LinearOperator concept's
  /// shift_solver; SingularSystemError if Z_q(sigma) is singular), or the one named (Auto:
  /// SingularSystemError only when the circulant and the truncated one are both singular;
  /// Reduced on a row it does not apply to: std::invalid_argument).
  MistunedShiftSolver shift_solver(std::complex<double> sigma) const;
  MistunedShiftSolver shift_solver(std::complex<double> sigma, ShiftPreconditioner which,
                                   int coarse_waves = kDefaultCoarseWaves) const;

  const KrylovSolver& solver() const { return *solver_; }

 private:
  std::shared_ptr<const KrylovSolver> solver_;
};

}  // namespace bladerow
