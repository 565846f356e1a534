// Issue 16: the subsonic cascade coefficients per (k, beta) (docs/compressible.md §5).
// Rotor-12 geometry (s/c 0.534, stagger 55.6 deg), a = 0, the 56 beta_r of one k per
// iteration (the isolated blade's terms are built once per k, as a row table does); and the
// Rotor-12 flutter search with the subsonic tables against the incompressible one.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bladerow/aero/subsonic_cascade.hpp"
#include "bladerow/aero/subsonic_source.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "support/rotor12.hpp"

namespace {

bladerow::CascadeGeometry rotor12() {
  bladerow::CascadeGeometry g;
  g.gap_chord = 0.534;
  g.stagger = 55.6 * M_PI / 180.0;
  return g;
}

// range(0) = 100 M; k cycles through 0.2, 0.5, 1.0 (a new k each iteration: no cached k).
void BM_SubsonicRow(benchmark::State& state) {
  const double mach = state.range(0) / 100.0, ks[] = {0.2, 0.5, 1.0};
  const bladerow::CascadeGeometry g = rotor12();
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        bladerow::subsonic_cascade_coefficients_all(g, ks[i++ % 3], 56, 0.0, mach));
  }
  state.SetItemsProcessed(state.iterations() * 56);
}
BENCHMARK(BM_SubsonicRow)->Arg(0)->Arg(30)->Arg(50)->Arg(70)->Unit(benchmark::kMillisecond);

void BM_WhiteheadRow(benchmark::State& state) {
  const double ks[] = {0.2, 0.5, 1.0};
  const bladerow::CascadeGeometry g = rotor12();
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(bladerow::cascade_coefficients_all(g, ks[i++ % 3], 56, 0.0));
  }
  state.SetItemsProcessed(state.iterations() * 56);
}
BENCHMARK(BM_WhiteheadRow)->Unit(benchmark::kMillisecond);

// The Rotor-12 flutter search (N = 56, coupled, random omega_alpha mistuning sigma = 0.005,
// seed 7; the dense E-matrix back-end, 60 k points on [0.05, 3], every crossing refined) with a
// direct table per k: range(0) = 0 Whitehead (incompressible), else 100 M for the subsonic
// tables (subsonic_aero). Same search options for both: the ratio is the figure.
void BM_FlutterSearchRotor12(benchmark::State& state) {
  namespace r12 = bladerow::test::rotor12;
  using namespace bladerow;
  const BladeRow row = apply_deviations(r12::row(DofModel::Coupled), BladeField::OmegaAlpha,
                                        random_normal_deviations(r12::kBlades, 0.005, 7));
  FlutterOptions o;
  o.locus.k_min = 0.05;
  o.locus.k_max = 3.0;
  o.locus.k_points = 60;
  o.locus.eigen = make_eigen_strategy(EigenBackend::DenseEMatrix);
  o.refine_all = true;
  FlutterSummary s;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      AeroCache aero(r12::geometry(), row.size(), 0.0);
      s = find_flutter(row, aero, o);
    } else {
      AeroCache aero(subsonic_aero(r12::geometry(), row.size(), 0.0, state.range(0) / 100.0));
      s = find_flutter(row, aero, o);
    }
    benchmark::DoNotOptimize(s.crossings.data());
  }
  state.counters["V_F"] = s.critical() ? s.critical()->speed : NAN;
  state.counters["aero_tables"] = s.aero_evaluations;
  state.counters["aero_s"] = s.aero_seconds;
  state.counters["eigen_s"] = s.eigen_seconds;
}
BENCHMARK(BM_FlutterSearchRotor12)->Arg(0)->Arg(70)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
