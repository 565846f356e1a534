// [design]: intentional mistuning design (arrangement_schema.hpp; the library's
// arrangement/intentional_mistuning.hpp): the smallest amplitude of a pattern that makes the
// case's tuned row stable at the k values (or flutter-free up to a speed), or the best standard
// pattern within the budget amplitude_max.
//   design_history.csv   evaluation,pattern,amplitude,margin,stable
//   design_summary.csv   pattern,found,amplitude,lower,margin_lower,margin_upper,certified,
//                        dense_margin_lower,dense_margin_upper,solves
//   design_patterns.csv  pattern,family,levels,harmonic,phase_deg,margin   (pattern = "best")
//   design_blades.csv    blade,mu,r_alpha,x_alpha,a,omega_h,omega_alpha,zeta_h,zeta_alpha
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis_registry.hpp"
#include "arrangement_tables.hpp"
#include "csv_writer.hpp"

namespace bladerow::cli {
namespace {

constexpr double kDegPerRad = 57.295779513082320876798;

const std::vector<std::string> kHistoryColumns = {"evaluation", "pattern", "amplitude", "margin",
                                                  "stable"};
const std::vector<std::string> kSummaryColumns = {"pattern",
                                                  "found",
                                                  "amplitude",
                                                  "lower",
                                                  "margin_lower",
                                                  "margin_upper",
                                                  "certified",
                                                  "dense_margin_lower",
                                                  "dense_margin_upper",
                                                  "solves"};
const std::vector<std::string> kTables = {"design_history.csv", "design_summary.csv",
                                          "design_patterns.csv", "design_blades.csv"};
const std::vector<std::string> kPatternColumns = {"pattern",  "family",    "levels",
                                                  "harmonic", "phase_deg", "margin"};

bool present(const RunSpec& run) {
  return run.design.has_value();
}
void read(Reader& r, const Scope& s, RunSpec& run, bool& ok) {
  read_design(r, s, run, ok);
}

double units(const RunSpec& run) {
  const DesignAnalysis& d = *run.design;
  const double bisection = std::log2(
      std::max(2.0, d.options.amplitude_max / d.options.scan_points / d.options.tolerance));
  double n = d.options.scan_points + 1 + bisection + (d.options.certify ? 2 : 0);
  if (d.pattern == "best") n += static_cast<double>(d.max_levels + run.blades / 2);
  return n;
}

struct Evaluation {
  std::string pattern;
  double amplitude, margin;
};

void write_history(const std::string& dir, const std::vector<Evaluation>& history) {
  CsvWriter csv(table_path(dir, "design_history.csv"), kHistoryColumns);
  int i = 0;
  for (const Evaluation& e : history) {
    csv.add(i++).add(e.pattern).add(e.amplitude);
    add_margin(csv, e.margin);
    csv.add(e.margin > 0.0 ? 1 : 0);
    csv.end_row();
  }
  csv.close();
}

void write_summary(const std::string& dir, const ThresholdResult& t) {
  CsvWriter csv(table_path(dir, "design_summary.csv"), kSummaryColumns);
  csv.add(t.pattern.name()).add(t.found ? 1 : 0).add(t.amplitude).add(t.lower);
  add_margin(csv, t.margin_lower);
  add_margin(csv, t.margin_upper);
  csv.add(t.certified ? 1 : 0);
  add_margin(csv, t.dense_margin_lower);
  add_margin(csv, t.dense_margin_upper);
  csv.add(t.solves);
  csv.end_row();
  csv.close();
}

void write_patterns(const std::string& dir, const BestPatternResult& b) {
  CsvWriter csv(table_path(dir, "design_patterns.csv"), kPatternColumns);
  for (const PatternCandidate& c : b.candidates) {
    csv.add(c.pattern.name()).add(ToString(c.pattern.family)).add(c.pattern.levels);
    csv.add(c.pattern.harmonic).add(c.pattern.phase * kDegPerRad);
    add_margin(csv, c.margin);
    csv.end_row();
  }
  csv.close();
}

void threshold_json(JsonWriter& j, const ThresholdResult& t) {
  j.begin_object("threshold");
  j.value("pattern", t.pattern.name()).value("status", ToString(t.status));
  j.value("message", t.message).value("found", t.found).value("stable_tuned", t.stable_tuned);
  j.value("amplitude", t.amplitude).value("lower", t.lower);
  j.value("margin_lower", t.margin_lower).value("margin_upper", t.margin_upper);
  j.value("certified", t.certified);
  j.value("dense_margin_lower", t.dense_margin_lower);
  j.value("dense_margin_upper", t.dense_margin_upper);
  j.value("solves", t.solves).value("seconds", t.seconds);
  j.end_object();
}

void describe(JsonWriter& j) {
  describe_table(j, "design_history.csv", "every margin evaluation of the [design] search",
                 {{"evaluation", "order"},
                  {"pattern", "the pattern evaluated"},
                  {"amplitude", "peak-to-peak deviation (0.01 = 1 %)"},
                  {"margin",
                   "least-stable: -max mu_bar; flutter-speed: V_F - speed (empty: "
                   "+-inf, no flutter in / below the k range)"},
                  {"stable", "1 when margin > 0"}});
  describe_table(j, "design_summary.csv", "the threshold amplitude of [design]",
                 {{"amplitude", "the smallest stable amplitude (bracket's stable end)"},
                  {"lower", "the bracket's unstable end"},
                  {"certified", "1 when the dense E-matrix margins have the same signs"}});
  describe_table(j, "design_patterns.csv", "every candidate pattern at amplitude_max",
                 {{"margin", "as design_history.csv"}});
  describe_table(j, "design_blades.csv", "the designed row at the threshold amplitude",
                 {{"blade", "s"}});
}

std::string run(const AnalysisContext& ctx, JsonWriter& j) {
  const RunSpec& run = ctx.run;
  const DesignAnalysis& d = *run.design;
  const BladeRow tuned = build_tuned_row(run);
  AeroSource aero = aero_source(run);
  std::vector<Evaluation> history;
  std::string current = d.pattern == "best" ? "candidates" : d.shape.name();
  DesignOptions o = d.options;
  o.method = is_dense_method(run.solver) ? run.solver : Method::Automatic;
  o.on_evaluation = [&](double a, double m) {
    history.push_back({current, a, m});
    ctx.progress.stage(stage_prefix(run) + "design: " + current + " amplitude " + format_double(a) +
                       " margin " + format_double(m) + " (" + std::to_string(history.size()) +
                       " solves)");
    ctx.progress.advance();
  };
  ThresholdResult t;
  BestPatternResult best;
  if (d.pattern == "best") {
    const auto candidates =
        standard_patterns(run.blades, d.max_levels, d.shape.field, d.shape.scale);
    best = best_pattern(tuned, aero, candidates, d.target, o);
    rethrow_interrupt();
    if (!best.IsSolutionUsable()) throw std::runtime_error("[design]: " + best.message);
    // The candidates at the budget first, then the best one's threshold search.
    for (std::size_t i = 0; i < history.size(); ++i)
      history[i].pattern =
          i < candidates.size() ? candidates[i].name() : best.threshold.pattern.name();
    t = best.threshold;
  } else {
    t = find_threshold_amplitude(tuned, aero, d.shape, d.target, o);
    rethrow_interrupt();
    if (!t.IsSolutionUsable()) throw std::runtime_error("[design]: " + t.message);
  }
  write_history(ctx.dir, history);
  write_summary(ctx.dir, t);
  if (d.pattern == "best") write_patterns(ctx.dir, best);
  write_blade_table(table_path(ctx.dir, "design_blades.csv"),
                    apply_pattern(tuned, t.pattern, t.amplitude));

  j.begin_object("design");
  j.value("objective", ToString(d.target.objective));
  j.value("pattern", d.pattern).value("property", ToString(d.shape.field));
  j.value("scale", ToString(d.shape.scale));
  j.value("amplitude_max", d.options.amplitude_max).value("scan_points", d.options.scan_points);
  j.value("tolerance", d.options.tolerance).value("certify", d.options.certify);
  j.value("method", "scan of [0, amplitude_max] then bisection on full solves (" +
                        ToString(o.method) + "), bracket ends re-solved by dense-e-matrix");
  if (d.pattern == "best") j.value("best", best.message);
  threshold_json(j, t);
  std::vector<std::string> tables = {"design_history.csv", "design_summary.csv",
                                     "design_blades.csv"};
  if (d.pattern == "best") tables.push_back("design_patterns.csv");
  tables_json(j, tables);
  j.end_object();
  return "";
}

}  // namespace

const Analysis& design_analysis() {
  static const Analysis a{"design", kTables, present, read, units, run, nullptr, describe};
  return a;
}

}  // namespace bladerow::cli
