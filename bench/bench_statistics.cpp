// Monte Carlo mistuning studies (statistics/study.hpp), issue 14's benchmark rows:
//  * forced response: N = 56 coupled Rotor-12 row (the shipped case via tests/support/rotor12.hpp:
//    mu 258.5, r_alpha 0.5774, x_alpha 0, a 0, omega_h/omega0 0.357, s/c 0.534, stagger 55.6),
//    every blade mistuned (sigma = 1 % on omega_alpha, normal, relative), engine order 11, k = 1.2,
//    true peaks over omega/omega0 in [0.95, 1.05] (201 uniform points + 5 around every
//    resonance, 8 golden sections);
//  * least stable mu_bar and 1/IPR at k = 0.5, same row.
// BM_*Sample: one sample (run_sample) on this thread, per backend (0 lapack, 1 eigen).
// BM_*Study: run_study of 24 samples on `threads` threads (0 lapack, 1 eigen); the counters are
// the wall time per sample and its extrapolation to 10^4 samples.
// BM_*StudyMpi: run_study_mpi (statistics/study_mpi.hpp) of `samples` samples, one thread per
// rank; run it once alone and once under mpirun for the rank scaling (rank 0 prints):
//   build/bench/bench_statistics --benchmark_filter=Mpi --benchmark_counters_tabular=true
//   OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2
//     build/bench/bench_statistics --benchmark_filter=Mpi --benchmark_counters_tabular=true
//   build/bench/bench_statistics --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

#include "bladerow/bladerow.hpp"
#include "bladerow/statistics/study.hpp"
#include "bladerow/statistics/study_mpi.hpp"
#include "support/rotor12.hpp"

namespace {

using namespace bladerow;

constexpr int kBlades = 56;
constexpr int kStudySamples = 24;
const MpiSession* mpi_session = nullptr;  // main()'s

StudySpec rotor12_spec(SpectrumBackend backend, bool response) {
  StudySpec s;
  s.tuned = make_tuned_row(kBlades, test::rotor12::blade(), DofModel::Coupled);
  s.aero = AeroSource::whitehead(test::rotor12::geometry());
  PropertyModel p;
  p.field = BladeField::OmegaAlpha;
  s.model.properties.push_back(p);
  s.levels = {0.01};
  s.samples = kStudySamples;
  s.seed = 14;
  s.backend = backend;
  if (response) {
    s.response = StudyResponse{};
    s.response->k = 1.2;
    s.response->engine_orders = {11};
    s.response->band = FrequencyBand{0.95, 1.05, 201};
  } else {
    s.modes = StudyModes{0.5};
  }
  return s;
}

SpectrumBackend backend_of(const benchmark::State& state) {
  return state.range(0) == 0 ? SpectrumBackend::Lapack : SpectrumBackend::Eigen;
}

void sample_bench(benchmark::State& state, bool response) {
  const PreparedStudy st = prepare_study(rotor12_spec(backend_of(state), response));
  int i = 0;
  for (auto _ : state) {
    std::vector<SampleRecord> r = run_sample(st, 0.01, i++ % kStudySamples);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(ToString(backend_of(state)));
}

void BM_ResponseSample(benchmark::State& state) {
  sample_bench(state, true);
}
void BM_LeastStableSample(benchmark::State& state) {
  sample_bench(state, false);
}

void study_bench(benchmark::State& state, bool response) {
  const StudySpec spec = rotor12_spec(backend_of(state), response);
  StudyOptions o;
  o.threads = static_cast<int>(state.range(1));
  double seconds = 0.0;
  for (auto _ : state) {
    const StudyResult r = run_study(spec, o);
    if (r.status != Status::Converged) state.SkipWithError(r.message.c_str());
    seconds += r.seconds;  // the samples only (prepare_study's tables and tuned peak excluded)
  }
  const double per_sample = seconds / static_cast<double>(state.iterations()) / kStudySamples;
  state.counters["per_sample_ms"] = 1e3 * per_sample;
  state.counters["1e4_samples_s"] = 1e4 * per_sample;
  state.SetLabel(ToString(backend_of(state)) + ", " + std::to_string(o.threads) + " threads");
}

void BM_ResponseStudy(benchmark::State& state) {
  study_bench(state, true);
}
void BM_LeastStableStudy(benchmark::State& state) {
  study_bench(state, false);
}

/// Every rank runs the same fixed iterations (the calls are collective); rank 0's counters:
/// wall and CPU time per sample of this process (the other ranks' CPU is not included).
void mpi_study_bench(benchmark::State& state, bool response) {
  StudySpec spec = rotor12_spec(backend_of(state), response);
  spec.samples = static_cast<int>(state.range(1));
  StudyOptions o;
  o.threads = 1;
  double seconds = 0.0;
  for (auto _ : state) {
    const StudyResult r = run_study_mpi(*mpi_session, spec, o);
    if (r.status != Status::Converged) state.SkipWithError(r.message.c_str());
    seconds += r.seconds;
  }
  const double per_sample = seconds / static_cast<double>(state.iterations()) / spec.samples;
  state.counters["per_sample_ms"] = 1e3 * per_sample;
  state.counters["1e4_samples_s"] = 1e4 * per_sample;
  state.SetLabel(ToString(backend_of(state)) + ", " + std::to_string(mpi_session->size()) +
                 " ranks x 1 thread");
}

void BM_ResponseStudyMpi(benchmark::State& state) {
  mpi_study_bench(state, true);
}
void BM_LeastStableStudyMpi(benchmark::State& state) {
  mpi_study_bench(state, false);
}

}  // namespace

BENCHMARK(BM_ResponseSample)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LeastStableSample)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
// (backend, threads): lapack and eigen on 1 and 2 threads; two iterations of wall time.
static void study_runs(benchmark::internal::Benchmark* b) {
  b->Args({0, 1})->Args({0, 2})->Args({1, 1})->Args({1, 2});
  b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
}
BENCHMARK(BM_ResponseStudy)->Apply(study_runs);
BENCHMARK(BM_LeastStableStudy)->Apply(study_runs);
// (backend, samples): fixed iterations (every rank must make the same calls).
static void mpi_runs(benchmark::internal::Benchmark* b) {
  b->Args({0, 400})->Args({1, 400});
  b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
}
BENCHMARK(BM_ResponseStudyMpi)->Apply(mpi_runs);
BENCHMARK(BM_LeastStableStudyMpi)->Apply(mpi_runs);

int main(int argc, char** argv) {
  const MpiSession mpi(&argc, &argv);
  mpi_session = &mpi;
  if (!mpi.is_root() && std::freopen("/dev/null", "w", stdout) == nullptr) return 1;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
