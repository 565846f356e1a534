// The tables of a flutter search (flutter_tables.hpp).
#include "flutter_tables.hpp"

#include "analysis.hpp"
#include "bladerow/solvers/eigen_solve.hpp"

namespace bladerow::cli {
namespace {

const std::vector<std::string> kFlutterColumns = {"parameter", "value",   "k_F",        "nu_F",
                                                  "V_F",       "omega_F", "dominant_r", "status"};
const std::vector<std::string> kCrossingColumns = {"parameter",  "value",    "branch", "direction",
                                                   "k",          "nu_bar",   "V",      "mu_bar",
                                                   "dominant_r", "converged"};
const std::vector<std::string> kFlutterModeColumns = {"parameter", "value",    "blade",   "h_re",
                                                      "h_im",      "alpha_re", "alpha_im"};

}  // namespace

const std::vector<std::string>& flutter_table_names() {
  static const std::vector<std::string> names = {"flutter.csv", "flutter_crossings.csv",
                                                 "flutter_modes.csv"};
  return names;
}

FlutterTables::FlutterTables(const std::string& dir)
    : flutter_(table_path(dir, "flutter.csv"), kFlutterColumns),
      crossings_(table_path(dir, "flutter_crossings.csv"), kCrossingColumns),
      modes_(table_path(dir, "flutter_modes.csv"), kFlutterModeColumns) {}

void FlutterTables::add(const std::string& parameter, double value, const FlutterOutcome& o) {
  flutter_.add(parameter)
      .add(value)
      .add(o.k_F)
      .add(o.nu_F)
      .add(o.V_F)
      .add(o.omega_F)
      .add(o.dominant_r)
      .add(o.status);
  flutter_.end_row();
  for (const Crossing& c : o.crossings) {
    crossings_.add(parameter)
        .add(value)
        .add(c.branch)
        .add(std::string(c.onset ? "onset" : "recovery"))
        .add(c.k)
        .add(c.nu_bar)
        .add(c.speed)
        .add(c.mu_bar)
        .add(c.dominant_r)
        .add(c.converged ? 1 : 0);
    crossings_.end_row();
  }
  if (o.has_mode)
    for (Eigen::Index s = 0; s < o.mode.blades.rows(); ++s) {
      modes_.add(parameter)
          .add(value)
          .add(static_cast<int>(s))
          .add(o.mode.blades(s, 0).real())
          .add(o.mode.blades(s, 0).imag())
          .add(o.mode.blades(s, 1).real())
          .add(o.mode.blades(s, 1).imag());
      modes_.end_row();
    }
}

void FlutterTables::close() {
  flutter_.close();
  crossings_.close();
  modes_.close();
}

void outcome_json(JsonWriter& j, const FlutterOutcome& o) {
  j.value("status", o.status).value("k_F", o.k_F).value("nu_F", o.nu_F).value("V_F", o.V_F);
  j.value("omega_F", o.omega_F).value("dominant_r", o.dominant_r);
  j.value("crossings", static_cast<long>(o.crossings.size())).value("eigen_solves", o.eigen_solves);
  if (o.has_mode)
    j.value("inverse_participation_ratio", inverse_participation_ratio(o.mode.blades));
  j.value("report", o.report);
}

void range_json(JsonWriter& j, const KRange& range) {
  j.value("k_min", range.k_min).value("k_max", range.k_max).value("k_points", range.k_points);
  j.value("spacing", range.logarithmic ? "logarithmic" : "linear");
}

void describe_flutter_tables(JsonWriter& j) {
  describe_table(
      j, "flutter.csv",
      "one row per flutter search ([flutter]: parameter none, value nan; [sweep]: one per value)",
      {{"parameter", "swept parameter or none"},
       {"value", "its value"},
       {"k_F", "omega b / V at flutter"},
       {"nu_F", "omega_F / omega0"},
       {"V_F", "V/(b omega0) = nu_F / k_F"},
       {"omega_F", "omega_F / omega0"},
       {"dominant_r", "of the flutter mode, -1 if none"},
       {"status",
        "flutter | stable-in-range | unstable-at-k-max | unstable-over-range | not-converged"}});
  describe_table(j, "flutter_crossings.csv",
                 "every crossing of mu_bar = 0 found (only the critical one is refined)",
                 {{"parameter", "as flutter.csv"},
                  {"value", "as flutter.csv"},
                  {"branch", "tracked branch"},
                  {"direction", "onset (unstable as k decreases) | recovery"},
                  {"k", "omega b / V"},
                  {"nu_bar", "omega/omega0"},
                  {"V", "nu_bar / k"},
                  {"mu_bar", "residual"},
                  {"dominant_r", "r"},
                  {"converged", "1 if refined to |mu_bar| <= 1e-10"}});
  describe_table(j, "flutter_modes.csv", "per-blade amplitudes of the critical flutter mode",
                 {{"parameter", "as flutter.csv"},
                  {"value", "as flutter.csv"},
                  {"blade", "s"},
                  {"h_re", "h/b"},
                  {"h_im", "h/b"},
                  {"alpha_re", "rad"},
                  {"alpha_im", "rad"}});
}

}  // namespace bladerow::cli
