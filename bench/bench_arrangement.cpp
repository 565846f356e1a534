// Blade arrangement (issue 15, arrangement/eigen_swap.hpp, response_swap.hpp): a swap
// evaluation from the current decomposition against a full re-solve of the swapped row, in the
// same run. Rows: NASA Rotor 12 (tests/support/rotor12.hpp: mu 258.5, r_alpha 0.5774, a 0,
// omega_h/omega0 0.357, s/c 0.534, stagger 55.6 deg), every blade "measured" (sigma = 1 % on
// omega_alpha, normal, relative, counter-based draws), Whitehead's aerodynamics at k = 0.642.
//  BM_EigenSwap/<N>/<mode>/<m>/<mass>/<tol>  one swap evaluation (mode 0 Candidates with m
//                            candidates, 1 AllRoots as configured by default: its first sweep
//                            hierarchical from N d = 512 poles on, 2 AllRoots with every step
//                            exact, hierarchical_min_size = 0), N d = 2 N (coupled); mass 1: the
//                            blades also scatter in mu (1 %), so dM != 0 and all 2d = 4 DOFs of the
//                            two slots are active (mass 0: only omega_alpha differs, 2 active);
//                            tol > 0: step_tolerance 10^-tol (0: the default); counters per
//                            evaluation: sweeps (Aberth sweeps), steps (root steps, each one
//                            evaluation of p'/p), certified (the fraction certified), tree (roots
//                            proven by the hierarchical sweep's discs)
//  BM_EigenSwapOrder/<N>/<p> AllRoots with the hierarchical first sweep of order p (at any N)
//  BM_DenseResolve/<N>/<mass> the full re-solve it replaces: assemble H of the swapped row and
//                            every eigenvalue by zgeev (statistics/row_spectrum.hpp)
//  BM_DenseEigenOnly/<N>     zgeev alone on the swapped rows' H assembled beforehand (the
//                            floor of any dense re-solve: the assembly's share of the above)
//  BM_StateRebuild/<N>       the dense decomposition with vectors + LU of V (per accepted swap)
//  BM_EigenSwapMany/<N>/<m>  10^5 swap evaluations (Candidates, m) in one iteration
//  BM_Search/<method>/<evals> a whole least-stable search (0 greedy, 1 annealing)
//  BM_ResponseSwap/<N>       one response swap (Woodbury, 2 engine orders x 41 frequencies)
//  BM_ResponseDense/<N>      the dense re-solve of the same (41 LUs)
// Run: build/bench/bench_arrangement --benchmark_counters_tabular=true
// (N = 1024: --benchmark_filter=1024; its setup, the dense decomposition of a 2048 x 2048
// complex matrix, takes minutes on a loaded 2-core machine).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "bladerow/arrangement/arrangement.hpp"
#include "bladerow/arrangement/eigen_swap.hpp"
#include "bladerow/arrangement/response_swap.hpp"
#include "bladerow/bladerow.hpp"
#include "bladerow/statistics/counter_random.hpp"
#include "linalg/dense_eigen.hpp"
#include "support/rotor12.hpp"

namespace {

using namespace bladerow;

constexpr double kK = 0.642;

BladeRow measured_row(int n, bool mass) {
  BladeRow row = make_tuned_row(n, test::rotor12::blade(), DofModel::Coupled);
  const std::uint64_t s = sample_seed(15, 0);
  for (int i = 0; i < n; ++i) {
    row.blades[static_cast<std::size_t>(i)].omega_alpha *=
        1.0 + 0.01 * counter_normal({s, static_cast<std::uint64_t>(i), 0, 0});
    if (mass) {
      row.blades[static_cast<std::size_t>(i)].mu *=
          1.0 + 0.01 * counter_normal({s, static_cast<std::uint64_t>(i), 1, 0});
    }
  }
  return row;
}

struct Fixture {
  BladeRow row;
  AeroTable table;
  PhysicalAero aero;
  std::vector<std::pair<int, int>> swaps;
  bool mass;
  Fixture(int n, bool with_mass) : row(measured_row(n, with_mass)), mass(with_mass) {
    AeroSource source = AeroSource::whitehead(test::rotor12::geometry());
    table = source.table(n, 0.0, kK);
    aero = physical_aero(row, table, kK);
    const std::uint64_t s = sample_seed(16, 0);
    for (std::uint64_t i = 0; i < 256; ++i) {
      const int a = static_cast<int>(counter_uniform({s, i, 0, 0}) * n) % n;
      int b = static_cast<int>(counter_uniform({s, i, 1, 0}) * n) % n;
      if (a == b) b = (a + 1) % n;
      swaps.emplace_back(a, b);
    }
  }
  BladeRow swapped(std::size_t i) const {
    BladeRow r = row;
    std::swap(r.blades[static_cast<std::size_t>(swaps[i].first)],
              r.blades[static_cast<std::size_t>(swaps[i].second)]);
    return r;
  }
};

const Fixture& fixture(int n, bool mass = false) {
  static std::vector<std::unique_ptr<Fixture>> cache;
  for (const auto& f : cache) {
    if (f->row.size() == n && f->mass == mass) return *f;
  }
  cache.push_back(std::make_unique<Fixture>(n, mass));
  return *cache.back();
}

const EigenSwapState& state(int n, bool mass = false) {
  static std::vector<std::pair<bool, std::unique_ptr<EigenSwapState>>> cache;
  for (const auto& [m, s] : cache) {
    if (s->row().size() == n && m == mass) return *s;
  }
  const Fixture& f = fixture(n, mass);
  cache.emplace_back(mass, std::make_unique<EigenSwapState>(f.row, f.table, f.aero));
  return *cache.back().second;
}

void BM_EigenSwap(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const bool mass = st.range(3) == 1;
  const Fixture& f = fixture(n, mass);
  const EigenSwapState& s = state(n, mass);
  EigenSwapOptions o;
  o.all_roots = st.range(1) >= 1;
  if (st.range(1) == 2) o.hierarchical_min_size = 0;
  o.candidates = static_cast<int>(st.range(2));
  if (st.range(4) > 0) o.step_tolerance = std::pow(10.0, -static_cast<double>(st.range(4)));
  std::size_t i = 0;
  double sum = 0.0;
  double sweeps = 0.0;
  double steps = 0.0;
  double certified = 0.0;
  double tree = 0.0;
  for (auto _ : st) {
    const auto& [a, b] = f.swaps[i++ % f.swaps.size()];
    const EigenSwapResult r = s.evaluate_swap(a, b, o);
    tree += r.hierarchical_discs;
    sum += r.mu_bar;
    sweeps += r.iterations;
    steps += r.evaluations;
    certified += r.certified ? 1.0 : 0.0;
  }
  st.counters["sweeps"] = benchmark::Counter(sweeps, benchmark::Counter::kAvgIterations);
  st.counters["steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
  st.counters["certified"] = benchmark::Counter(certified, benchmark::Counter::kAvgIterations);
  st.counters["tree"] = benchmark::Counter(tree, benchmark::Counter::kAvgIterations);
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_EigenSwap)
    ->Args({56, 0, 4, 0, 0})
    ->Args({56, 0, 8, 0, 0})
    ->Args({56, 1, 8, 0, 0})
    ->Args({56, 0, 4, 1, 0})
    ->Args({56, 1, 8, 1, 0})
    ->Args({56, 0, 4, 0, 14})
    ->Args({56, 0, 4, 0, 12})
    ->Args({56, 0, 4, 0, 10})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EigenSwap)
    ->Args({1024, 0, 4, 0, 0})
    ->Args({1024, 0, 8, 0, 0})
    ->Args({1024, 1, 8, 0, 0})
    ->Args({1024, 2, 8, 0, 0})
    ->Args({256, 2, 8, 0, 0})
    ->Args({512, 1, 8, 0, 0})
    ->Args({512, 2, 8, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);

// AllRoots with the hierarchical first sweep of order p (EigenSwapOptions::hierarchical_order).
void BM_EigenSwapOrder(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const Fixture& f = fixture(n);
  const EigenSwapState& s = state(n);
  EigenSwapOptions o;
  o.all_roots = true;
  o.hierarchical_min_size = 1;
  o.hierarchical_order = static_cast<int>(st.range(1));
  std::size_t i = 0;
  double sum = 0.0, steps = 0.0, certified = 0.0, tree = 0.0;
  for (auto _ : st) {
    const auto& [a, b] = f.swaps[i++ % f.swaps.size()];
    const EigenSwapResult r = s.evaluate_swap(a, b, o);
    sum += r.mu_bar;
    steps += r.evaluations;
    certified += r.certified ? 1.0 : 0.0;
    tree += r.hierarchical_discs;
  }
  st.counters["steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
  st.counters["certified"] = benchmark::Counter(certified, benchmark::Counter::kAvgIterations);
  st.counters["tree"] = benchmark::Counter(tree, benchmark::Counter::kAvgIterations);
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_EigenSwapOrder)
    ->Args({1024, 8})
    ->Args({1024, 20})
    ->Args({256, 12})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);

void BM_DenseResolve(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const Fixture& f = fixture(n, st.range(1) == 1);
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : st) sum += dense_max_mu_bar(f.swapped(i++ % f.swaps.size()), f.table, f.aero);
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_DenseResolve)->Args({56, 0})->Args({56, 1})->Unit(benchmark::kMillisecond);
// The N = 1024 re-solve (zgeev on 2048 x 2048): two iterations.
BENCHMARK(BM_DenseResolve)->Args({1024, 0})->Unit(benchmark::kMillisecond)->Iterations(2);

// H = K^{-1}(M + A_phys) of a row (fast/row_impedance.hpp), assembled outside the timing.
Eigen::MatrixXcd dense_h(const BladeRow& row, const PhysicalAero& aero) {
  const double omega0 = reference_frequency(row);
  Eigen::MatrixXcd h = aero.A_phys;
  const int d = dofs_per_blade(row.dof);
  for (int s = 0; s < row.size(); ++s) {
    const ImpedanceBlocks b =
        impedance_blocks(row.blades[static_cast<std::size_t>(s)], omega0, row.dof);
    h.block(s * d, s * d, d, d) += b.mass;
    h.block(s * d, 0, d, h.cols()) =
        b.stiffness.cwiseInverse().asDiagonal() * h.block(s * d, 0, d, h.cols());
  }
  return h;
}

void BM_DenseEigenOnly(benchmark::State& st) {
  const Fixture& f = fixture(static_cast<int>(st.range(0)));
  std::vector<Eigen::MatrixXcd> hs;
  for (std::size_t i = 0; i < 16; ++i) hs.push_back(dense_h(f.swapped(i), f.aero));
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : st) {
    const auto e = detail::dense_eigen(hs[i++ % hs.size()], detail::EigenvectorSides::None);
    double best = -1e300;
    for (Eigen::Index j = 0; j < e.values.size(); ++j) {
      best = std::max(best, frequency_from_gamma(e.values(j)).mu_bar);
    }
    sum += best;
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_DenseEigenOnly)->Arg(56)->Unit(benchmark::kMillisecond);

void BM_StateRebuild(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const Fixture& f = fixture(n);
  std::size_t i = 0;
  for (auto _ : st) {
    const EigenSwapState s(f.swapped(i++ % f.swaps.size()), f.table, f.aero);
    benchmark::DoNotOptimize(s.max_mu_bar());
  }
}
BENCHMARK(BM_StateRebuild)->Arg(56)->Unit(benchmark::kMillisecond);

void BM_EigenSwapMany(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const Fixture& f = fixture(n);
  const EigenSwapState& s = state(n);
  EigenSwapOptions o;
  o.candidates = static_cast<int>(st.range(1));
  double sum = 0.0;
  for (auto _ : st) {
    for (std::size_t i = 0; i < 100000; ++i) {
      const auto& [a, b] = f.swaps[i % f.swaps.size()];
      sum += s.evaluate_swap(a, b, o).mu_bar;
    }
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_EigenSwapMany)->Args({56, 4})->Args({56, 8})->Unit(benchmark::kSecond)->Iterations(1);

// A whole search (optimise_arrangement): least stable mu_bar at k = 0.642, Candidates with
// m = 4, no random orders; method 0 greedy (3 restarts), 1 annealing.
void BM_Search(benchmark::State& st) {
  const Fixture& f = fixture(56);
  for (auto _ : st) {
    Problem p(f.row, AeroSource::whitehead(test::rotor12::geometry()));
    ArrangementOptions o;
    o.method = st.range(0) == 0 ? SearchMethod::Greedy : SearchMethod::Annealing;
    o.evaluations = st.range(1);
    o.random_orders = 0;
    o.candidates = 4;
    const ArrangementResult r =
        optimise_arrangement(p, ArrangementObjective::least_stable({kK}), {}, o);
    st.counters["accepted"] = static_cast<double>(r.accepted);
    st.counters["refused"] = static_cast<double>(r.refused);
    st.counters["given_mu"] = r.given.cost;
    st.counters["optimised_mu"] = r.optimised.cost;
    st.counters["recheck"] = r.recheck_difference;
  }
}
BENCHMARK(BM_Search)->Args({0, 10000})->Args({1, 10000})->Unit(benchmark::kSecond)->Iterations(1);

std::vector<double> band41() {
  FrequencyBand b;
  b.omega_min = 0.96;
  b.omega_max = 1.04;
  b.points = 41;
  return b.ratios();
}

void BM_ResponseSwap(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const Fixture& f = fixture(n);
  const ResponseSwapState s(f.row, f.aero, {11, 23}, band41());
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : st) {
    const auto& [a, b] = f.swaps[i++ % f.swaps.size()];
    sum += s.evaluate_swap(a, b).front();
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_ResponseSwap)->Arg(56)->Unit(benchmark::kMicrosecond);

void BM_ResponseDense(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const Fixture& f = fixture(n);
  const std::vector<double> ratios = band41();
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : st) {
    sum += dense_response_peaks(f.swapped(i++ % f.swaps.size()), f.aero, {11, 23}, ratios).front();
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_ResponseDense)->Arg(56)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
