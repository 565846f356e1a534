// The 10 least stable eigenvalues (largest mu_bar) of a row with every blade randomly
// mistuned (bench_fast_common.hpp): shift-invert Arnoldi (ARPACK) on the FFT/GMRES/KLU
// operator (least_stable_eigen.hpp; default options but max_shifts, see below) against the
// dense full eigen-solve of the physical formulation (solvers/eigen_solve.hpp: LAPACK zgeev;
// the E-matrix form on Eigen's solver for comparison). Setup included in both. Also all eigenvalues
// of a row with m = 1 and 4 rogue blades by the secular equation (secular_eigen.hpp) against the
// dense solve.
#include <benchmark/benchmark.h>

#include "bench_fast_common.hpp"
#include "bladerow/fast/least_stable_eigen.hpp"
#include "bladerow/fast/secular_eigen.hpp"
#include "bladerow/solvers/eigen_solve.hpp"

namespace bladerow::benchfast {
namespace {

// Times least_stable_eigen on `row` and records the summary's counters.
EigenResult time_least_stable(benchmark::State& state, const BladeRow& row,
                              const LeastStableOptions& options) {
  const AeroTable& t = table(row.size());
  LeastStableSummary s;
  EigenResult out;
  for (auto _ : state) {
    out = least_stable_eigen(row, t, options, &s);
    benchmark::DoNotOptimize(out.modes.data());
  }
  state.counters["N"] = row.size();
  state.counters["shifts"] = s.shifts;
  state.counters["circulant_shifts"] = s.circulant_shifts;
  state.counters["solves"] = s.operator_solves;
  state.counters["gmres_iterations"] = s.gmres_iterations;
  state.counters["max_residual"] = s.max_residual;
  state.counters["certified"] = s.certified ? 1 : 0;
  state.counters["found"] = s.found;
  return out;
}

// 0 Auto, 1 the truncated KLU one forced, 2 the circulant one forced, 3 the reduced one forced.
ShiftPreconditioner preconditioner_arg(std::int64_t arg) {
  if (arg == 2) return ShiftPreconditioner::Circulant;
  if (arg == 3) return ShiftPreconditioner::Reduced;
  return arg == 0 ? ShiftPreconditioner::Auto : ShiftPreconditioner::Truncated;
}

void BM_LeastStableFast(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BladeRow row = random_row(n);
  LeastStableOptions options;
  options.max_shifts = static_cast<int>(state.range(1));
  options.preconditioner = preconditioner_arg(state.range(2));
  const EigenResult out = time_least_stable(state, row, options);
  if (n <= 256) {  // the returned mu_bar list against the dense list's head
    const EigenResult dense = eigen_physical(row, table(n));
    double worst = 0.0;
    for (std::size_t i = 0; i < out.modes.size(); ++i) {
      worst = std::max(worst,
                       std::abs(out.modes[i].frequency.mu_bar - dense.modes[i].frequency.mu_bar));
    }
    state.counters["mu_bar_error_vs_dense"] = worst;
  }
}

// The same row with the elastic axes mistuned too (a: sigma = 0.01 semichords, absolute,
// seed 7): the aerodynamics become L C R with per-blade axis maps (row_impedance.hpp).
// Second argument: 0 = Auto, 1 = the truncated KLU preconditioner forced. One shift.
void BM_LeastStableAxes(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  MistuningSpec axis;
  axis.kind = MistuningKind::RandomNormal;
  axis.field = BladeField::ElasticAxis;
  axis.scale = MistuningScale::Absolute;
  axis.level = 0.01;
  axis.seed = 7;
  LeastStableOptions options;
  options.max_shifts = 1;
  options.preconditioner = preconditioner_arg(state.range(1));
  const EigenResult out = time_least_stable(state, apply_mistuning(random_row(n), axis), options);
  state.counters["mu_bar_1"] = out.modes.empty() ? 0.0 : out.modes.front().frequency.mu_bar;
}

// One subset solve of the flutter search's row (bench_flutter's BM_FlutterSearchLargeRandom:
// Rotor 12 coupled, zeta = 0, sigma = 0.005 on omega_alpha, seed 7) at one k of the search, a
// direct Whitehead table: what each of its ~50 least-stable solves costs. Arguments: N, k in
// thousandths, the preconditioner (as above, 3 = the reduced one forced), the truncated one's
// neighbours q and the Arnoldi subspace ncv (0: the defaults). At these k both shifts are on
// the torsion branch, where Auto took the truncated one before session 11 (precond 1 = that
// code's choice) and takes the reduced one now (reduced_shifts).
void BM_LeastStableSearchRow(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double k = static_cast<double>(state.range(1)) / 1000.0;
  const BladeRow row =
      apply_deviations(make_tuned_row(n, r12::blade(), DofModel::Coupled), BladeField::OmegaAlpha,
                       random_normal_deviations(n, 0.005, 7));
  AeroTable t;
  t.elastic_axis = 0.0;
  t.per_r = cascade_coefficients_all(r12::geometry(), k, n, 0.0);
  LeastStableOptions options;
  options.preconditioner = preconditioner_arg(state.range(2));
  if (state.range(3) > 0) options.krylov.neighbours = static_cast<int>(state.range(3));
  if (state.range(4) > 0) options.subspace = static_cast<int>(state.range(4));
  LeastStableSummary s;
  EigenResult out;
  for (auto _ : state) {
    out = least_stable_eigen(row, t, options, &s);
    benchmark::DoNotOptimize(out.modes.data());
  }
  state.counters["shifts"] = s.shifts;
  state.counters["circulant_shifts"] = s.circulant_shifts;
  state.counters["reduced_shifts"] = s.reduced_shifts;
  state.counters["solves"] = s.operator_solves;
  state.counters["gmres_iterations"] = s.gmres_iterations;
  state.counters["restarts"] = s.arnoldi_restarts;
  state.counters["found"] = s.found;
  state.counters["mu_bar_1"] = out.modes.empty() ? 0.0 : out.modes.front().frequency.mu_bar;
  state.counters["mu_bar_10"] = out.modes.empty() ? 0.0 : out.modes.back().frequency.mu_bar;
}

void BM_DenseEigen(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BladeRow row = random_row(n);
  const AeroTable& t = table(n);
  for (auto _ : state) {
    EigenResult out = eigen_physical(row, t);
    benchmark::DoNotOptimize(out.modes.data());
  }
  state.counters["N"] = n;
}

void BM_SecularAll(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int m = static_cast<int>(state.range(1));
  const BladeRow row = rogue_row(n, m);
  const AeroTable& t = table(n);
  SecularEigenOptions o;
  o.compute_modes = n <= 1024;
  SecularEigenSummary s;
  for (auto _ : state) {
    EigenResult out = eigen_secular(row, t, o, &s);
    benchmark::DoNotOptimize(out.modes.data());
  }
  state.counters["N"] = n;
  state.counters["m"] = m;
  state.counters["sweeps"] = s.iterations;
  state.counters["trace_error"] = s.trace_error;
  state.counters["complete"] = s.complete ? 1 : 0;
}

// The E-matrix form (eq. 10-12) on Eigen's ComplexEigenSolver, the reference that stays
// independent of LAPACK, beside BM_DenseEigen (physical form, LAPACK zgeev).
void BM_DenseEigenEMatrix(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BladeRow row = random_row(n);
  const AeroTable& t = table(n);
  for (auto _ : state) {
    EigenResult out = eigen_e_matrix(row, t);
    benchmark::DoNotOptimize(out.modes.data());
  }
  state.counters["N"] = n;
}

void BM_DenseEigenRogue(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BladeRow row = rogue_row(n, static_cast<int>(state.range(1)));
  for (auto _ : state) {
    EigenResult out = eigen_physical(row, table(n));
    benchmark::DoNotOptimize(out.modes.data());
  }
  state.counters["N"] = n;
}

// Second argument: max_shifts (2 = the default: the bending and the torsion branch; 1 = one
// shift-invert run, at the branch holding the least stable tuned mode). Third: the shift
// solves' preconditioner, 0 = Auto (the default: circulant or truncated KLU, whichever needs
// fewer GMRES iterations at the shift), 1 = the truncated KLU one forced (the only one before
// circulant_preconditioner.hpp; N = 2^14 took 587 s with it).
BENCHMARK(BM_LeastStableFast)
    ->Args({56, 2, 0})
    ->Args({256, 2, 0})
    ->Args({56, 1, 0})
    ->Args({256, 1, 0})
    ->Args({56, 1, 1})
    ->Args({256, 1, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LeastStableFast)
    ->Args({1024, 2, 0})
    ->Args({1024, 1, 0})
    ->Args({1024, 1, 1})
    ->Args({1024, 2, 1})
    ->Args({1024, 2, 2})
    ->Args({4096, 2, 0})
    ->Args({4096, 1, 0})
    ->Args({4096, 1, 1})
    ->Args({16384, 2, 0})
    ->Args({16384, 1, 0})
    ->Args({32768, 1, 0})
    ->Args({65536, 2, 0})
    ->Args({65536, 1, 0})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LeastStableAxes)
    ->Args({1024, 0})
    ->Args({1024, 1})
    ->Args({4096, 0})
    ->Args({4096, 1})
    ->Args({16384, 0})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LeastStableSearchRow)
    ->ArgNames({"N", "k_milli", "precond", "q", "ncv"})
    ->Args({1024, 1000, 0, 0, 0})
    ->Args({1024, 1000, 1, 0, 0})
    ->Args({1024, 400, 0, 0, 0})
    ->Args({1024, 400, 1, 0, 0})
    ->Args({1024, 400, 0, 0, 80})
    ->Args({4096, 400, 0, 0, 0})
    ->Args({4096, 400, 1, 0, 0})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseEigen)->Arg(56)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseEigenEMatrix)->Arg(56)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseEigen)
    ->Arg(512)
    ->Arg(1024)
    ->Arg(2048)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SecularAll)
    ->Args({56, 1})
    ->Args({56, 4})
    ->Args({256, 1})
    ->Args({256, 4})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SecularAll)
    ->Args({1024, 1})
    ->Args({1024, 4})
    ->Args({4096, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseEigenRogue)->Args({56, 1})->Args({256, 1})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bladerow::benchfast

BENCHMARK_MAIN();
