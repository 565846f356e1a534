// Issue 16: the subsonic cascade coefficients per (k, beta) (docs/compressible.md §5).
// Rotor-12 geometry (s/c 0.534, stagger 55.6 deg), a = 0, the 56 beta_r of one k per
// iteration (the isolated blade's terms are built once per k, as a row table does); and the
// Rotor-12 flutter search with the subsonic tables against the incompressible one.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "bench_search_counters.hpp"
#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/aero/subsonic_cascade.hpp"
#include "bladerow/aero/subsonic_source.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "bladerow/aero_source.hpp"
#include "bladerow/flutter/aero_cache.hpp"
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
// seed 7; the dense E-matrix back-end, 60 k points on [0.05, 3], every crossing refined).
// range(0) = 0 Whitehead (incompressible), else 100 M (subsonic); range(1) = 0 a direct table
// per k (AeroCache of whitehead_aero / subsonic_aero), 1 interpolated tables built inside the
// timed loop (Whitehead: AeroInterpolant in ln k, aero_interpolant.hpp; subsonic:
// SubsonicInterpolant split at the resonances, subsonic_source.hpp), each over [0.05, 3] at
// its default tolerance 1e-10. Same search options for all: like with like is (0, 1) vs
// (70, 1) (the façade's flutter search) and (0, 0) vs (70, 0).
bladerow::FlutterOptions rotor12_search_options() {
  bladerow::FlutterOptions o;
  o.locus.k_min = 0.05;
  o.locus.k_max = 3.0;
  o.locus.k_points = 60;
  o.locus.eigen = bladerow::make_eigen_strategy(bladerow::EigenBackend::DenseEMatrix);
  o.refine_all = true;
  return o;
}

void BM_FlutterSearchRotor12(benchmark::State& state) {
  namespace r12 = bladerow::test::rotor12;
  using namespace bladerow;
  const BladeRow row = apply_deviations(r12::row(DofModel::Coupled), BladeField::OmegaAlpha,
                                        random_normal_deviations(r12::kBlades, 0.005, 7));
  const FlutterOptions o = rotor12_search_options();
  const double mach = state.range(0) / 100.0;
  const bool interpolated = state.range(1) != 0;
  FlutterSummary s;
  double build_s = 0.0;
  int build_evaluations = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    AeroTableFn fn;
    if (mach == 0.0) {
      fn = interpolated ? interpolated_whitehead_aero(r12::geometry(), row.size(), 0.0,
                                                      o.locus.k_min, o.locus.k_max)
                        : whitehead_aero(r12::geometry(), row.size(), 0.0);
    } else if (interpolated) {
      auto f = std::make_shared<const SubsonicInterpolant>(r12::geometry(), row.size(), 0.0, mach,
                                                           o.locus.k_min, o.locus.k_max);
      build_evaluations = f->evaluations();
      fn = [f](double k) { return f->table(k); };
    } else {
      fn = subsonic_aero(r12::geometry(), row.size(), 0.0, mach);
    }
    build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    AeroCache aero(fn);
    s = find_flutter(row, aero, o);
    benchmark::DoNotOptimize(s.crossings.data());
  }
  bladerow::bench::search_counters(state, s);
  state.counters["build_s"] = build_s;
  state.counters["build_evals"] = build_evaluations;
}
BENCHMARK(BM_FlutterSearchRotor12)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({70, 1})
    ->Args({70, 0})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// The same row through the library's fast flutter search, as the façade runs it for each
// theory: FlutterSearchMode::Critical (eigenvalue-only scan + tail certificate, docs/flutter.md
// 3b) on the automatic back-end, only the critical crossing refined, 60 k points on [0.05, 3];
// tables as the façade reads them: range(0) = 0 Whitehead through its interpolant in ln k
// (built inside the timed loop), else 100 M with a direct subsonic table per k (AeroCache) and
// the resonances as grid breakpoints (AeroSource::breakpoints, docs/compressible.md §9);
// range(1) = 0 undamped, 1 zeta = 0.002.
void BM_CriticalSearchRotor12(benchmark::State& state) {
  namespace r12 = bladerow::test::rotor12;
  using namespace bladerow;
  const double zeta = state.range(1) == 0 ? 0.0 : 0.002;
  const BladeRow row =
      apply_deviations(r12::row(DofModel::Coupled, 0.0, r12::kOmegaHRatio, zeta),
                       BladeField::OmegaAlpha, random_normal_deviations(r12::kBlades, 0.005, 7));
  FlutterOptions o = rotor12_search_options();
  o.locus.eigen = make_eigen_strategy(EigenBackend::Automatic);
  o.refine_all = false;
  o.search = FlutterSearchMode::Critical;
  const double mach = state.range(0) / 100.0;
  if (mach > 0.0) {
    o.locus.breakpoints = AeroSource::subsonic(r12::geometry(), mach)
                              .breakpoints(row.size(), o.locus.k_min, o.locus.k_max);
  }
  FlutterSummary s;
  for (auto _ : state) {
    AeroCache aero(mach == 0.0 ? interpolated_whitehead_aero(r12::geometry(), row.size(), 0.0,
                                                             o.locus.k_min, o.locus.k_max)
                               : subsonic_aero(r12::geometry(), row.size(), 0.0, mach));
    s = find_flutter(row, aero, o);
    benchmark::DoNotOptimize(s.crossings.data());
  }
  bladerow::bench::search_counters(state, s);
  state.SetLabel(s.path + " " + s.search + (s.certified ? " certified" : " uncertified"));
}
BENCHMARK(BM_CriticalSearchRotor12)
    ->ArgsProduct({{0, 70}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// The subsonic interpolant for the Rotor-12 row (N = 56, a = 0, k in [0.05, 3]) at 100 M =
// range(0): the build (counters: direct single-(k, beta) evaluations, pieces, nodes, the tail
// estimate) and one table evaluation (a new k each call).
void BM_SubsonicInterpolantBuild(benchmark::State& state) {
  namespace r12 = bladerow::test::rotor12;
  const double mach = state.range(0) / 100.0;
  std::unique_ptr<bladerow::SubsonicInterpolant> f;
  for (auto _ : state) {
    f = std::make_unique<bladerow::SubsonicInterpolant>(r12::geometry(), r12::kBlades, 0.0, mach,
                                                        0.05, 3.0);
  }
  state.counters["evaluations"] = f->evaluations();
  state.counters["pieces"] = f->pieces();
  state.counters["direct_pieces"] = f->direct_pieces();
  state.counters["max_nodes"] = f->max_nodes();
  state.counters["estimate"] = f->error_estimate();
  state.counters["converged"] = f->converged();
  state.counters["resonant_k"] = static_cast<double>(f->resonant_frequencies().size());
}
BENCHMARK(BM_SubsonicInterpolantBuild)->Arg(30)->Arg(70)->Iterations(1)->Unit(benchmark::kSecond);

void BM_SubsonicInterpolantTable(benchmark::State& state) {
  namespace r12 = bladerow::test::rotor12;
  static const bladerow::SubsonicInterpolant f(r12::geometry(), r12::kBlades, 0.0, 0.7, 0.05, 3.0);
  double k = 0.0501;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.table(k));
    k = k + 0.0137 > 3.0 ? 0.0501 : k + 0.0137;
  }
  state.SetItemsProcessed(state.iterations() * r12::kBlades);
}
BENCHMARK(BM_SubsonicInterpolantTable)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
