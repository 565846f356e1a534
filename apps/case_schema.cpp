// The sections of one run of a case file (case_schema.hpp): [row], [blade], [aero], [solver],
// the analyses (each analysis file reads its own table) and the rows the run will build.
#include "case_schema.hpp"

#include <cmath>
#include <stdexcept>

#include "analysis_paths.hpp"
#include "analysis_registry.hpp"
#include "blade_csv.hpp"
#include "bladerow/aero/admissible_domain.hpp"
#include "bladerow/structure/admissible_structure.hpp"
#include "compressible.hpp"

namespace bladerow::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxThreads = 256;
constexpr int kMaxKPoints = 10000;

const std::vector<std::string> kDofNames = {"coupled", "torsion-only", "bending-only"};
const std::vector<std::string> kSpacingNames = {"logarithmic", "linear"};

void read_row(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const Scope s = r.child(root, "row");
  if (s.empty()) {
    r.missing(root, "row", "missing table [row] (blades, gap_chord, stagger_deg, dof)");
    ok = false;
    return;
  }
  r.check_keys(s, {"blades", "gap_chord", "stagger_deg", "dof", "omega0"});
  if (const auto n = r.integer(s, "blades", true, 2, kMaxBlades))
    run.blades = static_cast<int>(*n);
  else
    ok = false;
  if (const auto v = r.real(s, "gap_chord", true, rule::positive, "must be > 0"))
    run.geometry.gap_chord = *v;
  else
    ok = false;
  if (const auto v = r.real(
          s, "stagger_deg", true, [](double x) { return std::abs(x) < 90.0; },
          "must satisfy |stagger_deg| < 90")) {
    run.stagger_deg = *v;
    run.geometry.stagger = *v * kPi / 180.0;
  } else {
    ok = false;
  }
  if (const auto i = r.choice(s, "dof", true, kDofNames))
    run.dof = DofModelFromString(kDofNames[*i]);
  else
    ok = false;
  if (s.find("omega0")) {
    if (const auto v = r.real(s, "omega0", false, rule::positive, "must be > 0")) {
      run.omega0 = *v;
      // The library's domain (structure/admissible_structure.hpp).
      if (const DomainCheck c = check_reference_frequency_domain(*v); !c) {
        r.error(s.find("omega0"), s.field("omega0"), c.message);
        ok = false;
      }
    } else {
      ok = false;
    }
  }
}

void read_blade(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const Scope s = r.child(root, "blade");
  if (s.empty()) {
    r.missing(root, "blade", "missing table [blade] (mu, r_alpha, omega_h, omega_alpha, ...)");
    ok = false;
    return;
  }
  r.check_keys(s, blade_field_names());
  BladeProperties& b = run.blade;
  const auto get = [&](const char* key, bool required, auto pred, const char* rule, double& out) {
    if (!s.find(key) && !required) return;
    if (const auto v = r.real(s, key, required, pred, rule))
      out = *v;
    else
      ok = false;
  };
  get("mu", true, rule::positive, "must be > 0", b.mu);
  get("r_alpha", true, rule::positive, "must be > 0", b.r_alpha);
  get("x_alpha", false, rule::any, "", b.x_alpha);
  get("a", false, rule::any, "", b.a);
  get("omega_h", true, rule::positive, "must be > 0", b.omega_h);
  get("omega_alpha", true, rule::positive, "must be > 0", b.omega_alpha);
  get("zeta_h", false, rule::non_negative, "must be >= 0", b.zeta_h);
  get("zeta_alpha", false, rule::non_negative, "must be >= 0", b.zeta_alpha);
  if (ok && !(b.r_alpha * b.r_alpha > b.x_alpha * b.x_alpha)) {
    const Found f = s.find("x_alpha") ? s.find("x_alpha") : s.find("r_alpha");
    r.error(f, s.field(s.find("x_alpha") ? "x_alpha" : "r_alpha"),
            "the section mass matrix must be positive definite: need r_alpha^2 > x_alpha^2 "
            "(r_alpha = " +
                message_number(b.r_alpha) + ", x_alpha = " + message_number(b.x_alpha) + ")");
    ok = false;
  }
  // The library's domain of a blade (structure/admissible_structure.hpp), at the field it
  // names; the frequency ratios against omega0 (the case's, or this blade's omega_alpha: the
  // mean of a tuned row).
  if (!ok) return;
  const DomainCheck c = check_blade_domain(b, run.omega0.value_or(b.omega_alpha));
  if (c) return;
  const Found at = s.find(c.field);  // an optional field left out has an admissible default
  r.error(at ? at : root.find("blade"), s.field(c.field), c.message);
  ok = false;
}

void read_solver(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const Scope solver = r.child(root, "solver");
  r.check_keys(solver, {"method", "threads", "memory_limit_gib"});
  if (solver.find("method")) {
    if (const auto i = r.choice(solver, "method", false, solver_method_names())) {
      run.solver_spec.method = solver_method_names()[*i];
      run.solver = solver_method_from_name(run.solver_spec.method);
    } else
      ok = false;
  }
  if (solver.find("threads")) {
    if (const auto t = r.integer(solver, "threads", false, 1, kMaxThreads))
      run.solver_spec.threads = static_cast<int>(*t);
    else
      ok = false;
  }
  if (solver.find("memory_limit_gib")) {
    if (const auto v = r.real(solver, "memory_limit_gib", false, rule::positive, "must be > 0"))
      run.solver_spec.memory_limit_gib = *v;
    else
      ok = false;
  }
}

/// Every analysis table of `root`, then the rules between analyses.
void read_analyses(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  for (const Analysis* a : analyses())
    if (const Scope s = r.child(root, a->key); !s.empty()) a->read(r, s, run, ok);
  if (run.statistics) check_statistics_case(r, root, run, ok);
  if (run.arrangement) check_arrangement_case(r, root, run, ok);
  if (run.design) check_design_case(r, root, run, ok);

  int count = 0;
  for (const Analysis* a : analyses()) count += a->present(run);
  if (count == 0) {
    r.error(
        root.anchor_line, root.path.empty() ? "case" : root.path,
        "no analysis: add at least one of [modes], [rootlocus], [flutter], [response], [sweep], "
        "[statistics], [arrangement], [design]",
        root.anchor_layer);
    ok = false;
  }
  // Two analyses that write the same table cannot both run.
  const auto& all = analyses();
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const Analysis& a = *all[i];
      const Analysis& b = *all[j];
      if (!a.present(run) || !b.present(run) || a.tables.front() != b.tables.front()) continue;
      r.error(root.find(b.key), root.field(b.key),
              "[" + std::string(a.key) + "] and [" + b.key + "] both write " + a.tables.front() +
                  ": use one per case (or per variant)");
      ok = false;
    }
}

/// The row of every value of the run's sweep, through the library's validation.
void check_sweep_rows(Reader& r, const Scope& root, const RunSpec& run) {
  const Scope s = r.child(root, "sweep");
  if (run.sweep->parameter == SweepParameter::MistuningLevel && swept_mistuning_index(run) < 0) {
    r.error(s.find("parameter"), s.field("parameter"),
            "'mistuning-level' needs exactly one alternating, random-normal or rogue-blade "
            "mistuning in the case");
    return;
  }
  const Found values = s.find("values");
  for (const double v : run.sweep->values) {
    try {
      const BladeRow row = sweep_row(run, run.sweep->parameter, v);
      if (run.solver == Method::Tuned && !is_tuned(row)) {
        r.error(
            values, s.field("values"),
            "value " + message_number(v) + " gives a mistuned row, but solver.method is 'tuned'");
        return;
      }
    } catch (const std::invalid_argument& e) {
      r.error(values, s.field("values"),
              "value " + message_number(v) + " gives a row that is not admissible: " + e.what());
      return;
    }
  }
}

/// The library's admissible aerodynamic domain (bladerow/aero/admissible_domain.hpp) for every
/// k (or k range, one discretisation as AeroInterpolant) the run's analyses evaluate, about the
/// tuned blade's axis (and each swept axis): what the library would reject at run time is
/// reported here, at the field the domain check names. One message per run.
void check_aero_domain_of(Reader& r, const Scope& root, const RunSpec& run) {
  struct Use {
    const char* table;
    double k, k_max, axis;
  };
  std::vector<Use> uses;
  const double a = run.blade.a;
  if (run.modes)
    for (const double k : run.modes->k) uses.push_back({"modes", k, 0.0, a});
  if (run.response) uses.push_back({"response", run.response->k, 0.0, a});
  if (run.rootlocus)
    uses.push_back({"rootlocus", run.rootlocus->range.k_min, run.rootlocus->range.k_max, a});
  if (run.flutter)
    uses.push_back({"flutter", run.flutter->range.k_min, run.flutter->range.k_max, a});
  if (run.sweep) {
    uses.push_back({"sweep", run.sweep->range.k_min, run.sweep->range.k_max, a});
    if (run.sweep->parameter == SweepParameter::ElasticAxis)
      for (const double v : run.sweep->values)
        uses.push_back({"sweep", run.sweep->range.k_min, run.sweep->range.k_max, v});
  }
  for (const Use& u : uses) {
    const DomainCheck c = check_aero_domain(run.geometry, u.k, u.axis, run.aero, u.k_max);
    if (c) continue;
    std::string table = u.table, key = u.k_max > 0.0 ? "k_min" : "k";
    if (c.field == "gap_chord") table = "row", key = "gap_chord";
    if (c.field == "stagger") table = "row", key = "stagger_deg";
    if (c.field == "terms") table = "aero", key = "terms";
    if (c.field == "elastic_axis")
      key = u.axis == a ? "a" : "values", table = u.axis == a ? "blade" : "sweep";
    if (c.field == "k" && c.message.rfind("k_max", 0) == 0) key = "k_max";
    const Scope s = r.child(root, table);
    const Found at = s.find(key);
    r.error(at ? at : root.find(table), s.field(key), c.message);
    return;
  }
}

/// Checks that need the whole run: the rows the library will build.
void check_rows(Reader& r, const Scope& root, const RunSpec& run, bool ok) {
  if (!ok) return;  // the row is incomplete: its own errors say why
  check_aero_domain_of(r, root, run);
  check_subsonic_run(r, root, run);
  const Found blade_table = root.find("blade");
  const Found mistuning_table = root.find("mistuning");
  const Found where = mistuning_table ? mistuning_table : blade_table;
  try {
    const BladeRow row = build_row(run);
    if (run.solver == Method::Tuned && !is_tuned(row)) {
      r.error(root.find("solver"), root.field("solver.method"),
              "'tuned' needs a tuned row, but the mistuning makes the blades differ");
    }
    const Scope solver = r.child(root, "solver");
    // A study's paths are its own (statistics_schema.cpp checks their memory).
    for (const PathProblem& p :
         run.statistics ? std::vector<PathProblem>{} : check_paths(run, row)) {
      const Found at = p.key == "solver.method" ? solver.find("method") : root.find(p.key);
      r.error(at ? at : root.find("row"), root.field(p.key), p.what);
    }
  } catch (const std::invalid_argument& e) {
    r.error(where, mistuning_table ? "mistuning" : "blade",
            std::string("the row is not admissible: ") + e.what());
    return;
  }
  if (run.sweep) check_sweep_rows(r, root, run);
}

}  // namespace

const std::vector<std::string>& root_keys() {
  static const std::vector<std::string> keys = {
      "title",      "description", "row",       "blade",   "mistuning", "aero",
      "solver",     "modes",       "rootlocus", "flutter", "response",  "sweep",
      "statistics", "arrangement", "design",    "variants"};
  return keys;
}

const std::vector<std::string>& variant_keys() {
  static const std::vector<std::string> keys = {
      "name",      "label",   "row",      "blade", "mistuning",  "aero",        "solver", "modes",
      "rootlocus", "flutter", "response", "sweep", "statistics", "arrangement", "design"};
  return keys;
}

const std::vector<std::string>& k_range_keys() {
  static const std::vector<std::string> keys = {"k_min", "k_max", "k_points", "spacing"};
  return keys;
}

bool read_k_range(Reader& r, const Scope& s, KRange& range) {
  bool ok = true;
  if (const auto v = r.real(s, "k_min", true, rule::positive, "must be > 0"))
    range.k_min = *v;
  else
    ok = false;
  if (const auto v = r.real(s, "k_max", true, rule::positive, "must be > 0"))
    range.k_max = *v;
  else
    ok = false;
  if (ok && !(range.k_max > range.k_min)) {
    r.error(s.find("k_max"), s.field("k_max"),
            "must be > k_min (" + message_number(range.k_min) + "), got " +
                message_number(range.k_max));
    ok = false;
  }
  if (s.find("k_points")) {
    if (const auto n = r.integer(s, "k_points", false, 2, kMaxKPoints))
      range.k_points = static_cast<int>(*n);
    else
      ok = false;
  }
  if (s.find("spacing")) {
    if (const auto i = r.choice(s, "spacing", false, kSpacingNames))
      range.logarithmic = *i == 0;
    else
      ok = false;
  }
  return ok;
}

RunSpec read_run(Reader& r, const Scope& root, bool& ok) {
  RunSpec run;
  read_row(r, root, run, ok);
  read_blade(r, root, run, ok);
  if (root.find("statistics")) run.statistics.emplace();  // [mistuning]'s seed rule
  read_mistuning(r, root, run, ok);
  read_aero(r, root, run, ok);
  read_solver(r, root, run, ok);
  read_analyses(r, root, run, ok);
  check_rows(r, root, run, ok);
  return run;
}

}  // namespace bladerow::cli
