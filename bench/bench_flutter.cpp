// Flutter search timings (issue 5) and the generator of the Rotor-12 flutter curves.
//
//   build-flutter/bench/bench_flutter --benchmark_counters_tabular=true
//   build-flutter/bench/bench_flutter --curves examples/rotor12/flutter   (the CSVs, ~10 min)
//
// Benchmarks: a full flutter search (k from 0.05 to 3, 60 logarithmic points, every branch
// tracked, every crossing refined to |mu_bar| <= 1e-10) of NASA Rotor 12 (N = 56, the reading
// of tests/support/rotor12.hpp), tuned and randomly mistuned (omega_alpha, sigma =
// 0.005, seed 7), torsion-only and coupled (omega_h/omega0 = 0.357, a = 0). Each iteration
// starts from an empty aerodynamic cache, so the time includes the coefficients. Counters:
// V_F/(b omega0), |mu_bar| at the critical crossing (the error next to the time), eigen-solves,
// aerodynamic tables, locus points, crossings.
// N = 1024 (the Rotor-12 blade and cascade with 1024 blades): tuned (per-r solver), and with
// one rogue blade (omega_alpha + 3 %, blade 17) by the fast all-eigenvalue solver of issue 4
// (fast/secular_eigen.hpp, O(N d) roots of a rank-m determinant; m = 1 here) plugged in as an
// EigenStrategy. These refine only the onset crossings near the lowest speed
// (refine_all = false): with 2048 branches every crossing would cost hundreds of solves.
// A randomly mistuned N = 1024 row has m = N, where the secular solver is no cheaper than
// dense; the least-stable Arnoldi solver returns a subset of modes, which the tracker cannot
// follow yet (docs/flutter.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_search_counters.hpp"
#include "bladerow/fast/secular_eigen.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/flutter/flutter_sweep.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "support/rotor12.hpp"
#include "support/secular_strategy.hpp"

namespace {

using namespace bladerow;
namespace r12 = bladerow::test::rotor12;
using bench::search_counters;

FlutterOptions search_options(EigenBackend backend, bool refine_all) {
  FlutterOptions o;
  o.locus.k_min = 0.05;
  o.locus.k_max = 3.0;
  o.locus.k_points = 60;
  o.locus.eigen = make_eigen_strategy(backend);
  o.refine_all = refine_all;
  return o;
}

// One timed run, in seconds of wall time (the searches take seconds).
void once_in_seconds(benchmark::internal::Benchmark* b) {
  b->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
}

// Argument 0: the dense E-matrix search (every branch of the row at once), 1: Automatic.
EigenBackend dense_or_automatic(std::int64_t arg) {
  return arg == 0 ? EigenBackend::DenseEMatrix : EigenBackend::Automatic;
}

void run_search(benchmark::State& state, const BladeRow& row, EigenBackend backend) {
  FlutterSummary s;
  // The reference (dense E-matrix) with a direct table per k, as before issue 11; every other
  // back-end through find_flutter(row, geometry): tables from the Chebyshev interpolant in ln k.
  for (auto _ : state) {
    const FlutterOptions o = search_options(backend, row.size() <= 128);
    if (backend == EigenBackend::DenseEMatrix) {
      AeroCache aero(r12::geometry(), row.size(), 0.0);
      s = find_flutter(row, aero, o);
    } else {
      s = find_flutter(row, r12::geometry(), o);
    }
    benchmark::DoNotOptimize(s.crossings.data());
  }
  search_counters(state, s);
  state.SetLabel(ToString(s.status) + " " + s.path);
}

DofModel dof_of(int64_t arg) {
  return arg == 0 ? DofModel::TorsionOnly : DofModel::Coupled;
}

// range(0): 0 torsion-only, 1 coupled; range(1): 0 tuned per-r solver, 1 dense E-matrix.
void BM_FlutterSearchTuned(benchmark::State& state) {
  const BladeRow row = r12::row(dof_of(state.range(0)));
  run_search(state, row, state.range(1) == 0 ? EigenBackend::Tuned : EigenBackend::DenseEMatrix);
}
BENCHMARK(BM_FlutterSearchTuned)
    ->ArgNames({"coupled", "dense"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Apply(once_in_seconds);

// Random torsional-frequency mistuning, sigma = 0.005, seed 7 (structure/mistuning.hpp).
// range(1): 0 dense E-matrix (every branch of the row tracked at once), 1 Automatic (the dense
// physical eigen-solve: no period below N).
void BM_FlutterSearchRandomMistuned(benchmark::State& state) {
  const BladeRow row = apply_deviations(r12::row(dof_of(state.range(0))), BladeField::OmegaAlpha,
                                        random_normal_deviations(r12::kBlades, 0.005, 7));
  run_search(state, row, dense_or_automatic(state.range(1)));
}
BENCHMARK(BM_FlutterSearchRandomMistuned)
    ->ArgNames({"coupled", "automatic"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Apply(once_in_seconds);

// Alternating mistuning of omega_alpha (+-0.5 %, the paper's figs. 4-12), coupled, N blades.
// range(1): 0 dense E-matrix, 1 Automatic (periodic: N/2 exact blocks of 4 x 4).
void BM_FlutterSearchAlternating(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BladeRow row = apply_deviations(make_tuned_row(n, r12::blade(), DofModel::Coupled),
                                        BladeField::OmegaAlpha, alternating_deviations(n, 0.01));
  run_search(state, row, dense_or_automatic(state.range(1)));
}
BENCHMARK(BM_FlutterSearchAlternating)
    ->ArgNames({"N", "automatic"})
    ->Args({56, 0})
    ->Args({56, 1})
    ->Args({1024, 1})
    ->Apply(once_in_seconds);

// Issue 11's case: N = 56, random sigma = 0.005 on omega_alpha (seed 7), coupled, k in
// [0.05, 3] (60 points), dense physical path, tables from a fresh interpolant per search.
// range(0): zeta (0: undamped, 1: zeta = 0.002); range(1): the search — 0 all branches with every
// crossing refined (the default search), 1 all branches with the critical crossing only
// (refine_all = false), 2 FlutterSearchMode::Critical (eigenvalue-only scan + tail
// certificate, docs/flutter.md 3b). Compare CPU times within one run.
void BM_FlutterSearchCritical(benchmark::State& state) {
  const double zeta = state.range(0) == 0 ? 0.0 : 0.002;
  const BladeRow row =
      apply_deviations(r12::row(DofModel::Coupled, 0.0, r12::kOmegaHRatio, zeta),
                       BladeField::OmegaAlpha, random_normal_deviations(r12::kBlades, 0.005, 7));
  FlutterOptions o = search_options(EigenBackend::Automatic, state.range(1) == 0);
  o.search = state.range(1) == 2 ? FlutterSearchMode::Critical : FlutterSearchMode::AllBranches;
  FlutterSummary s;
  for (auto _ : state) {
    s = find_flutter(row, r12::geometry(), o);
    benchmark::DoNotOptimize(s.crossings.data());
  }
  state.counters["V_F"] = s.critical() ? s.critical()->speed : NAN;
  state.counters["k_F"] = s.critical() ? s.critical()->k : NAN;
  state.counters["eigen_solves"] = s.eigen_solves;
  state.counters["value_solves"] = s.value_solves;
  state.counters["cert_solves"] = s.certificate_solves;
  state.counters["local_solves"] = s.local_solves;
  state.counters["eigen_s"] = s.eigen_seconds;
  state.SetLabel(ToString(s.status) + " " + s.path + " " + s.search +
                 (s.certified ? " certified" : " uncertified"));
}
BENCHMARK(BM_FlutterSearchCritical)
    ->ArgNames({"damped", "search"})
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->Apply(once_in_seconds);

// A randomly mistuned large row (sigma = 0.005 on omega_alpha, seed 7, coupled): no period, N d
// above 512, so Automatic takes the least-stable subset path (10 least stable modes per k by
// shift-invert Arnoldi); only the onset crossings near the lowest speed refined. Label: the
// status, the path and whether every k was certified.
// range(1): 0 the all-branch search (FlutterSearchMode::Automatic), 1 the critical search
// (the least-stable locus stopped by the frequency floor, docs/flutter.md section 3b).
void BM_FlutterSearchLargeRandom(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BladeRow row =
      apply_deviations(make_tuned_row(n, r12::blade(), DofModel::Coupled), BladeField::OmegaAlpha,
                       random_normal_deviations(n, 0.005, 7));
  FlutterOptions o = search_options(EigenBackend::Automatic, false);
  if (state.range(1) == 1) o.search = FlutterSearchMode::Critical;
  FlutterSummary s;
  for (auto _ : state) {
    s = find_flutter(row, r12::geometry(), o);
    benchmark::DoNotOptimize(s.crossings.data());
  }
  search_counters(state, s);
  state.counters["stop_k"] = s.scan_stop_k;
  state.SetLabel(ToString(s.status) + " " + s.path + " " + s.search +
                 (s.certified ? " certified" : " uncertified"));
}
BENCHMARK(BM_FlutterSearchLargeRandom)
    ->ArgNames({"N", "critical"})
    ->Args({1024, 0})
    ->Args({1024, 1})
    ->Args({4096, 1})
    ->Apply(once_in_seconds);

using test::secular_strategy;

// range(0): 0 tuned (per-r solver), 1 one rogue blade (secular solver); torsion-only.
void BM_FlutterSearchLargeRow(benchmark::State& state) {
  const int n = 1024;
  BladeRow row = make_tuned_row(n, r12::blade(), DofModel::TorsionOnly);
  FlutterOptions o = search_options(EigenBackend::Tuned, /*refine_all=*/false);
  if (state.range(0) == 1) {
    row = apply_deviations(row, BladeField::OmegaAlpha, rogue_blade_deviations(n, 17, 0.03));
    o.locus.eigen = secular_strategy();
  }
  FlutterSummary s;
  for (auto _ : state) {
    AeroCache aero(r12::geometry(), n, 0.0);
    s = find_flutter(row, aero, o);
    benchmark::DoNotOptimize(s.crossings.data());
  }
  search_counters(state, s);
  state.SetLabel(ToString(s.status) + " " + s.eigen_solver);
}
BENCHMARK(BM_FlutterSearchLargeRow)->ArgName("rogue")->Arg(0)->Arg(1)->Apply(once_in_seconds);

// ---- the Rotor-12 curves of figs. 6, 10, 11, 12 -------------------------------------------

const char* kHeader =
    "status,k_F,nu_F,V_F,branch,dominant_r,beta_deg,second_r,crossings,converged,"
    "locus_points,eigen_solves,seconds";

std::string result_columns(const FlutterSummary& s) {
  std::ostringstream os;
  os.precision(10);
  const FlutterCrossing* c = s.critical();
  os << ToString(s.status) << ",";
  if (c) {
    os << c->k << "," << c->nu_bar << "," << c->speed << "," << c->branch << ",";
    os << (c->dominant_phases.empty() ? -1 : c->dominant_phases[0].r) << ","
       << (c->dominant_phases.empty() ? NAN : c->dominant_phases[0].beta_deg) << ","
       << (c->dominant_phases.size() > 1 ? c->dominant_phases[1].r : -1) << ",";
  } else {
    os << ",,,,,,,";
  }
  os << s.crossings.size() << "," << (c && c->converged ? 1 : 0) << "," << s.locus_points << ","
     << s.eigen_solves << "," << s.total_seconds;
  return os.str();
}

struct CurveWriter {
  std::ofstream out;
  CurveWriter(const std::string& path, const std::string& comment, const std::string& params) {
    out.open(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << comment << params << "," << kHeader << "\n";
    std::cout << "writing " << path << std::endl;
  }
  void row(const std::string& params, const FlutterSummary& s) {
    out << params << "," << result_columns(s) << "\n";
    out.flush();
    std::cout << "  " << params << ": " << s.BriefReport() << std::endl;
  }
};

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

const std::vector<double> kMistuningPercent = {0, 0.25, 0.5, 0.75, 1, 1.5, 2, 2.5,
                                               3, 4,    5,   6,    7, 8,   9, 10};

BladeRow mistuned(const BladeRow& tuned, double percent) {
  return parameter_row_factory(tuned, SweptParameter::AlternatingMistuning)(percent / 100.0);
}

const char* kGenerator =
    "# Generated by bench/bench_flutter --curves (bladerow, issue 5): NASA Rotor 12 (N = 56,\n"
    "# mu = 258.5, s/c = 0.534, stagger 55.6 deg library convention, c.g. at mid-chord,\n"
    "# r_alpha = 0.5774 at a = 0 and 0.7638 at a = +-0.5), Whitehead aerodynamics, dense\n"
    "# E-matrix (mistuned) or per-r (tuned) eigen-solves, k in [0.05, 3], 60 log points,\n"
    "# tracked branches, critical crossing refined to |mu_bar| <= 1e-10. Mistuning: alternating\n"
    "# omega_alpha (even 1 + d/2, odd 1 - d/2). V_F in b omega0; empty when no flutter.\n";

void fig06(const std::string& dir, AeroCache& aero, const FlutterOptions& o) {
  CurveWriter w(dir + "/fig06_torsion_vs_mistuning.csv",
                std::string(kGenerator) + "# Fig. 6: torsion-only, a = 0.\n",
                "mistuning_percent,zeta");
  for (double zeta : {0.0, 0.002}) {
    for (double p : kMistuningPercent) {
      const BladeRow row =
          mistuned(r12::row(DofModel::TorsionOnly, 0.0, r12::kOmegaHRatio, zeta), p);
      w.row(fmt(p) + "," + fmt(zeta), find_flutter(row, aero, o));
    }
  }
}

void fig10(const std::string& dir, AeroCache& aero, const FlutterOptions& o) {
  CurveWriter w(dir + "/fig10_speed_vs_axis.csv",
                std::string(kGenerator) +
                    "# Fig. 10: tuned, c.g. at mid-chord; model torsion-only or coupled with\n"
                    "# omega_h/omega0 (the paper shows zeta = 0.002; zeta = 0 for its remark).\n",
                "a,model,omega_h,zeta");
  for (double zeta : {0.002, 0.0}) {
    for (double a : {-0.5, 0.0, 0.5}) {
      w.row(fmt(a) + ",torsion-only,," + fmt(zeta),
            find_flutter(r12::row(DofModel::TorsionOnly, a, r12::kOmegaHRatio, zeta), aero, o));
      for (double wh : {0.357, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0}) {
        w.row(fmt(a) + ",coupled," + fmt(wh) + "," + fmt(zeta),
              find_flutter(r12::row(DofModel::Coupled, a, wh, zeta), aero, o));
      }
    }
  }
}

void fig11(const std::string& dir, AeroCache& aero, const FlutterOptions& o) {
  CurveWriter w(dir + "/fig11_coupled_a-0.5.csv",
                std::string(kGenerator) + "# Fig. 11: coupled, a = -0.5, c.g. at mid-chord.\n",
                "omega_h,mistuning_percent,zeta");
  for (double zeta : {0.0, 0.002}) {
    for (double p : {0.0, 1.0, 2.0}) {
      for (double wh : {0.2, 0.357, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0}) {
        const BladeRow row = mistuned(r12::row(DofModel::Coupled, -0.5, wh, zeta), p);
        w.row(fmt(wh) + "," + fmt(p) + "," + fmt(zeta), find_flutter(row, aero, o));
      }
    }
  }
}

void fig12(const std::string& dir, AeroCache& aero, const FlutterOptions& o) {
  CurveWriter w(
      dir + "/fig12_coupled_vs_mistuning.csv",
      std::string(kGenerator) + "# Fig. 12: coupled, omega_h/omega0 = 0.357, three elastic axes.\n",
      "a,mistuning_percent,zeta");
  for (double zeta : {0.0, 0.002}) {
    for (double a : {-0.5, 0.0, 0.5}) {
      for (double p : {0.0, 0.5, 1.0, 2.0, 3.0, 5.0, 7.0, 10.0}) {
        const BladeRow row = mistuned(r12::row(DofModel::Coupled, a, r12::kOmegaHRatio, zeta), p);
        w.row(fmt(a) + "," + fmt(p) + "," + fmt(zeta), find_flutter(row, aero, o));
      }
    }
  }
}

int write_curves(const std::string& dir, const std::string& which) {
  // One cache for every curve: all rows share N = 56 and the geometry; tables about a = 0
  // serve every elastic axis (aero_cache.hpp).
  AeroCache aero(r12::geometry(), r12::kBlades, 0.0);
  const FlutterOptions o = search_options(EigenBackend::Automatic, /*refine_all=*/false);
  if (which.empty() || which == "6") fig06(dir, aero, o);
  if (which.empty() || which == "10") fig10(dir, aero, o);
  if (which.empty() || which == "11") fig11(dir, aero, o);
  if (which.empty() || which == "12") fig12(dir, aero, o);
  std::cout << aero.evaluations() << " aerodynamic tables (" << aero.seconds() << " s)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--curves") == 0) {
      if (i + 1 >= argc) {
        std::cerr << "usage: bench_flutter --curves DIR [--figure 6|10|11|12]\n";
        return 2;
      }
      const std::string dir = argv[i + 1];
      std::string which;
      for (int j = 1; j + 1 < argc; ++j) {
        if (std::strcmp(argv[j], "--figure") == 0) which = argv[j + 1];
      }
      return write_curves(dir, which);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
