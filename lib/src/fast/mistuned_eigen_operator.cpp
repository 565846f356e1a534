#include "bladerow/fast/mistuned_eigen_operator.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "bladerow/operators/singular_system_error.hpp"
#include "fast/reduced_preconditioner.hpp"

namespace bladerow {

namespace {
// The circulant preconditioner's trial solve of an Auto shift solver stops here: a shift where
// it needs more is one where the mistuning dominates (mistuned_eigen_operator.hpp).
constexpr int kCirculantTrialIterations = 50;
// A solve that stagnates above the GMRES tolerance is accepted down to this relative residual
// (see solve()).
constexpr double kAcceptedResidual = 1e-6;
// The reduced preconditioner keeps this many times the truncated one's neighbours: its matrix
// has one DOF per blade where Z_q has two, so q = 8 (at the eigen-solves' q = 4) still has
// fewer non-zeros than Z_q, and needed 25-30 % fewer GMRES iterations than q = 4 on the
// torsion shifts of the N = 1024 search row (bench_fast_eigen BM_LeastStableSearchRow).
constexpr int kReducedNeighboursFactor = 2;
bool acceptable(const GmresSummary& s) {
  return s.converged() || s.relative_residual <= kAcceptedResidual;
}
}  // namespace

std::string ToString(ShiftPreconditioner p) {
  switch (p) {
    case ShiftPreconditioner::Auto:
      return "auto";
    case ShiftPreconditioner::Truncated:
      return "truncated";
    case ShiftPreconditioner::Circulant:
      return "circulant";
    case ShiftPreconditioner::Reduced:
      return "reduced";
  }
  return "?";
}

MistunedShiftSolver::MistunedShiftSolver(std::shared_ptr<const KrylovSolver> solver,
                                         std::complex<double> sigma, ShiftPreconditioner which,
                                         int coarse_waves)
    : solver_(std::move(solver)), sigma_(sigma), stats_(std::make_shared<Stats>()) {
  const RowImpedance& model = solver_->model();
  if (which == ShiftPreconditioner::Truncated) {
    truncated_ = std::make_shared<const KrylovFactor>(solver_->factor(sigma));
    stats_->chosen = which;
    return;
  }
  if (which == ShiftPreconditioner::Circulant) {
    circulant_ = std::make_shared<const CirculantPreconditioner>(model, sigma, coarse_waves);
    stats_->chosen = which;
    return;
  }
  if (which == ShiftPreconditioner::Reduced) {
    reduced_ =
        std::make_shared<const detail::ReducedPreconditioner>(model, sigma, reduced_neighbours());
    stats_->chosen = which;
    return;  // the truncated one is set up only if a solve needs the fall-back (solve_one)
  }
  // Auto: whichever can be set up; both singular is an error.
  try {
    circulant_ = std::make_shared<const CirculantPreconditioner>(model, sigma, coarse_waves);
  } catch (const SingularSystemError&) {
    circulant_.reset();
  }
  try {
    truncated_ = std::make_shared<const KrylovFactor>(solver_->factor(sigma));
  } catch (const SingularSystemError&) {
    if (!circulant_) throw;
  }
  if (detail::ReducedPreconditioner::applicable(model)) {
    try {
      reduced_ =
          std::make_shared<const detail::ReducedPreconditioner>(model, sigma, reduced_neighbours());
    } catch (const SingularSystemError&) {
      reduced_.reset();
    }
  }
  if (!circulant_)
    stats_->chosen = reduced_ ? ShiftPreconditioner::Reduced : ShiftPreconditioner::Truncated;
  if (!truncated_) stats_->chosen = ShiftPreconditioner::Circulant;
}

int MistunedShiftSolver::reduced_neighbours() const {
  return kReducedNeighboursFactor * solver_->options().neighbours;
}

GmresSummary MistunedShiftSolver::solve_with(ShiftPreconditioner which, const Eigen::VectorXcd& kb,
                                             Eigen::VectorXcd& x, int max_iterations) const {
  GmresOptions o = solver_->options().gmres;
  o.max_iterations = max_iterations;
  // The reduced one runs its own GMRES on the reduced system (reduced_preconditioner.hpp).
  if (which == ShiftPreconditioner::Reduced) return reduced_->solve(kb, x, o);
  const RowImpedance* model = &solver_->model();
  const std::complex<double> sigma = sigma_;
  VectorMap precondition;
  if (which == ShiftPreconditioner::Circulant) {
    const CirculantPreconditioner* p = circulant_.get();
    precondition = [p](const Eigen::Ref<const Eigen::VectorXcd>& in,
                       Eigen::Ref<Eigen::VectorXcd> out) { p->apply(in, out); };
  } else {
    const KrylovFactor* lu = truncated_.get();
    precondition = [lu](const Eigen::Ref<const Eigen::VectorXcd>& in,
                        Eigen::Ref<Eigen::VectorXcd> out) {
      out = in;
      lu->precondition(out);
    };
  }
  x = Eigen::VectorXcd::Zero(kb.size());
  return gmres([model, sigma](const Eigen::Ref<const Eigen::VectorXcd>& in,
                              Eigen::Ref<Eigen::VectorXcd> out) { model->apply(sigma, in, out); },
               precondition, kb, x, o);
}

GmresSummary MistunedShiftSolver::solve_one(const Eigen::VectorXcd& kb, Eigen::VectorXcd& x) const {
  const int limit = solver_->options().gmres.max_iterations;
  if (stats_->chosen != ShiftPreconditioner::Auto) {
    const GmresSummary s = solve_with(stats_->chosen, kb, x, limit);
    // A later right-hand side the kept preconditioner cannot solve (not even to the accepted
    // stagnation level): the other one, if there is one, kept from then on if it succeeds.
    // (Reduced falls back to Truncated.)
    const ShiftPreconditioner other = stats_->chosen == ShiftPreconditioner::Truncated
                                          ? ShiftPreconditioner::Circulant
                                          : ShiftPreconditioner::Truncated;
    if (acceptable(s)) return s;
    if (other == ShiftPreconditioner::Truncated && !truncated_) {
      try {
        truncated_ = std::make_shared<const KrylovFactor>(solver_->factor(sigma_));
      } catch (const SingularSystemError&) {
        truncated_.reset();
      }
    }
    const bool available =
        other == ShiftPreconditioner::Circulant ? circulant_ != nullptr : truncated_ != nullptr;
    if (!available) return s;
    Eigen::VectorXcd y;
    const GmresSummary t = solve_with(other, kb, y, limit);
    if (!acceptable(t)) {
      stats_->iterations += t.iterations;  // both failed: s is counted by solve()
      return s;
    }
    stats_->iterations += s.iterations;  // the failed attempt's work; t is counted by solve()
    stats_->chosen = other;
    ++stats_->switches;
    x = std::move(y);
    return t;
  }
  // Auto, first solve: the trial (see the header). Where the circulant one fails, the reduced
  // one where the row allows it (cheaper per iteration than the truncated one), else the
  // truncated one.
  Eigen::VectorXcd xc;
  const GmresSummary c = solve_with(ShiftPreconditioner::Circulant, kb, xc,
                                    std::min(limit, kCirculantTrialIterations));
  if (!c.converged()) {
    stats_->iterations += c.iterations;
    if (reduced_) {
      const GmresSummary r = solve_with(ShiftPreconditioner::Reduced, kb, x, limit);
      if (acceptable(r) || !truncated_) {
        stats_->chosen = ShiftPreconditioner::Reduced;
        return r;
      }
      stats_->iterations += r.iterations;
    }
    stats_->chosen = ShiftPreconditioner::Truncated;
    return solve_with(ShiftPreconditioner::Truncated, kb, x, limit);
  }
  // The circulant one converged: as before the reduced one existed, only the truncated one
  // competes (the circulant application is the cheapest of the three).
  if (c.iterations > 1 && truncated_) {
    Eigen::VectorXcd xt;
    const GmresSummary t = solve_with(ShiftPreconditioner::Truncated, kb, xt, c.iterations - 1);
    if (t.converged()) {
      stats_->iterations += c.iterations;
      stats_->chosen = ShiftPreconditioner::Truncated;
      x = std::move(xt);
      return t;
    }
    stats_->iterations += t.iterations;
  }
  stats_->chosen = ShiftPreconditioner::Circulant;
  x = std::move(xc);
  return c;
}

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
    const GmresSummary s = solve_one(kb, x);
    ++stats_->solves;
    stats_->iterations += s.iterations;
    stats_->worst_residual = std::max(stats_->worst_residual, s.relative_residual);
    // Near an eigenvalue Z(sigma) is ill-conditioned and the relative residual's rounding
    // floor is about eps cond(Z); a stagnated solve is accepted down to 1e-6 (the Arnoldi
    // relation then holds to that accuracy, recorded in worst_residual; the eigenpairs are
    // checked on the exact operator). kAcceptedResidual = 1e-6.
    if (!acceptable(s)) {
      throw std::runtime_error("MistunedShiftSolver (" + ToString(stats_->chosen) +
                               " preconditioner): " + s.BriefReport());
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
  return shift_solver(sigma, ShiftPreconditioner::Truncated);
}

MistunedShiftSolver MistunedEigenOperator::shift_solver(std::complex<double> sigma,
                                                        ShiftPreconditioner which,
                                                        int coarse_waves) const {
  return MistunedShiftSolver(solver_, sigma, which, coarse_waves);
}

}  // namespace bladerow
