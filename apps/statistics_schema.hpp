#pragma once
// [statistics] of a case file (issue 14's interface contract, docs/app.md "Statistics"): a Monte
// Carlo study of random rows drawn around the case's tuned blade. The case's [response],
// [modes] and [flutter] are then the per-sample quantities (run on every sample, not once).
//
//   [statistics]
//   samples = 200          # integer >= 1, samples per level
//   seed = 1               # integer >= 0; sample i uses sample_seed(seed, i) only
//   levels = [0.0, 0.01]   # sigma values; default: the [mistuning] table's level
//   keep_blades = false    # sample_blades.csv: every sample's blades
//   threads = 0            # 0: every core (bladerow run --threads overrides)
//   confidence = 0.95      # of the percentiles' order-statistic intervals
//   spectrum = "lapack"    # or "eigen": the per-sample decomposition (row_spectrum.hpp)
//
// The random model: the case's [mistuning] with kind = "random-normal" (its property and scale,
// normal, sigma = each level), or, for richer models, [[statistics.properties]] tables
// (property, distribution = "normal" | "uniform" | "truncated-normal", scale, sigma_ratio,
// truncation) with an optional statistics.correlation matrix (normal properties only). The
// tuned blade is the case's [blade]; no other mistuning is admitted (a study samples a tuned
// design). statistics_schema.cpp reads and checks all of it, so `validate` accepts exactly
// what `run` runs.
#include <cstdint>
#include <string>
#include <vector>

#include "bladerow/statistics/random_model.hpp"
#include "bladerow/statistics/row_spectrum.hpp"

namespace bladerow::cli {

class Reader;
struct Scope;
struct RunSpec;

struct StatisticsAnalysis {
  int samples = 1;
  std::uint64_t seed = 0;
  std::vector<double> levels;  ///< sigma values (the [mistuning] level when not given)
  bool keep_blades = false;
  int threads = 0;  ///< 0: std::thread::hardware_concurrency()
  double confidence = 0.95;
  SpectrumBackend backend = SpectrumBackend::Lapack;
  RandomModel model;
  std::string model_source;  ///< "mistuning" or "statistics.properties"
};

/// The keys of [statistics] (the table itself; [[statistics.properties]] has its own).
const std::vector<std::string>& statistics_keys();

/// Reads [statistics] `s` into run.statistics (the [mistuning] of the run has been read).
void read_statistics(Reader& r, const Scope& s, RunSpec& run, bool& ok);

/// The rules between [statistics] and the rest of the run (`root` its table): the quantities
/// ([response], [modes] with one k, [flutter]; no [rootlocus] or [sweep]), the random model
/// ([mistuning] or statistics.properties, exactly one), the default levels, solver.method, and
/// the memory of one dense spectrum per thread.
void check_statistics_case(Reader& r, const Scope& root, RunSpec& run, bool& ok);

}  // namespace bladerow::cli
