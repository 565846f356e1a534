// The tables of a flutter search (flutter_tables.hpp).
#include "flutter_tables.hpp"

#include <optional>
#include <sstream>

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

/// The flutter point of a search: the critical crossing when the status is flutter or
/// not-converged (k_F, nu_F, V_F, omega_F, dominant r, mode), else absent (empty cells, JSON
/// null) / -1 / none.
struct FlutterPoint {
  std::optional<double> k_F, nu_F, V_F, omega_F;
  int dominant_r = -1;
  const Eigenmode* mode = nullptr;
};

FlutterPoint flutter_point(const FlutterSummary& s) {
  FlutterPoint p;
  const bool point = s.status == FlutterStatus::Flutter || s.status == FlutterStatus::NotConverged;
  if (!point || s.critical() == nullptr) return p;
  const FlutterCrossing& c = *s.critical();
  p.k_F = c.k;
  p.nu_F = c.nu_bar;
  p.V_F = c.speed;
  p.omega_F = c.omega_ratio();
  p.dominant_r = c.dominant_phases.empty() ? c.mode.dominant_r : c.dominant_phases.front().r;
  p.mode = &c.mode;
  return p;
}

/// One line for results.json's "report".
std::string report_line(const FlutterSummary& s, const FlutterPoint& p, const KRange& range) {
  std::ostringstream out;
  out.precision(8);
  const std::string status = table_status(s.status);
  if (s.status == FlutterStatus::Flutter || s.status == FlutterStatus::NotConverged) {
    out << status << ": k_F = " << p.k_F.value_or(kNaN)
        << ", V_F/(b omega0) = " << p.V_F.value_or(kNaN)
        << ", omega_F/omega0 = " << p.omega_F.value_or(kNaN) << ", dominant r = " << p.dominant_r;
  } else if (s.status == FlutterStatus::StableOverRange) {
    out << "stable over k in [" << range.k_min << ", " << range.k_max << "]";
  } else {
    out << status << " (k in [" << range.k_min << ", " << range.k_max << "])";
  }
  return out.str();
}

}  // namespace

std::string table_status(FlutterStatus status) {
  return status == FlutterStatus::StableOverRange ? "stable-in-range" : ToString(status);
}

const std::vector<std::string>& flutter_table_names() {
  static const std::vector<std::string> names = {"flutter.csv", "flutter_crossings.csv",
                                                 "flutter_modes.csv"};
  return names;
}

FlutterTables::FlutterTables(const std::string& dir)
    : flutter_(table_path(dir, "flutter.csv"), kFlutterColumns),
      crossings_(table_path(dir, "flutter_crossings.csv"), kCrossingColumns),
      modes_(table_path(dir, "flutter_modes.csv"), kFlutterModeColumns) {}

void FlutterTables::add(const std::string& parameter, std::optional<double> value,
                        const FlutterSummary& s) {
  const FlutterPoint p = flutter_point(s);
  flutter_.add(parameter)
      .add(value)
      .add(p.k_F)
      .add(p.nu_F)
      .add(p.V_F)
      .add(p.omega_F)
      .add(p.dominant_r)
      .add(table_status(s.status));
  flutter_.end_row();
  for (const FlutterCrossing& c : s.crossings) {
    crossings_.add(parameter)
        .add(value)
        .add(c.branch)
        .add(ToString(c.direction))
        .add(c.k)
        .add(c.nu_bar)
        .add(c.speed)
        .add(c.mu_bar)
        .add(c.mode.dominant_r)
        .add(c.converged ? 1 : 0);
    crossings_.end_row();
  }
  if (p.mode != nullptr)
    for (Eigen::Index b = 0; b < p.mode->blades.rows(); ++b) {
      modes_.add(parameter)
          .add(value)
          .add(static_cast<int>(b))
          .add(p.mode->blades(b, 0).real())
          .add(p.mode->blades(b, 0).imag())
          .add(p.mode->blades(b, 1).real())
          .add(p.mode->blades(b, 1).imag());
      modes_.end_row();
    }
}

void FlutterTables::close() {
  flutter_.close();
  crossings_.close();
  modes_.close();
}

void outcome_json(JsonWriter& j, const FlutterSummary& s, const KRange& range) {
  const FlutterPoint p = flutter_point(s);
  // JSON null for an absent value (JsonWriter writes a non-finite double as null).
  j.value("status", table_status(s.status)).value("k_F", p.k_F);
  j.value("nu_F", p.nu_F).value("V_F", p.V_F);
  j.value("omega_F", p.omega_F).value("dominant_r", p.dominant_r);
  j.value("crossings", static_cast<long>(s.crossings.size())).value("eigen_solves", s.eigen_solves);
  if (p.mode != nullptr)
    j.value("inverse_participation_ratio", inverse_participation_ratio(p.mode->blades));
  j.value("report", report_line(s, p, range));
}

void range_json(JsonWriter& j, const KRange& range) {
  j.value("k_min", range.k_min).value("k_max", range.k_max).value("k_points", range.k_points);
  j.value("spacing", range.logarithmic ? "logarithmic" : "linear");
}

void describe_flutter_tables(JsonWriter& j) {
  describe_table(
      j, "flutter.csv",
      "one row per flutter search ([flutter]: parameter none, value empty; [sweep]: one per "
      "value); an empty cell: no such value",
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
