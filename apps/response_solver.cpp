#include "response_solver.hpp"

#include <algorithm>
#include <climits>
#include <optional>
#include <stdexcept>

#include "bladerow/fast/krylov_solver.hpp"
#include "bladerow/fast/mistuned_set.hpp"
#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/fast/schur_sweep.hpp"
#include "bladerow/fast/tuned_symbol.hpp"
#include "bladerow/fast/woodbury_solver.hpp"
#include "bladerow/solvers/aeroelastic_system.hpp"
#include "bladerow/solvers/eigen_solve.hpp"

namespace bladerow::cli {

struct ResponseSolver::Impl {
  Impl(const BladeRow& r, const AeroTable& t, const RunSpec& s) : row(r), table(t), run(s) {}

  const BladeRow& row;
  const AeroTable& table;
  const RunSpec& run;

  std::vector<ComplexFrequency> resonances;
  bool have_resonances = false;
  std::string source = "none";
  ResponseReport report;
  bool prepared = false;

  SolverChoice path = SolverChoice::Auto;  // the library path once prepared (Dense: `system`)
  std::optional<AeroelasticSystem> system;
  std::optional<TunedSymbol> tuned;
  std::optional<WoodburySolver> woodbury;
  std::optional<KrylovSolver> krylov;
  std::optional<SchurSweep> schur;

  const SolverSpec& spec() const { return run.solver_spec; }
  bool refine() const { return run.response->refine; }

  void set_resonances(std::vector<ComplexFrequency> f, const char* from) {
    resonances = std::move(f);
    have_resonances = true;
    source = from;
  }

  /// The tuned symbol of a row whose kept-DOF blocks are all the reference blade's (choose_solver's
  /// Tuned: a TorsionOnly row may still differ in omega_h).
  void build_tuned() {
    if (is_tuned(row)) {
      tuned.emplace(row, table);
    } else {
      const RowImpedance model(row, table);
      tuned.emplace(model, most_common_blade(row));
    }
  }

  void record(const KrylovSummary& k) {
    report.max_gmres_iterations = std::max(report.max_gmres_iterations, k.gmres.iterations);
    report.max_gmres_residual = std::max(report.max_gmres_residual, k.gmres.relative_residual);
    if (!k.gmres.converged()) ++report.gmres_not_converged;
  }
};

ResponseSolver::ResponseSolver(const BladeRow& row, const AeroTable& table, const RunSpec& run)
    : impl_(std::make_unique<Impl>(row, table, run)) {
  Impl& m = *impl_;
  const SolverSpec& spec = m.spec();
  const std::optional<SolverChoice> forced = forced_path(run.solver);
  if (is_dense_method(run.solver)) {
    // The dense formulations of solvers/ ("dense" is the library's physical one).
    const Formulation f =
        run.solver == Method::DenseEMatrix ? Formulation::EMatrix : Formulation::Physical;
    m.system = assemble_system(row, table, f);
    m.report.path = f == Formulation::EMatrix ? "dense-e-matrix" : "dense-physical";
    m.report.reason = "solver.method '" + spec.method + "': one dense LU per frequency";
    m.path = SolverChoice::Dense;
    if (m.refine()) {
      std::vector<ComplexFrequency> f_list;
      for (const Eigenmode& e : solve_eigen(*m.system).modes) f_list.push_back(e.frequency);
      m.set_resonances(std::move(f_list), "dense eigen-solve");
    }
    m.prepared = true;
    return;
  }
  const SolverPlan plan = choose_solver(row, SolveRequest::Sweep, 1, std::nullopt, spec.threads);
  if (forced == SolverChoice::Tuned || (!forced && plan.solver == SolverChoice::Tuned)) {
    m.build_tuned();
    std::vector<ComplexFrequency> f_list;
    for (const TunedMode& t : m.tuned->eigen()) f_list.push_back(t.frequency);
    m.set_resonances(std::move(f_list), "tuned symbol");
    return;
  }
  const long long n = static_cast<long long>(row.size()) * dofs_per_blade(row.dof);
  if (forced == SolverChoice::Schur || (m.refine() && n <= kAllResonancesMaxUnknowns)) {
    m.schur.emplace(row, table);
    std::vector<ComplexFrequency> f_list;
    const Eigen::VectorXcd gammas = m.schur->eigenvalues();
    for (Eigen::Index i = 0; i < gammas.size(); ++i)
      f_list.push_back(frequency_from_gamma(gammas(i)));
    m.set_resonances(std::move(f_list), "Schur form");
  }
}

ResponseSolver::~ResponseSolver() = default;

bool ResponseSolver::has_resonances() const {
  return impl_->have_resonances;
}
const std::vector<ComplexFrequency>& ResponseSolver::resonances() const {
  return impl_->resonances;
}
const std::string& ResponseSolver::resonance_source() const {
  return impl_->source;
}
const ResponseReport& ResponseSolver::report() const {
  return impl_->report;
}

void ResponseSolver::prepare(long solves) {
  Impl& m = *impl_;
  if (m.prepared) return;
  m.prepared = true;
  const SolverSpec& spec = m.spec();
  const int frequencies = static_cast<int>(std::clamp<long>(solves, 1, INT_MAX));
  SolverPlan plan =
      choose_solver(m.row, SolveRequest::Sweep, frequencies, std::nullopt, spec.threads);
  m.report.mistuned = plan.mistuned;
  if (const std::optional<SolverChoice> forced = forced_path(m.run.solver)) {
    plan.solver = *forced;
    plan.reason = "forced by solver.method";
  }
  m.path = plan.solver;
  m.report.path = ToString(plan.solver);
  m.report.reason = plan.reason;
  switch (plan.solver) {
    case SolverChoice::Tuned:
      if (!m.tuned) m.build_tuned();
      break;
    case SolverChoice::Woodbury:
      m.woodbury.emplace(m.row, m.table);
      break;
    case SolverChoice::Krylov:
    case SolverChoice::Truncated: {
      KrylovOptions o;
      o.threads = spec.threads;
      m.krylov.emplace(m.row, m.table, o);
      break;
    }
    case SolverChoice::Schur:
      if (!m.schur) m.schur.emplace(m.row, m.table);
      break;
    case SolverChoice::Dense:
      m.system = assemble_system(m.row, m.table, Formulation::Physical);
      break;
    case SolverChoice::Auto:
      throw std::logic_error("choose_solver returned auto");
  }
  if (plan.solver != SolverChoice::Schur) m.schur.reset();  // only its eigenvalues were needed
}

ForcedResponse ResponseSolver::response(const WakeExcitation& excitation, double omega_ratio) {
  Impl& m = *impl_;
  if (!m.prepared) prepare(1);
  ++m.report.solves;
  switch (m.path) {
    case SolverChoice::Tuned:
      return m.tuned->response(excitation, omega_ratio);
    case SolverChoice::Woodbury:
      return m.woodbury->response(excitation, omega_ratio);
    case SolverChoice::Krylov: {
      KrylovSummary k;
      ForcedResponse out = m.krylov->response(excitation, omega_ratio, &k);
      m.record(k);
      return out;
    }
    case SolverChoice::Truncated: {
      double residual = 0.0;
      ForcedResponse out = m.krylov->truncated_response(excitation, omega_ratio, &residual);
      m.report.max_truncated_residual = std::max(m.report.max_truncated_residual, residual);
      return out;
    }
    case SolverChoice::Schur:
      return m.schur->response(excitation, omega_ratio);
    case SolverChoice::Dense:
      return solve_response(*m.system, excitation, omega_ratio);
    case SolverChoice::Auto:
      break;
  }
  throw std::logic_error("response path not prepared");
}

std::vector<ForcedResponse> ResponseSolver::sweep(const WakeExcitation& excitation,
                                                  const std::vector<double>& omega_ratios) {
  Impl& m = *impl_;
  if (!m.prepared) prepare(static_cast<long>(omega_ratios.size()));
  switch (m.path) {
    case SolverChoice::Woodbury:
      m.report.solves += static_cast<long>(omega_ratios.size());
      return m.woodbury->sweep(excitation, omega_ratios);
    case SolverChoice::Krylov: {
      std::vector<KrylovSummary> summaries;
      std::vector<ForcedResponse> out = m.krylov->sweep(excitation, omega_ratios, &summaries);
      for (const KrylovSummary& k : summaries) m.record(k);
      m.report.solves += static_cast<long>(omega_ratios.size());
      return out;
    }
    case SolverChoice::Schur:
      m.report.solves += static_cast<long>(omega_ratios.size());
      return m.schur->sweep(excitation, omega_ratios);
    default: {
      std::vector<ForcedResponse> out;
      out.reserve(omega_ratios.size());
      for (const double w : omega_ratios) out.push_back(response(excitation, w));
      return out;
    }
  }
}

}  // namespace bladerow::cli
