// [arrangement] and [design] of a case file (arrangement_schema.hpp): their keys, values and
// the rules between them and the rest of the run, so that `validate` accepts what `run` runs.
#include "arrangement_schema.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis_paths.hpp"
#include "blade_csv.hpp"
#include "bladerow/aero/admissible_domain.hpp"
#include "bladerow/structure/admissible_structure.hpp"
#include "case_schema.hpp"

namespace bladerow::cli {
namespace {

constexpr long long kMaxEvaluations = 1000000000;
constexpr long long kMaxRandomOrders = 10000000;
constexpr int kMaxPoints = 100000;
constexpr double kPi = 3.14159265358979323846;

const std::vector<std::string> kObjectiveNames = {"least-stable", "flutter-speed", "response"};
const std::vector<std::string> kDesignObjectiveNames = {"least-stable", "flutter-speed"};
const std::vector<std::string> kSearchNames = {"annealing", "greedy"};
const std::vector<std::string> kSwapNames = {"candidates", "all-roots", "dense"};
const std::vector<std::string> kPatternNames = {"alternating", "k-level", "sinusoidal", "best"};
const std::vector<std::string> kScaleNames = {"relative", "absolute"};

/// `key` present although `objective` does not use it.
void not_for(Reader& r, const Scope& s, const std::string& key, const std::string& objective,
             bool& ok) {
  // A variant that changes the objective may leave the base's keys behind: those are ignored.
  if (const Found f = s.find(key); f && f.layer == s.layer_of("objective")) {
    r.error(f, s.field(key), "does not apply to objective '" + objective + "'");
    ok = false;
  }
}

void read_response_keys(Reader& r, const Scope& s, RunSpec& run, ArrangementAnalysis& a, bool& ok) {
  if (const auto k = r.real_list(s, "k", true, rule::positive, "must be > 0", 1))
    a.k = *k;
  else
    ok = false;
  const long long top = std::max(0, run.blades - 1);
  if (const auto e = r.integer_list(s, "engine_orders", true, 0, top)) {
    for (const long long v : *e) {
      if (std::find(a.engine_orders.begin(), a.engine_orders.end(), v) != a.engine_orders.end()) {
        r.error(s.find("engine_orders"), s.field("engine_orders"),
                "engine order " + std::to_string(v) + " is listed twice");
        ok = false;
      }
      a.engine_orders.push_back(static_cast<int>(v));
    }
  } else {
    ok = false;
  }
  // The library's domain (structure/admissible_structure.hpp).
  const auto forcing = [](double v) { return check_forcing_frequency_domain(v).ok; };
  const std::string forcing_rule =
      "must be in [" + message_number(StructureDomain::forcing_ratio_min) + ", " +
      message_number(StructureDomain::forcing_ratio_max) + "] (omega/omega0)";
  const auto lo = r.real(s, "omega_min", true, forcing, forcing_rule);
  const auto hi = r.real(s, "omega_max", true, forcing, forcing_rule);
  if (lo && hi && !(*hi > *lo)) {
    r.error(s.find("omega_max"), s.field("omega_max"),
            "must be > omega_min (" + message_number(*lo) + "), got " + message_number(*hi));
    ok = false;
  } else if (lo && hi) {
    a.omega_min = *lo;
    a.omega_max = *hi;
  } else {
    ok = false;
  }
  if (s.find("points")) {
    if (const auto n = r.integer(s, "points", false, 2, kMaxPoints))
      a.points = static_cast<int>(*n);
    else
      ok = false;
  }
}

void read_fixed_slots(Reader& r, const Scope& s, const RunSpec& run, ArrangementAnalysis& a,
                      bool& ok) {
  const Found f = s.find("fixed_slots");
  if (!f) return;
  if (const auto* array = f.node->as_array(); array != nullptr && array->empty()) return;
  const auto slots = r.integer_list(s, "fixed_slots", false, 0, std::max(0, run.blades - 1));
  if (!slots) {
    ok = false;
    return;
  }
  for (const long long v : *slots) {
    if (std::find(a.fixed_slots.begin(), a.fixed_slots.end(), v) != a.fixed_slots.end()) {
      r.error(f, s.field("fixed_slots"), "slot " + std::to_string(v) + " is listed twice");
      ok = false;
      return;
    }
    a.fixed_slots.push_back(static_cast<int>(v));
  }
  if (run.blades >= 2 && static_cast<int>(a.fixed_slots.size()) > run.blades - 2) {
    r.error(f, s.field("fixed_slots"),
            "leaves fewer than two free slots (" + std::to_string(a.fixed_slots.size()) + " of " +
                std::to_string(run.blades) + " fixed): nothing to arrange");
    ok = false;
  }
}

void read_search_keys(Reader& r, const Scope& s, const RunSpec& run, ArrangementAnalysis& a,
                      bool& ok) {
  if (const auto v = r.integer(s, "seed", true, 0, std::numeric_limits<long long>::max()))
    a.seed = static_cast<std::uint64_t>(*v);
  else
    ok = false;
  if (const auto v = r.integer(s, "evaluations", true, 1, kMaxEvaluations))
    a.evaluations = *v;
  else
    ok = false;
  read_fixed_slots(r, s, run, a, ok);
  if (s.find("unbalance_limit")) {
    if (const auto v = r.real(s, "unbalance_limit", false, rule::non_negative, "must be >= 0"))
      a.unbalance_limit = *v;
    else
      ok = false;
  }
  if (s.find("random_orders")) {
    if (const auto v = r.integer(s, "random_orders", false, 0, kMaxRandomOrders))
      a.random_orders = static_cast<int>(*v);
    else
      ok = false;
  }
  if (s.find("search")) {
    if (const auto i = r.choice(s, "search", false, kSearchNames))
      a.search = SearchMethodFromString(kSearchNames[*i]);
    else
      ok = false;
  }
  if (s.find("swap")) {
    if (const auto i = r.choice(s, "swap", false, kSwapNames))
      a.swap = SwapEvaluationFromString(kSwapNames[*i]);
    else
      ok = false;
  }
}

void read_design_pattern(Reader& r, const Scope& s, const RunSpec& run, DesignAnalysis& d,
                         bool& ok) {
  if (s.find("pattern")) {
    if (const auto i = r.choice(s, "pattern", false, kPatternNames))
      d.pattern = kPatternNames[*i];
    else
      ok = false;
  }
  if (d.pattern != "best") d.shape.family = PatternFamilyFromString(d.pattern);
  const auto only = [&](const char* key, bool applies, const char* which) {
    const Found f = s.find(key);
    if (f && !applies) {
      r.error(f, s.field(key), std::string("only applies to pattern '") + which + "'");
      ok = false;
    }
    return f && applies;
  };
  const int n = std::max(2, run.blades);
  if (only("levels", d.pattern == "k-level", "k-level")) {
    if (const auto v = r.integer(s, "levels", false, 2, n))
      d.shape.levels = static_cast<int>(*v);
    else
      ok = false;
  } else if (d.pattern == "k-level") {
    d.shape.levels = std::min(3, n);
  }
  if (only("harmonic", d.pattern == "sinusoidal", "sinusoidal")) {
    if (const auto v = r.integer(s, "harmonic", false, 1, n / 2))
      d.shape.harmonic = static_cast<int>(*v);
    else
      ok = false;
  }
  if (only("phase_deg", d.pattern == "sinusoidal", "sinusoidal")) {
    if (const auto v = r.real(s, "phase_deg", false, rule::any, ""))
      d.shape.phase = *v * kPi / 180.0;
    else
      ok = false;
  }
  if (only("max_levels", d.pattern == "best", "best")) {
    if (const auto v = r.integer(s, "max_levels", false, 2, n))
      d.max_levels = static_cast<int>(*v);
    else
      ok = false;
  }
  if (s.find("property")) {
    if (const auto i = r.choice(s, "property", false, blade_field_names()))
      d.shape.field = BladeFieldFromString(blade_field_names()[*i]);
    else
      ok = false;
  }
  if (s.find("scale")) {
    if (const auto i = r.choice(s, "scale", false, kScaleNames))
      d.shape.scale = MistuningScaleFromString(kScaleNames[*i]);
    else
      ok = false;
  }
}

void read_design_search(Reader& r, const Scope& s, DesignAnalysis& d, bool& ok) {
  if (const auto v = r.real(s, "amplitude_max", true, rule::positive, "must be > 0"))
    d.options.amplitude_max = *v;
  else
    ok = false;
  if (s.find("scan_points")) {
    if (const auto v = r.integer(s, "scan_points", false, 1, 10000))
      d.options.scan_points = static_cast<int>(*v);
    else
      ok = false;
  }
  if (s.find("tolerance")) {
    if (const auto v = r.real(s, "tolerance", false, rule::positive, "must be > 0"))
      d.options.tolerance = *v;
    else
      ok = false;
  }
  if (const auto b = r.boolean(s, "certify"))
    d.options.certify = *b;
  else if (s.find("certify"))
    ok = false;
}

/// Every k of the analysis through the library's admissible aerodynamic domain.
void check_k_domain(Reader& r, const Scope& s, const RunSpec& run, const std::vector<double>& ks) {
  for (const double k : ks) {
    const DomainCheck c = check_aero_domain(run.geometry, k, run.blade.a, run.aero);
    if (c) continue;
    r.error(s.find("k"), s.field("k"), c.message);
    return;
  }
}

/// objective = "flutter-speed" reads the k range of [flutter].
void needs_flutter_range(Reader& r, const Scope& s, const RunSpec& run, bool& ok) {
  if (run.flutter) return;
  r.error(s.find("objective"), s.field("objective"),
          "'flutter-speed' needs a [flutter] table (k_min, k_max: the range of the flutter "
          "searches)");
  ok = false;
}

/// [statistics] runs alone.
void not_with_statistics(Reader& r, const Scope& root, const char* key, const RunSpec& run,
                         bool& ok) {
  if (!run.statistics) return;
  r.error(root.find(key), root.field(key),
          std::string("[") + key +
              "] does not combine with [statistics] (run it in a case of "
              "its own)");
  ok = false;
}

}  // namespace

const std::vector<std::string>& arrangement_keys() {
  static const std::vector<std::string> keys = {
      "objective",     "k",      "engine_orders", "omega_min",   "omega_max",
      "points",        "seed",   "evaluations",   "fixed_slots", "unbalance_limit",
      "random_orders", "search", "swap"};
  return keys;
}

const std::vector<std::string>& design_keys() {
  static const std::vector<std::string> keys = {
      "objective",  "k",        "speed", "pattern",       "levels",      "harmonic",  "phase_deg",
      "max_levels", "property", "scale", "amplitude_max", "scan_points", "tolerance", "certify"};
  return keys;
}

void read_arrangement(Reader& r, const Scope& s, RunSpec& run, bool& ok) {
  r.check_keys(s, arrangement_keys());
  ArrangementAnalysis a;
  const auto i = r.choice(s, "objective", true, kObjectiveNames);
  if (!i) {
    ok = false;
    run.arrangement = a;
    return;
  }
  a.objective = ObjectiveKindFromString(kObjectiveNames[*i]);
  const std::string name = kObjectiveNames[*i];
  if (a.objective == ObjectiveKind::LeastStable) {
    if (const auto k = r.real_list(s, "k", true, rule::positive, "must be > 0", 1000))
      a.k = *k;
    else
      ok = false;
  }
  if (a.objective == ObjectiveKind::Response) read_response_keys(r, s, run, a, ok);
  if (a.objective != ObjectiveKind::Response)
    for (const char* key : {"engine_orders", "omega_min", "omega_max", "points"})
      not_for(r, s, key, name, ok);
  if (a.objective == ObjectiveKind::FlutterSpeed) not_for(r, s, "k", name, ok);
  read_search_keys(r, s, run, a, ok);
  run.arrangement = a;
}

void read_design(Reader& r, const Scope& s, RunSpec& run, bool& ok) {
  r.check_keys(s, design_keys());
  DesignAnalysis d;
  if (const auto i = r.choice(s, "objective", true, kDesignObjectiveNames)) {
    d.target.objective = *i == 0 ? DesignObjective::LeastStable : DesignObjective::FlutterSpeed;
    if (*i == 0) {
      if (const auto k = r.real_list(s, "k", true, rule::positive, "must be > 0", 1000))
        d.target.k = *k;
      else
        ok = false;
      not_for(r, s, "speed", kDesignObjectiveNames[*i], ok);
    } else {
      if (const auto v = r.real(s, "speed", true, rule::positive, "must be > 0"))
        d.target.speed = *v;
      else
        ok = false;
      not_for(r, s, "k", kDesignObjectiveNames[*i], ok);
    }
  } else {
    ok = false;
  }
  read_design_pattern(r, s, run, d, ok);
  read_design_search(r, s, d, ok);
  run.design = d;
}

}  // namespace bladerow::cli

namespace bladerow::cli {

void check_arrangement_case(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const Scope s = r.child(root, "arrangement");
  const ArrangementAnalysis& a = *run.arrangement;
  not_with_statistics(r, root, "arrangement", run, ok);
  const bool explicit_only =
      !run.mistuning.empty() &&
      std::all_of(run.mistuning.begin(), run.mistuning.end(),
                  [](const Mistuning& m) { return m.spec.kind == MistuningKind::Explicit; });
  if (!explicit_only) {
    const Found m = root.find("mistuning");
    r.error(m ? m : root.find("arrangement"), m ? root.field("mistuning") : s.path,
            "[arrangement] places the case's measured blades: it needs [mistuning] kind = "
            "\"explicit\" (the per-blade table, slot s = row s) and no generated mistuning");
    ok = false;
  }
  if (a.objective == ObjectiveKind::FlutterSpeed) needs_flutter_range(r, s, run, ok);
  if (ok) check_k_domain(r, s, run, a.k);
  // The final arrangement is re-checked by a dense solve of the whole row.
  if (ok && run.blades >= 2) {
    const double bytes = dense_eigen_bytes(run.blades, run.dof);
    if (bytes > run.solver_spec.memory_limit_gib * 1073741824.0) {
      r.error(root.find("arrangement"), s.path,
              "the dense re-check of an arrangement needs " + format_bytes(bytes) +
                  ", over solver.memory_limit_gib = " +
                  message_number(run.solver_spec.memory_limit_gib));
      ok = false;
    }
  }
}

void check_design_case(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const Scope s = r.child(root, "design");
  DesignAnalysis& d = *run.design;
  not_with_statistics(r, root, "design", run, ok);
  for (const Mistuning& m : run.mistuning) {
    if (m.spec.kind == MistuningKind::None) continue;
    r.error(root.find("mistuning"), root.field("mistuning"),
            "[design] adds its pattern to the tuned row: remove the [mistuning] table (or use "
            "kind = \"none\")");
    ok = false;
    break;
  }
  if (d.target.objective == DesignObjective::FlutterSpeed) {
    needs_flutter_range(r, s, run, ok);
    if (run.flutter) d.target.range = flutter_range(run.flutter->range);
  }
  if (!ok) return;
  check_k_domain(r, s, run, d.target.k);
  // Every row the search may build: the largest amplitude of each pattern it tries.
  const BladeRow tuned = build_tuned_row(run);
  const std::vector<MistuningPattern> patterns =
      d.pattern == "best"
          ? standard_patterns(run.blades, d.max_levels, d.shape.field, d.shape.scale)
          : std::vector<MistuningPattern>{d.shape};
  for (const MistuningPattern& p : patterns) {
    try {
      (void)apply_pattern(tuned, p, d.options.amplitude_max);
    } catch (const std::invalid_argument& e) {
      r.error(s.find("amplitude_max"), s.field("amplitude_max"),
              p.name() + " at amplitude " + message_number(d.options.amplitude_max) +
                  " gives a row that is not admissible: " + e.what());
      ok = false;
      return;
    }
  }
}

}  // namespace bladerow::cli
