#include "bladerow/fast/solver_choice.hpp"

#include <algorithm>
#include <stdexcept>

#include "bladerow/fast/mistuned_set.hpp"
#include "bladerow/fast/row_impedance.hpp"

namespace bladerow {

std::string ToString(SolverChoice choice) {
  switch (choice) {
    case SolverChoice::Auto:
      return "auto";
    case SolverChoice::Dense:
      return "dense";
    case SolverChoice::Tuned:
      return "tuned";
    case SolverChoice::Woodbury:
      return "woodbury";
    case SolverChoice::Krylov:
      return "krylov";
    case SolverChoice::Schur:
      return "schur";
    case SolverChoice::Truncated:
      return "truncated";
  }
  return "?";
}

SolverChoice SolverChoiceFromString(const std::string& name) {
  for (SolverChoice c :
       {SolverChoice::Auto, SolverChoice::Dense, SolverChoice::Tuned, SolverChoice::Woodbury,
        SolverChoice::Krylov, SolverChoice::Schur, SolverChoice::Truncated}) {
    if (ToString(c) == name) return c;
  }
  throw std::invalid_argument("unknown solver '" + name +
                              "' (admissible: auto, dense, tuned, woodbury, krylov, schur, "
                              "truncated)");
}

std::string ToString(SolveRequest request) {
  switch (request) {
    case SolveRequest::Response:
      return "response";
    case SolveRequest::Sweep:
      return "sweep";
    case SolveRequest::AllEigenvalues:
      return "all-eigenvalues";
    case SolveRequest::LeastStable:
      return "least-stable";
  }
  return "?";
}

SolveRequest SolveRequestFromString(const std::string& name) {
  for (SolveRequest r : {SolveRequest::Response, SolveRequest::Sweep, SolveRequest::AllEigenvalues,
                         SolveRequest::LeastStable}) {
    if (ToString(r) == name) return r;
  }
  throw std::invalid_argument("unknown request '" + name +
                              "' (admissible: response, sweep, all-eigenvalues, least-stable)");
}

namespace {
// m counted on the kept DOFs (a blade that differs only in a dropped DOF is not mistuned).
int count_mistuned(const BladeRow& row, const BladeProperties& reference) {
  const double omega0 = reference_frequency(row);
  const ImpedanceBlocks ref = impedance_blocks(reference, omega0, row.dof);
  int m = 0;
  for (int s : mistuned_blades(row, reference)) {
    const ImpedanceBlocks b = impedance_blocks(row.blades[s], omega0, row.dof);
    if (b.mass != ref.mass || b.stiffness != ref.stiffness) ++m;
  }
  return m;
}
}  // namespace

SolverPlan choose_solver(const BladeRow& row, SolveRequest request, int frequencies,
                         const std::optional<BladeProperties>& reference, int threads) {
  row.validate();
  if (frequencies < 1) {
    throw std::invalid_argument("choose_solver: frequencies must be >= 1");
  }
  SolverPlan plan;
  const BladeProperties ref = reference ? *reference : most_common_blade(row);
  plan.common_axis = has_common_elastic_axis(row) && ref.a == row.blades.front().a;
  plan.mistuned = plan.common_axis ? count_mistuned(row, ref) : row.size();
  const int d = dofs_per_blade(row.dof);
  const long long n = static_cast<long long>(row.size()) * d;
  const long long md = static_cast<long long>(plan.mistuned) * d;
  if (plan.common_axis && plan.mistuned == 0) {
    plan.solver = SolverChoice::Tuned;
    plan.reason = "tuned row: per-r symbol";
    return plan;
  }
  const bool eigen =
      request == SolveRequest::AllEigenvalues || request == SolveRequest::LeastStable;
  if (plan.common_axis && md <= (eigen ? 48 : 64)) {
    plan.solver = SolverChoice::Woodbury;
    plan.reason = "m d = " + std::to_string(md) + " mistuned DOFs on a common axis: low rank";
    return plan;
  }
  switch (request) {
    case SolveRequest::Response:
      plan.solver = n <= 16 ? SolverChoice::Dense : SolverChoice::Krylov;
      plan.reason = n <= 16 ? "tiny row" : "every blade mistuned: GMRES + KLU";
      break;
    case SolveRequest::Sweep: {
      // Cost model from bench/RESULTS.md (bench_fast_sweep BM_SweepSchur / BM_SweepKrylov, one
      // thread; n here is N d). Schur path: the Schur form of H (LAPACK zgees) ~3.3e-9 n^3 +
      // 3.5e-7 n^2 s once, then ~4e-10 n^2 + 2.5e-8 n s per frequency (blocked back
      // substitution, X = U Y, output); Krylov path: GMRES + KLU refactorisation ~1e-6 N s per
      // frequency, divided by the sweep's threads (the Schur path runs on one). Coupled rows,
      // one thread: Schur pays from ~65 frequencies on at N = 28, ~190 at N = 56, ~630 at
      // N = 112.
      const double nd = static_cast<double>(n), f = static_cast<double>(frequencies);
      const double krylov = 1e-6 * (nd / d) * f / std::max(1, threads);
      const double schur =
          3.3e-9 * nd * nd * nd + 3.5e-7 * nd * nd + (4e-10 * nd * nd + 2.5e-8 * nd) * f;
      if (n <= 512 && frequencies >= 4 && schur < krylov) {
        plan.solver = SolverChoice::Schur;
        plan.reason = std::to_string(frequencies) + " frequencies amortise one Schur form";
      } else {
        plan.solver = n <= 16 ? SolverChoice::Dense : SolverChoice::Krylov;
        plan.reason = n <= 16 ? "tiny row" : "GMRES + KLU per frequency (refactor)";
      }
    } break;
    case SolveRequest::AllEigenvalues:
      plan.solver = SolverChoice::Dense;
      plan.reason = "all eigenvalues of a row with many mistuned blades: dense Schur";
      break;
    case SolveRequest::LeastStable:
      plan.solver = n <= 400 ? SolverChoice::Dense : SolverChoice::Krylov;
      plan.reason = n <= 400 ? "small row: dense eigen-solve" : "shift-invert Arnoldi";
      break;
  }
  return plan;
}

}  // namespace bladerow
