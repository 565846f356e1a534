// [statistics]: a Monte Carlo mistuning study of the case's tuned row (issue 14): samples x
// levels random rows (statistics_schema.hpp), each running the case's [response], [modes] and
// [flutter] as per-sample quantities (the library's statistics/study.hpp: prepare_study once,
// run_sample per sample on threads, analysis_statistics_driver.hpp), every finished sample
// checkpointed (analysis_statistics_checkpoint.hpp) so that `run --resume` continues an
// interrupted study. Tables: analysis_statistics.hpp.
#include "analysis_statistics.hpp"

#include <cmath>
#include <thread>

#include "analysis_registry.hpp"
#include "analysis_statistics_checkpoint.hpp"
#include "analysis_statistics_driver.hpp"
#include "bladerow/statistics/counter_random.hpp"
#include "bladerow/statistics/study_mpi.hpp"

namespace bladerow::cli {
namespace {

void read(Reader& r, const Scope& s, RunSpec& run, bool& ok) {
  read_statistics(r, s, run, ok);
}

bool present(const RunSpec& run) {
  return run.statistics.has_value();
}

double units(const RunSpec& run) {
  const StatisticsAnalysis& a = *run.statistics;
  return static_cast<double>(a.levels.empty() ? 1 : a.levels.size()) * a.samples;
}

int study_threads(const AnalysisContext& ctx) {
  if (ctx.options.threads > 0) return ctx.options.threads;
  if (ctx.run.statistics->threads > 0) return ctx.run.statistics->threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

/// What the samples' quantities ran on (results.json "solver" / statistics.path).
/// flutter_tables: PreparedStudy::flutter_tables_path.
std::string path_text(const StudySpec& spec, const std::string& flutter_tables) {
  std::string p;
  if (spec.response || spec.modes)
    p = "dense physical spectrum per sample (" + ToString(spec.backend) +
        "): band peaks by the modal solution and golden section, least stable mode by inverse "
        "iteration";
  if (spec.flutter)
    p += std::string(p.empty() ? "" : "; ") +
         "flutter speed: the façade's flutter search in its critical mode (the flutter point "
         "only: FlutterSearchMode::Critical, docs/flutter.md 3b) on " +
         flutter_tables + " tables";
  return p;
}

void model_json(JsonWriter& j, const StatisticsAnalysis& a) {
  j.begin_object("model");
  j.value("source", a.model_source);
  j.begin_array("properties");
  for (const PropertyModel& p : a.model.properties) {
    j.begin_object().value("property", ToString(p.field));
    j.value("distribution", ToString(p.distribution)).value("scale", ToString(p.scale));
    j.value("sigma_ratio", p.sigma_ratio);
    if (p.distribution == Distribution::TruncatedNormal) j.value("truncation", p.truncation);
    j.end_object();
  }
  j.end_array();
  j.value("correlated", a.model.correlation.size() > 0);
  j.value("generator",
          "counter-based (statistics/counter_random.hpp): sample i from (seed, i) alone, the "
          "same deviates at every level");
  j.end_object();
}

/// The study's results.json object (inside "analyses").
/// flutter_tables: the tables the searches read (PreparedStudy / StudyResult::flutter_tables_path).
void study_json(JsonWriter& j, const RunSpec& run, const PreparedStudy& st,
                const std::vector<SampleRecord>& records, int threads, std::size_t resumed,
                const std::string& flutter_tables) {
  const StatisticsAnalysis& a = *run.statistics;
  j.begin_object("statistics");
  j.value("samples", a.samples).value("seed", std::to_string(a.seed));
  j.begin_array("levels");
  for (const double l : a.levels) j.value("", l);
  j.end_array();
  j.value("keep_blades", a.keep_blades);
  model_json(j, a);
  j.value("path", path_text(st.spec, flutter_tables)).value("spectrum", ToString(a.backend));
  if (st.spec.flutter) j.value("flutter_tables", flutter_tables);
  j.value("threads", threads);
  const std::size_t total = a.levels.size() * static_cast<std::size_t>(a.samples);
  j.value("samples_total", static_cast<long>(total));
  j.value("samples_resumed", static_cast<long>(resumed));
  j.value("samples_computed", static_cast<long>(total - resumed));
  long failed = 0;
  std::string first_failure;
  for (const SampleRecord& r : records)
    if (r.status != Status::Converged && r.status != Status::Uncertified) {
      if (failed++ == 0) first_failure = ToString(r.status) + ": " + r.message;
    }
  j.value("status", failed == 0 ? "converged" : "some records failed");
  j.value("failed_records", failed);
  if (failed > 0) j.value("first_failure", first_failure);
  j.value("confidence", a.confidence);
  j.value("interval", "order-statistic (binomial, distribution-free; not a bootstrap)");
  j.value("whitehead_bound", (1.0 + std::sqrt(static_cast<double>(run.blades))) / 2.0);
  j.begin_array("tuned_peaks");
  for (const BandPeak& p : st.tuned_peaks) {
    j.begin_object().value("R", p.engine_order).value("omega_ratio", p.omega_ratio);
    j.value("amplitude", p.amplitude).value("blade", p.blade).end_object();
  }
  j.end_array();
  std::vector<std::string> tables = {"samples.csv", "statistics.csv"};
  if (a.keep_blades) tables.push_back("sample_blades.csv");
  tables_json(j, tables);
  j.end_object();
}

/// The rows every sample used (keep_blades): sample_row as run_sample draws them; a sample
/// whose row is not admissible has none.
std::vector<SampleBlade> sample_blades(const PreparedStudy& st) {
  std::vector<SampleBlade> out;
  for (const double level : st.spec.levels)
    for (int i = 0; i < st.spec.samples; ++i) {
      try {
        const BladeRow row = sample_row(st.spec.tuned, st.spec.model, level,
                                        sample_seed(st.spec.seed, static_cast<std::uint64_t>(i)));
        for (int s = 0; s < row.size(); ++s)
          out.push_back({level, i, s, row.blades[static_cast<std::size_t>(s)]});
      } catch (const std::invalid_argument&) {
      }
    }
  return out;
}

/// Under mpirun: every rank computes its share, rank 0 (this process) gathers and writes.
std::vector<SampleRecord> run_on_ranks(const AnalysisContext& ctx, const std::string& stage,
                                       int& threads, std::string& flutter_tables) {
  const StatisticsAnalysis& a = *ctx.run.statistics;
  const int t = ctx.options.threads > 0 ? ctx.options.threads : a.threads;
  StudyResult r = run_study_on_ranks(study_spec(ctx.run), t, [&](std::size_t done, std::size_t n) {
    ctx.progress.stage(stage + std::to_string(done) + "/" + std::to_string(n) + " samples on " +
                       std::to_string(mpi_session()->size()) + " ranks");
  });
  ctx.progress.advance(units(ctx.run));
  threads = r.threads;
  flutter_tables = r.flutter_tables_path;
  return std::move(r.records);
}

std::string run(const AnalysisContext& ctx, JsonWriter& j) {
  const RunSpec& run = ctx.run;
  const StatisticsAnalysis& a = *run.statistics;
  const std::string stage = stage_prefix(run) + "statistics: ";
  if (mpi_session() != nullptr) {
    // The tuned peaks for the json (the ranks build the flutter tables: not again here).
    StudySpec for_json = study_spec(run);
    for_json.subsonic_interpolant_min_searches = 0;
    const PreparedStudy st = prepare_study(for_json);
    int threads = 1;
    std::string tables;
    const std::vector<SampleRecord> records = run_on_ranks(ctx, stage, threads, tables);
    write_samples_csv(ctx.dir, records);
    write_statistics_csv(ctx.dir, records, a.confidence);
    if (a.keep_blades) write_sample_blades_csv(ctx.dir, sample_blades(st));
    study_json(j, run, st, records, threads, 0, tables);
    return path_text(st.spec, tables) + " on " + std::to_string(mpi_session()->size()) +
           " MPI ranks";
  }
  ctx.progress.stage(stage + "the tuned reference");
  const PreparedStudy st = prepare_study(study_spec(run));
  const std::size_t per_level = static_cast<std::size_t>(a.samples);
  SampleSlots slots(a.levels.size() * per_level);
  StudyCheckpoint checkpoint(ctx.options.checkpoint, ctx.options.case_hash);
  std::size_t resumed = 0;
  if (ctx.options.resume && !ctx.options.checkpoint.empty()) {
    for (auto& [key, records] : checkpoint.load(run.name, st.spec)) {
      slots[static_cast<std::size_t>(key.first) * per_level +
            static_cast<std::size_t>(key.second)] = std::move(records);
      ++resumed;
    }
  }
  DriverOptions d;
  d.threads = study_threads(ctx);
  d.stage = stage;
  if (!ctx.options.checkpoint.empty())
    d.on_done = [&](std::size_t slot) {
      checkpoint.append(run.name, static_cast<int>(slot / per_level),
                        static_cast<int>(slot % per_level), *slots[slot]);
    };
  const int threads = run_missing_samples(st, slots, ctx.progress, d);
  std::vector<SampleRecord> records;
  for (const auto& s : slots) records.insert(records.end(), s->begin(), s->end());
  ctx.progress.stage(stage + "tables");
  write_samples_csv(ctx.dir, records);
  write_statistics_csv(ctx.dir, records, a.confidence);
  if (a.keep_blades) write_sample_blades_csv(ctx.dir, sample_blades(st));
  study_json(j, run, st, records, threads, resumed, st.flutter_tables_path);
  return path_text(st.spec, st.flutter_tables_path);
}

}  // namespace

StudySpec study_spec(const RunSpec& run) {
  const StatisticsAnalysis& a = *run.statistics;
  StudySpec s;
  s.tuned = build_tuned_row(run);
  s.aero = aero_source(run);
  s.model = a.model;
  s.levels = a.levels;
  s.samples = a.samples;
  s.seed = a.seed;
  s.keep_blades = false;  // sample_blades() draws them again (the same rows)
  s.backend = a.backend;
  if (run.response) {
    const ResponseAnalysis& r = *run.response;
    StudyResponse q;
    q.k = r.k;
    q.engine_orders = r.engine_orders;
    q.band.omega_min = r.omega_min;
    q.band.omega_max = r.omega_max;
    q.band.points = r.points;
    q.wake_amplitude = r.wake_amplitude;
    q.peak.refine_resonances = r.refine;
    s.response = q;
  }
  if (run.modes) s.modes = StudyModes{run.modes->k.front()};
  if (run.flutter) {
    StudyFlutter f;
    f.range = flutter_range(run.flutter->range);
    s.flutter = f;
  }
  return s;
}

const Analysis& statistics_analysis() {
  static const Analysis a{"statistics", {"samples.csv", "statistics.csv", "sample_blades.csv"},
                          present,      read,
                          units,        run,
                          "statistics", describe_statistics_tables};
  return a;
}

}  // namespace bladerow::cli
