// Timing of Whitehead's cascade coefficients at the default resolution (AeroOptions{}), and of
// the k-interpolant of a whole row (aero/aero_interpolant.hpp).
//   build-aero/bench/bench_aero --benchmark_counters_tabular=true
// Rotor-12 geometry (Kaza & Kielb table 1): s/c = 0.534, stagger 55.6 deg (= 90 - 34.4, see
// cascade_geometry.hpp), k = 0.642, elastic axis a = 0, N = 56 blades.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "aero/cascade_phase.hpp"
#include "aero/resolution.hpp"
#include "aero/upstream_rule.hpp"
#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/aero/whitehead.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRotor12Blades = 56;
constexpr double kRotor12K = 0.642;
constexpr double kRotor12Axis = 0.0;

bladerow::CascadeGeometry rotor12(double gap_chord = 0.534) {
  bladerow::CascadeGeometry g;
  g.gap_chord = gap_chord;
  g.stagger = 55.6 * kPi / 180.0;
  return g;
}

// (a) One full set (six coefficients) at beta = 2 pi 8 / 56.
void BM_Rotor12SinglePhase(benchmark::State& state) {
  const bladerow::CascadeGeometry g = rotor12();
  const double beta = 2.0 * kPi * 8.0 / kRotor12Blades;
  for (auto _ : state) {
    bladerow::AeroCoefficients c = bladerow::cascade_coefficients(g, kRotor12K, beta, kRotor12Axis);
    benchmark::DoNotOptimize(c);
  }
  state.counters["per_beta"] = benchmark::Counter(
      1.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Rotor12SinglePhase)->Unit(benchmark::kMicrosecond);

// (a') The same with a new k at every call: nothing k-dependent is reused (the
// beta-independent terms of the last k are otherwise kept per thread).
void BM_Rotor12SinglePhaseNewK(benchmark::State& state) {
  const bladerow::CascadeGeometry g = rotor12();
  const double beta = 2.0 * kPi * 8.0 / kRotor12Blades;
  double k = kRotor12K;
  for (auto _ : state) {
    k = k == kRotor12K ? kRotor12K * (1.0 + 1e-9) : kRotor12K;
    bladerow::AeroCoefficients c = bladerow::cascade_coefficients(g, k, beta, kRotor12Axis);
    benchmark::DoNotOptimize(c);
  }
  state.counters["per_beta"] = benchmark::Counter(
      1.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Rotor12SinglePhaseNewK)->Unit(benchmark::kMicrosecond);

// (b) All 56 interblade phase angles beta_r = 2 pi r / 56.
void BM_Rotor12AllPhases(benchmark::State& state) {
  const bladerow::CascadeGeometry g = rotor12();
  for (auto _ : state) {
    std::vector<bladerow::AeroCoefficients> all =
        bladerow::cascade_coefficients_all(g, kRotor12K, kRotor12Blades, kRotor12Axis);
    benchmark::DoNotOptimize(all.data());
    benchmark::ClobberMemory();
  }
  state.counters["per_beta"] = benchmark::Counter(
      kRotor12Blades, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Rotor12AllPhases)->Unit(benchmark::kMicrosecond);

// (b') The same with a new k at every call (issue 11's "cold" table: nothing k-dependent of
// the last call is reused; only the k-independent collocation grid is kept).
void BM_Rotor12AllPhasesNewK(benchmark::State& state) {
  const bladerow::CascadeGeometry g = rotor12();
  double k = kRotor12K;
  for (auto _ : state) {
    k = k == kRotor12K ? kRotor12K * (1.0 + 1e-9) : kRotor12K;
    std::vector<bladerow::AeroCoefficients> all =
        bladerow::cascade_coefficients_all(g, k, kRotor12Blades, kRotor12Axis);
    benchmark::DoNotOptimize(all.data());
    benchmark::ClobberMemory();
  }
  state.counters["per_beta"] = benchmark::Counter(
      kRotor12Blades, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Rotor12AllPhasesNewK)->Unit(benchmark::kMicrosecond);

// (c) One set at the Rotor-12 stagger, k and beta for s/c = state.range(0) / 100.
void BM_SinglePhaseByGap(benchmark::State& state) {
  const double gap_chord = 0.01 * static_cast<double>(state.range(0));
  const bladerow::CascadeGeometry g = rotor12(gap_chord);
  const double beta = 2.0 * kPi * 8.0 / kRotor12Blades;
  for (auto _ : state) {
    bladerow::AeroCoefficients c = bladerow::cascade_coefficients(g, kRotor12K, beta, kRotor12Axis);
    benchmark::DoNotOptimize(c);
  }
  state.counters["gap_chord"] = gap_chord;
  state.counters["per_beta"] = benchmark::Counter(
      1.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SinglePhaseByGap)
    ->ArgName("gap_chord_x100")
    ->Apply([](benchmark::internal::Benchmark* b) {
      for (const int percent : {50, 100, 200}) b->Arg(percent);  // s/c = 0.5, 1, 2
    })
    ->Unit(benchmark::kMicrosecond);

// (d) One more k for all 56 phase angles once the per-beta part (one LU, the moments of the
// upstream functional) is kept: what each node of the interpolant costs. detail API.
void BM_Rotor12KeptPhasesNewK(benchmark::State& state) {
  namespace d = bladerow::detail;
  const bladerow::CascadeGeometry g = rotor12();
  const double s = 2.0 * g.gap_chord;
  const d::CollocationGrid& grid =
      d::collocation_grid(d::resolve_terms(bladerow::AeroOptions{}, s, g.stagger, kRotor12K));
  const d::UpstreamRule rule = d::upstream_rule(s, g.stagger, kRotor12K);
  std::vector<d::CascadePhase> phases;
  for (int r = 0; r < kRotor12Blades; ++r) {
    phases.emplace_back(grid, d::RowKernel(s, g.stagger, 2.0 * kPi * r / kRotor12Blades), rule);
  }
  double k = kRotor12K;
  for (auto _ : state) {
    k = k == kRotor12K ? kRotor12K * (1.0 + 1e-9) : kRotor12K;
    const d::FrequencyTerms terms(grid, rule, k);
    for (const d::CascadePhase& phase : phases) {
      bladerow::AeroCoefficients c =
          d::coefficients_from_forces(phase.forces(terms), k, kRotor12Axis);
      benchmark::DoNotOptimize(c);
    }
  }
  state.counters["per_beta"] = benchmark::Counter(
      kRotor12Blades, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Rotor12KeptPhasesNewK)->Unit(benchmark::kMicrosecond);

// (e) Interpolant of the N = 56 table over k in [0.05, 3] (default tolerance 1e-10): build.
constexpr double kInterpKMin = 0.05, kInterpKMax = 3.0;
void BM_Rotor12InterpolantBuild(benchmark::State& state) {
  const bladerow::CascadeGeometry g = rotor12();
  int nodes = 0;
  double estimate = 0.0;
  for (auto _ : state) {
    const bladerow::AeroInterpolant interp(g, kRotor12Blades, kRotor12Axis, kInterpKMin,
                                           kInterpKMax);
    nodes = interp.nodes();
    estimate = interp.error_estimate();
    benchmark::DoNotOptimize(nodes);
  }
  state.counters["nodes"] = nodes;
  state.counters["estimate"] = estimate;
  state.counters["per_k_beta"] = benchmark::Counter(
      static_cast<double>(nodes) * kRotor12Blades,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Rotor12InterpolantBuild)->Unit(benchmark::kMillisecond);

// (f) Evaluation of the built interpolant: one 56-entry table (state.range(0) = 0) or its
// k-derivative (1), at k cycling through [0.05, 3]; error = the largest relative difference
// (max over the 12 real numbers over the table magnitude, per r) from direct evaluations at 7
// of those k.
void BM_Rotor12InterpolantTable(benchmark::State& state) {
  const bladerow::CascadeGeometry g = rotor12();
  const bladerow::AeroInterpolant interp(g, kRotor12Blades, kRotor12Axis, kInterpKMin, kInterpKMax);
  const bool derivative = state.range(0) == 1;
  std::vector<double> ks;
  for (int i = 0; i < 64; ++i)
    ks.push_back(kInterpKMin * std::pow(kInterpKMax / kInterpKMin, (i + 0.37) / 64.0));
  std::size_t i = 0;
  for (auto _ : state) {
    const double k = ks[i++ % ks.size()];
    bladerow::AeroTable t = derivative ? interp.derivative(k) : interp.table(k);
    benchmark::DoNotOptimize(t.per_r.data());
  }
  if (!derivative) {
    double worst = 0.0;
    for (std::size_t j = 0; j < ks.size(); j += 9) {
      const auto t = interp.table(ks[j]);
      const auto ref = bladerow::cascade_coefficients_all(g, ks[j], kRotor12Blades, kRotor12Axis);
      for (int r = 0; r < kRotor12Blades; ++r) {
        const bladerow::AeroCoefficients& a = t.per_r[r];
        const bladerow::AeroCoefficients& b = ref[r];
        const double scale = std::max(b.motion.cwiseAbs().maxCoeff(), b.wake.cwiseAbs().maxCoeff());
        const double diff = std::max({(a.motion - b.motion).real().cwiseAbs().maxCoeff(),
                                      (a.motion - b.motion).imag().cwiseAbs().maxCoeff(),
                                      (a.wake - b.wake).real().cwiseAbs().maxCoeff(),
                                      (a.wake - b.wake).imag().cwiseAbs().maxCoeff()});
        worst = std::max(worst, diff / scale);
      }
    }
    state.counters["error"] = worst;
  }
}
BENCHMARK(BM_Rotor12InterpolantTable)
    ->ArgName("derivative")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
