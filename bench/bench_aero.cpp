// Timing of Whitehead's cascade coefficients at the default resolution (AeroOptions{}).
// Issue 2's aim: <= 20 us per (k, beta) on one core.
//   build-infra/bench/bench_aero --benchmark_counters_tabular=true
// Rotor-12 geometry (Kaza & Kielb table 1): s/c = 0.534, stagger 55.6 deg (= 90 - 34.4, see
// cascade_geometry.hpp), k = 0.642, elastic axis a = 0, N = 56 blades.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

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

}  // namespace

BENCHMARK_MAIN();
