#include "modes_solver.hpp"

#include "analysis_paths.hpp"
#include "bladerow/fast/fast_solve.hpp"
#include "bladerow/fast/mistuned_set.hpp"
#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/fast/tuned_symbol.hpp"

namespace bladerow::cli {
namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

/// The first `count` modes of the tuned symbol (least stable first), expanded to blades: O(N)
/// each, where expanding every mode would hold N d x N amplitudes.
EigenResult tuned_least_stable(const BladeRow& row, const AeroTable& table, int count) {
  std::optional<TunedSymbol> tuned;
  if (is_tuned(row)) {
    tuned.emplace(row, table);
  } else {  // equal in the kept DOFs (choose_solver's m = 0), e.g. omega_h of a torsion-only row
    const RowImpedance model(row, table);
    tuned.emplace(model, most_common_blade(row));
  }
  const std::vector<TunedMode> modes = tuned->eigen();
  EigenResult out;
  for (std::size_t i = 0; i < modes.size() && static_cast<int>(i) < count; ++i)
    out.modes.push_back(tuned->expand(modes[i]));
  return out;
}

void keep(EigenResult& res, int count) {
  if (static_cast<int>(res.modes.size()) > count) res.modes.resize(static_cast<std::size_t>(count));
}

}  // namespace

EigenResult solve_modes(const RunSpec& run, const BladeRow& row, FlutterEngine& engine, double k,
                        ModesReport& report) {
  const SolverSpec& spec = run.solver_spec;
  const std::optional<int> count = run.modes->count;
  report = ModesReport();
  const bool dense = is_dense_method(run.solver);
  const std::optional<SolverChoice> forced = forced_path(run.solver);

  if (!count || dense) {
    EigenResult res;
    if (run.solver == Method::Woodbury) {
      SecularEigenSummary s;
      res = eigen_secular(row, engine.table(k), SecularEigenOptions{}, &s);
      report.path = "woodbury";
      report.reason = "forced by solver.method: the secular equation (fast/secular_eigen.hpp)";
      report.has_secular = true;
      report.secular = s;
      report.certified = s.complete;
    } else {
      res = engine.eigen(row, k, &report.path);
      report.reason = count ? "solver.method '" + spec.method + "': every mode, the first kept"
                            : "every mode: the flutter engine's eigen-solver";
      report.certified = true;  // every eigenvalue computed
    }
    if (count) keep(res, *count);
    return res;
  }

  const AeroTable& table = engine.table(k);
  SolverPlan plan = choose_solver(row, SolveRequest::LeastStable);
  if (forced) {
    plan.solver = *forced;
    plan.reason = "forced by solver.method";
  } else if (plan.solver == SolverChoice::Woodbury) {
    const double n = static_cast<double>(row.size()) * dofs_per_blade(row.dof);
    const double bytes = modes_bytes(row.size(), n);
    if (bytes > spec.memory_limit_gib * kGiB) {
      plan.solver = SolverChoice::Krylov;
      plan.reason += "; but the secular equation would keep all N d modes (" + format_bytes(bytes) +
                     "): shift-invert Arnoldi";
    }
  }
  report.path = ToString(plan.solver);
  report.reason = plan.reason;
  if (plan.solver == SolverChoice::Tuned) {
    report.certified = true;
    return tuned_least_stable(row, table, *count);
  }
  if (plan.solver == SolverChoice::Woodbury) {
    EigenResult res = eigen_secular(row, table, SecularEigenOptions{}, &report.secular);
    report.has_secular = true;
    report.certified = report.secular.complete;
    keep(res, *count);
    return res;
  }
  FastOptions o;
  o.solver = plan.solver;
  o.least_stable.count = *count;
  FastSummary s;
  EigenResult res = fast_least_stable(row, table, o, &s);
  if (plan.solver == SolverChoice::Krylov) {
    report.has_least_stable = true;
    report.least_stable = s.least_stable;
    report.certified = s.least_stable.certified;
  } else {
    report.certified = true;  // dense: every eigenvalue computed
  }
  return res;
}

}  // namespace bladerow::cli
