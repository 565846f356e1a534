#include "bladerow/fast/fast_solve.hpp"

#include <sstream>
#include <stdexcept>

#include "bladerow/fast/schur_sweep.hpp"
#include "bladerow/fast/tuned_symbol.hpp"
#include "bladerow/fast/woodbury_solver.hpp"
#include "bladerow/solvers/eigen_solve.hpp"

namespace bladerow {

void FastOptions::validate() const {
  if (reference) reference->validate();
  krylov.validate();
  secular.validate();
  least_stable.validate();
}

std::string FastSummary::BriefReport() const {
  std::ostringstream os;
  os << "solver " << ToString(plan.solver) << " (" << plan.reason << "; m = " << plan.mistuned
     << ")";
  if (!krylov.empty()) {
    int worst = 0;
    for (const auto& k : krylov) worst = std::max(worst, k.gmres.iterations);
    os << "; " << krylov.size() << " Krylov solves, at most " << worst << " GMRES iterations";
  }
  if (plan.solver == SolverChoice::Truncated) os << "; truncated residual " << truncated_residual;
  if (secular.roots > 0) os << "; " << secular.BriefReport();
  if (least_stable.requested > 0) os << "; " << least_stable.BriefReport();
  return os.str();
}

namespace {
SolverPlan plan_for(const BladeRow& row, SolveRequest request, int frequencies,
                    const FastOptions& options) {
  options.validate();
  SolverPlan plan =
      choose_solver(row, request, frequencies, options.reference, options.krylov.threads);
  if (options.solver != SolverChoice::Auto) {
    plan.solver = options.solver;
    plan.reason = "forced";
  }
  return plan;
}

[[noreturn]] void not_for(SolverChoice s, SolveRequest r) {
  throw std::invalid_argument("solver '" + ToString(s) + "' does not serve request '" +
                              ToString(r) + "'");
}

WoodburyOptions woodbury_options(const FastOptions& o) {
  WoodburyOptions w;
  w.reference = o.reference;
  return w;
}
}  // namespace

std::vector<ForcedResponse> fast_sweep(const BladeRow& row, const AeroTable& table,
                                       const WakeExcitation& excitation,
                                       const std::vector<double>& omega_ratios,
                                       const FastOptions& options, FastSummary* summary) {
  FastSummary s;
  s.plan = plan_for(row, SolveRequest::Sweep,
                    static_cast<int>(std::max<std::size_t>(1, omega_ratios.size())), options);
  std::vector<ForcedResponse> out;
  switch (s.plan.solver) {
    case SolverChoice::Tuned: {
      const TunedSymbol tuned(row, table);
      for (double w : omega_ratios) out.push_back(tuned.response(excitation, w));
      break;
    }
    case SolverChoice::Woodbury:
      out = WoodburySolver(row, table, woodbury_options(options)).sweep(excitation, omega_ratios);
      break;
    case SolverChoice::Krylov:
      out = KrylovSolver(row, table, options.krylov).sweep(excitation, omega_ratios, &s.krylov);
      break;
    case SolverChoice::Schur:
      out = SchurSweep(row, table).sweep(excitation, omega_ratios);
      break;
    case SolverChoice::Truncated: {
      const KrylovSolver solver(row, table, options.krylov);
      for (double w : omega_ratios) {
        double res = 0.0;
        out.push_back(solver.truncated_response(excitation, w, &res));
        s.truncated_residual = std::max(s.truncated_residual, res);
      }
      break;
    }
    case SolverChoice::Dense:
    case SolverChoice::Auto:
      out = sweep_response(assemble_system(row, table, Formulation::Physical), excitation,
                           omega_ratios);
      break;
  }
  if (summary != nullptr) *summary = s;
  return out;
}

ForcedResponse fast_response(const BladeRow& row, const AeroTable& table,
                             const WakeExcitation& excitation, double omega_ratio,
                             const FastOptions& options, FastSummary* summary) {
  FastSummary s;
  s.plan = plan_for(row, SolveRequest::Response, 1, options);
  ForcedResponse out;
  switch (s.plan.solver) {
    case SolverChoice::Tuned:
      out = TunedSymbol(row, table).response(excitation, omega_ratio);
      break;
    case SolverChoice::Woodbury:
      out = WoodburySolver(row, table, woodbury_options(options)).response(excitation, omega_ratio);
      break;
    case SolverChoice::Krylov: {
      KrylovSummary k;
      out = KrylovSolver(row, table, options.krylov).response(excitation, omega_ratio, &k);
      s.krylov.push_back(k);
      break;
    }
    case SolverChoice::Schur:
      out = SchurSweep(row, table).response(excitation, omega_ratio);
      break;
    case SolverChoice::Truncated:
      out = KrylovSolver(row, table, options.krylov)
                .truncated_response(excitation, omega_ratio, &s.truncated_residual);
      break;
    case SolverChoice::Dense:
    case SolverChoice::Auto:
      out = response_physical(row, table, excitation, omega_ratio);
      break;
  }
  if (summary != nullptr) *summary = s;
  return out;
}

EigenResult fast_eigen(const BladeRow& row, const AeroTable& table, const FastOptions& options,
                       FastSummary* summary) {
  FastSummary s;
  s.plan = plan_for(row, SolveRequest::AllEigenvalues, 1, options);
  EigenResult out;
  switch (s.plan.solver) {
    case SolverChoice::Tuned: {
      const TunedSymbol tuned(row, table);
      for (const TunedMode& m : tuned.eigen()) out.modes.push_back(tuned.expand(m));
      break;
    }
    case SolverChoice::Woodbury: {
      SecularEigenOptions o = options.secular;
      if (options.reference) o.reference = options.reference;
      out = eigen_secular(row, table, o, &s.secular);
      break;
    }
    case SolverChoice::Dense:
    case SolverChoice::Auto:
      out = eigen_physical(row, table);
      break;
    default:
      not_for(s.plan.solver, SolveRequest::AllEigenvalues);
  }
  if (summary != nullptr) *summary = s;
  return out;
}

EigenResult fast_least_stable(const BladeRow& row, const AeroTable& table,
                              const FastOptions& options, FastSummary* summary) {
  FastSummary s;
  s.plan = plan_for(row, SolveRequest::LeastStable, 1, options);
  const int count = options.least_stable.count;
  EigenResult out;
  switch (s.plan.solver) {
    case SolverChoice::Krylov:
      out = least_stable_eigen(row, table, options.least_stable, &s.least_stable);
      break;
    case SolverChoice::Tuned:
    case SolverChoice::Woodbury:
    case SolverChoice::Dense:
    case SolverChoice::Auto: {
      FastOptions all = options;
      all.solver = s.plan.solver;
      out = fast_eigen(row, table, all, nullptr);  // already least stable first
      if (static_cast<int>(out.modes.size()) > count) out.modes.resize(count);
      break;
    }
    default:
      not_for(s.plan.solver, SolveRequest::LeastStable);
  }
  if (summary != nullptr) *summary = s;
  return out;
}

}  // namespace bladerow
