#include "run_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "bladerow/fast/tuned_symbol.hpp"
#include "bladerow/solvers/aeroelastic_system.hpp"
#include "bladerow/solvers/complex_frequency.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/response_peak.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "bladerow/solvers/wake_excitation.hpp"
#include "csv_writer.hpp"
#include "flutter_engine.hpp"
#include "modes_solver.hpp"
#include "response_solver.hpp"

namespace bladerow::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string join_path(const std::string& dir, const std::string& file) {
  return dir + "/" + file;
}

std::string prefix(const RunSpec& run) {
  return run.name.empty() ? std::string() : run.name + ": ";
}

const std::vector<std::string> kEigenColumns = {"k",      "mode",   "gamma_re",  "gamma_im",
                                                "mu_bar", "nu_bar", "dominant_r"};
const std::vector<std::string> kShapeColumns = {"k",    "mode",     "blade",   "h_re",
                                                "h_im", "alpha_re", "alpha_im"};
const std::vector<std::string> kIbpaColumns = {"k", "mode", "r", "magnitude"};
const std::vector<std::string> kFlutterColumns = {"parameter", "value",   "k_F",        "nu_F",
                                                  "V_F",       "omega_F", "dominant_r", "status"};
const std::vector<std::string> kCrossingColumns = {"parameter",  "value",    "branch", "direction",
                                                   "k",          "nu_bar",   "V",      "mu_bar",
                                                   "dominant_r", "converged"};
const std::vector<std::string> kFlutterModeColumns = {"parameter", "value",    "blade",   "h_re",
                                                      "h_im",      "alpha_re", "alpha_im"};
const std::vector<std::string> kResponseColumns = {"R",    "k",    "omega_ratio", "blade",
                                                   "h_re", "h_im", "alpha_re",    "alpha_im"};
const std::vector<std::string> kPeakColumns = {"R",           "row",   "dof",
                                               "omega_ratio", "blade", "amplitude"};
const std::vector<std::string> kBladeColumns = {
    "blade", "mu", "r_alpha", "x_alpha", "a", "omega_h", "omega_alpha", "zeta_h", "zeta_alpha"};

void write_blades(const std::string& dir, const BladeRow& row) {
  CsvWriter csv(join_path(dir, "blades.csv"), kBladeColumns);
  for (int s = 0; s < row.size(); ++s) {
    const BladeProperties& b = row.blades[static_cast<std::size_t>(s)];
    csv.add(s)
        .add(b.mu)
        .add(b.r_alpha)
        .add(b.x_alpha)
        .add(b.a)
        .add(b.omega_h)
        .add(b.omega_alpha)
        .add(b.zeta_h)
        .add(b.zeta_alpha);
    csv.end_row();
  }
  csv.close();
}

void write_row_json(JsonWriter& j, const RunSpec& run, const BladeRow& row) {
  j.begin_object("row");
  j.value("blades", run.blades).value("dof", ToString(run.dof));
  j.value("gap_chord", run.geometry.gap_chord).value("stagger_deg", run.stagger_deg);
  j.value("omega0", reference_frequency(row));
  j.value("omega0_rule", run.omega0 ? "set by the case" : "mean of omega_alpha over the blades");
  j.value("tuned", is_tuned(row));
  j.begin_object("tuned_blade");
  const BladeProperties& b = run.blade;
  j.value("mu", b.mu).value("r_alpha", b.r_alpha).value("x_alpha", b.x_alpha).value("a", b.a);
  j.value("omega_h", b.omega_h).value("omega_alpha", b.omega_alpha);
  j.value("zeta_h", b.zeta_h).value("zeta_alpha", b.zeta_alpha);
  j.end_object();
  j.begin_array("mistuning");
  for (const Mistuning& m : run.mistuning) {
    j.begin_object();
    j.value("kind", ToString(m.spec.kind));
    if (m.spec.kind != MistuningKind::None) {
      if (!m.table.empty()) {
        j.begin_array("properties");
        for (const auto& [field, values] : m.table) j.value("", ToString(field));
        j.end_array();
        if (!m.file.empty()) j.value("file", m.file);
      } else {
        j.value("property", ToString(m.spec.field)).value("scale", ToString(m.spec.scale));
        j.value("level", m.spec.level);
        if (m.spec.kind == MistuningKind::RandomNormal)
          j.value("seed", static_cast<long>(m.spec.seed))
              .value("generator",
                     "splitmix64-seeded xoshiro256** + Box-Muller (structure/random_normal.hpp)");
        if (m.spec.kind == MistuningKind::RogueBlade) j.value("blade", m.spec.blade);
      }
    }
    j.end_object();
  }
  j.end_array();
  j.value("blade_table", "blades.csv");
  j.end_object();
}

// ---- modes and root locus ---------------------------------------------------------------------

void least_stable_json(JsonWriter& j, const ModesReport& r) {
  j.value("solver", r.path).value("solver_reason", r.reason).value("certified", r.certified);
  if (r.has_least_stable) {
    const LeastStableSummary& s = r.least_stable;
    j.begin_object("least_stable_eigen");
    j.value("method", ToString(s.method)).value("requested", s.requested).value("found", s.found);
    j.value("certified", s.certified);
    j.value("max_residual", s.max_residual).value("max_inner_residual", s.max_inner_residual);
    j.value("mu_bar_bound", s.mu_bar_bound).value("inclusion_radius", s.inclusion_radius);
    j.value("search_radius", s.search_radius);
    j.value("shifts", s.shifts).value("circulant_shifts", s.circulant_shifts);
    j.value("shift_re", s.shift.real()).value("shift_im", s.shift.imag());
    j.value("operator_solves", s.operator_solves).value("gmres_iterations", s.gmres_iterations);
    j.value("arnoldi_restarts", s.arnoldi_restarts);
    j.end_object();
  }
  if (r.has_secular) {
    const SecularEigenSummary& s = r.secular;
    j.begin_object("secular_eigen");
    j.value("converged", s.converged).value("complete", s.complete);
    j.value("roots", s.roots).value("persisting", s.persisting);
    j.value("mistuned_blades", s.mistuned_blades).value("iterations", s.iterations);
    j.value("trace_error", s.trace_error).value("max_residual", s.max_residual);
    j.end_object();
  }
}

void run_modes(const RunSpec& run, const BladeRow& row, FlutterEngine& engine,
               const std::string& dir, Progress& progress, JsonWriter& j, std::string& path_used) {
  CsvWriter eig(join_path(dir, "eigenvalues.csv"), kEigenColumns);
  CsvWriter shapes(join_path(dir, "mode_shapes.csv"), kShapeColumns);
  CsvWriter ibpa(join_path(dir, "mode_ibpa.csv"), kIbpaColumns);
  j.begin_object("modes");
  if (run.modes->count)
    j.value("count", *run.modes->count);
  else
    j.value("count", "all");
  std::string used;
  j.begin_array("least_stable");
  int i = 0;
  for (const double k : run.modes->k) {
    progress.stage(prefix(run) + "modes at k = " + format_double(k) + " (" + std::to_string(++i) +
                   "/" + std::to_string(run.modes->k.size()) + ")");
    ModesReport report;
    const EigenResult res = solve_modes(run, row, engine, k, report);
    used = report.path;
    path_used = report.path + " (" + report.reason + ")";
    for (std::size_t m = 0; m < res.modes.size(); ++m) {
      const Eigenmode& e = res.modes[m];
      const int mode = static_cast<int>(m);
      eig.add(k)
          .add(mode)
          .add(e.gamma.real())
          .add(e.gamma.imag())
          .add(e.frequency.mu_bar)
          .add(e.frequency.nu_bar)
          .add(e.dominant_r);
      eig.end_row();
      for (Eigen::Index s = 0; s < e.blades.rows(); ++s) {
        shapes.add(k)
            .add(mode)
            .add(static_cast<int>(s))
            .add(e.blades(s, 0).real())
            .add(e.blades(s, 0).imag())
            .add(e.blades(s, 1).real())
            .add(e.blades(s, 1).imag());
        shapes.end_row();
      }
      for (Eigen::Index r = 0; r < e.wave_content.size(); ++r) {
        ibpa.add(k).add(mode).add(static_cast<int>(r)).add(e.wave_content(r));
        ibpa.end_row();
      }
    }
    j.begin_object();
    j.value("k", k).value("modes", static_cast<long>(res.modes.size()));
    if (res.modes.empty()) {
      j.null("mu_bar").null("nu_bar").null("dominant_r").null("flutter");
      j.null("inverse_participation_ratio");
    } else {
      const Eigenmode& e = res.least_stable();
      j.value("mu_bar", e.frequency.mu_bar).value("nu_bar", e.frequency.nu_bar);
      j.value("dominant_r", e.dominant_r).value("flutter", res.flutter());
      j.value("inverse_participation_ratio", inverse_participation_ratio(e.blades));
    }
    least_stable_json(j, report);
    j.end_object();
    progress.advance();
  }
  j.end_array();
  j.value("solver", used);
  j.begin_array("tables")
      .value("", "eigenvalues.csv")
      .value("", "mode_shapes.csv")
      .value("", "mode_ibpa.csv")
      .end_array();
  j.end_object();
  eig.close();
  shapes.close();
  ibpa.close();
}

void run_rootlocus(const RunSpec& run, const BladeRow& row, FlutterEngine& engine,
                   const std::string& dir, Progress& progress, JsonWriter& j) {
  progress.stage(prefix(run) + "root locus");
  const KRange& range = run.rootlocus->range;
  const Locus locus = engine.root_locus(row, range);
  progress.advance(range.k_points);
  CsvWriter eig(join_path(dir, "eigenvalues.csv"), kEigenColumns);
  for (std::size_t i = 0; i < locus.k.size(); ++i)
    for (int b = 0; b < locus.branches; ++b) {
      const LocusPoint& p = locus.points[i][static_cast<std::size_t>(b)];
      eig.add(locus.k[i])
          .add(b)
          .add(p.gamma.real())
          .add(p.gamma.imag())
          .add(p.frequency.mu_bar)
          .add(p.frequency.nu_bar)
          .add(p.dominant_r);
      eig.end_row();
    }
  eig.close();
  j.begin_object("rootlocus");
  j.value("k_min", range.k_min).value("k_max", range.k_max).value("k_points", range.k_points);
  j.value("spacing", range.logarithmic ? "logarithmic" : "linear");
  j.value("k_values", static_cast<long>(locus.k.size())).value("branches", locus.branches);
  j.value("eigen_solves", locus.eigen_solves);
  j.value("mode_column", "branch index (tracked from k_max down, continuous in k)");
  j.value("solver", locus.path).value("blocks", locus.groups);
  j.value("tracking", FlutterEngine::backend_name());
  j.begin_array("tables").value("", "eigenvalues.csv").end_array();
  j.end_object();
}

// ---- flutter and sweeps ----------------------------------------------------------------------

struct FlutterTables {
  explicit FlutterTables(const std::string& dir)
      : flutter(join_path(dir, "flutter.csv"), kFlutterColumns),
        crossings(join_path(dir, "flutter_crossings.csv"), kCrossingColumns),
        modes(join_path(dir, "flutter_modes.csv"), kFlutterModeColumns) {}
  void add(const std::string& parameter, double value, const FlutterOutcome& o) {
    flutter.add(parameter)
        .add(value)
        .add(o.k_F)
        .add(o.nu_F)
        .add(o.V_F)
        .add(o.omega_F)
        .add(o.dominant_r)
        .add(o.status);
    flutter.end_row();
    for (const Crossing& c : o.crossings) {
      crossings.add(parameter)
          .add(value)
          .add(c.branch)
          .add(std::string(c.onset ? "onset" : "recovery"))
          .add(c.k)
          .add(c.nu_bar)
          .add(c.speed)
          .add(c.mu_bar)
          .add(c.dominant_r)
          .add(c.converged ? 1 : 0);
      crossings.end_row();
    }
    if (o.has_mode)
      for (Eigen::Index s = 0; s < o.mode.blades.rows(); ++s) {
        modes.add(parameter)
            .add(value)
            .add(static_cast<int>(s))
            .add(o.mode.blades(s, 0).real())
            .add(o.mode.blades(s, 0).imag())
            .add(o.mode.blades(s, 1).real())
            .add(o.mode.blades(s, 1).imag());
        modes.end_row();
      }
  }
  void close() {
    flutter.close();
    crossings.close();
    modes.close();
  }
  CsvWriter flutter, crossings, modes;
};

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

void run_flutter(const RunSpec& run, const BladeRow& row, FlutterEngine& engine,
                 const std::string& dir, Progress& progress, JsonWriter& j) {
  progress.stage(prefix(run) + "flutter search");
  const FlutterOutcome o = engine.flutter(row, run.flutter->range);
  progress.advance(1.5 * run.flutter->range.k_points);
  FlutterTables tables(dir);
  tables.add("none", kNaN, o);
  tables.close();
  j.begin_object("flutter");
  range_json(j, run.flutter->range);
  outcome_json(j, o);
  j.value("solver", o.path).value("blocks", o.groups);
  j.value("search", FlutterEngine::backend_name());
  j.begin_array("tables")
      .value("", "flutter.csv")
      .value("", "flutter_crossings.csv")
      .value("", "flutter_modes.csv")
      .end_array();
  j.end_object();
}

void run_sweep(const RunSpec& run, FlutterEngine& engine, const std::string& dir,
               Progress& progress, JsonWriter& j) {
  const SweepAnalysis& sweep = *run.sweep;
  const std::string name = ToString(sweep.parameter);
  FlutterTables tables(dir);
  j.begin_object("sweep");
  j.value("parameter", name);
  range_json(j, sweep.range);
  j.begin_array("points");
  std::string solver;
  for (std::size_t i = 0; i < sweep.values.size(); ++i) {
    const double v = sweep.values[i];
    progress.stage(prefix(run) + "sweep " + name + " = " + format_double(v) + " (" +
                   std::to_string(i + 1) + "/" + std::to_string(sweep.values.size()) + ")");
    const BladeRow row = sweep_row(run, sweep.parameter, v);
    const FlutterOutcome o = engine.flutter(row, sweep.range);
    solver = o.path;
    tables.add(name, v, o);
    j.begin_object();
    j.value("value", v);
    outcome_json(j, o);
    j.value("solver", solver);
    j.end_object();
    progress.advance(1.5 * sweep.range.k_points);
  }
  j.end_array();
  j.value("search", FlutterEngine::backend_name());
  j.begin_array("tables")
      .value("", "flutter.csv")
      .value("", "flutter_crossings.csv")
      .value("", "flutter_modes.csv")
      .end_array();
  j.end_object();
  tables.close();
}

// ---- forced response -------------------------------------------------------------------------

/// The uniform grid plus, with `refine`, points at nu_j + |mu_j| t around every eigenvalue j
/// whose resonance is in the range (t in 0, +-1/4, +-1/2, +-1, +-2, +-4: the undamped peaks are
/// only ~|mu_j| wide, 1e-4 of omega0 for Rotor 12, so a uniform grid alone misses them).
std::vector<double> response_grid(const ResponseAnalysis& a,
                                  const std::vector<ComplexFrequency>& modes) {
  std::vector<double> w;
  for (int i = 0; i < a.points; ++i)
    w.push_back(a.omega_min + (a.omega_max - a.omega_min) * i / (a.points - 1.0));
  w.back() = a.omega_max;
  if (a.refine) {
    static const double kOffsets[] = {0.0, -0.25, 0.25, -0.5, 0.5, -1.0, 1.0, -2.0, 2.0, -4.0, 4.0};
    for (const ComplexFrequency& f : modes) {
      const double width = std::max(std::abs(f.mu_bar), 1e-9 * f.nu_bar);
      for (const double t : kOffsets) {
        const double x = f.nu_bar + t * width;
        if (x > a.omega_min && x < a.omega_max) w.push_back(x);
      }
    }
  }
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

/// The uniform grid plus, for a row without computed resonances, 3 points inside each of the
/// two cells beside every local maximum of the uniform grid's curves (`peaks`: indices).
std::vector<double> local_maxima_grid(const std::vector<double>& uniform,
                                      const std::vector<std::size_t>& peaks) {
  std::vector<double> w = uniform;
  for (const std::size_t i : peaks)
    for (const double t : {0.25, 0.5, 0.75}) {
      if (i > 0) w.push_back(uniform[i - 1] + t * (uniform[i] - uniform[i - 1]));
      if (i + 1 < uniform.size()) w.push_back(uniform[i] + t * (uniform[i + 1] - uniform[i]));
    }
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

using ResponseFn = std::function<Eigen::MatrixXcd(double)>;

/// max_s |X_s,dof| at each frequency of a grid, and the blade that attains it.
struct Curve {
  std::vector<double> amplitude;
  std::vector<int> blade;
  void add(const Eigen::MatrixXcd& X, int col) {
    Eigen::Index s = 0;
    amplitude.push_back(X.col(col).cwiseAbs().maxCoeff(&s));
    blade.push_back(static_cast<int>(s));
  }
};

/// Local maxima (not below both neighbours; ends included) of either curve.
std::vector<std::size_t> local_maxima(const Curve& a, const Curve& b) {
  std::vector<std::size_t> out;
  for (const Curve* c : {&a, &b}) {
    const std::vector<double>& v = c->amplitude;
    for (std::size_t i = 0; i < v.size(); ++i)
      if ((i == 0 || v[i] >= v[i - 1]) && (i + 1 == v.size() || v[i] >= v[i + 1]) && v[i] > 0.0)
        out.push_back(i);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void write_response(CsvWriter& csv, int R, double k, double omega, const Eigen::MatrixXcd& X) {
  for (Eigen::Index s = 0; s < X.rows(); ++s) {
    csv.add(R)
        .add(k)
        .add(omega)
        .add(static_cast<int>(s))
        .add(X(s, 0).real())
        .add(X(s, 0).imag())
        .add(X(s, 1).real())
        .add(X(s, 1).imag());
    csv.end_row();
  }
}

/// Solves `grid` in chunks (progress between them) through `solve`, writes every row, and
/// returns the curves (h, alpha).
void sweep_and_write(
    CsvWriter& csv, int R, double k, const std::vector<double>& grid,
    const std::function<std::vector<ForcedResponse>(const std::vector<double>&)>& solve,
    std::size_t chunk, Progress& progress, double units_per_point, Curve& h, Curve& alpha) {
  h = Curve();
  alpha = Curve();
  for (std::size_t first = 0; first < grid.size(); first += chunk) {
    const std::vector<double> part(
        grid.begin() + static_cast<std::ptrdiff_t>(first),
        grid.begin() + static_cast<std::ptrdiff_t>(std::min(grid.size(), first + chunk)));
    const std::vector<ForcedResponse> res = solve(part);
    for (std::size_t i = 0; i < part.size(); ++i) {
      write_response(csv, R, k, part[i], res[i].blades);
      h.add(res[i].blades, 0);
      alpha.add(res[i].blades, 1);
    }
    progress.advance(units_per_point * static_cast<double>(part.size()));
  }
}

/// The peak of max_s |X_s,dof| near the best grid point, refined by golden section
/// (solvers/response_peak.hpp) inside the grid cell on either side of it, to `tolerance` in
/// omega/omega0.
ResponsePeak refine_peak(const ResponseFn& response, const std::vector<double>& grid,
                         const Curve& curve, ResponseDof dof, double tolerance) {
  const auto best = static_cast<std::size_t>(
      std::max_element(curve.amplitude.begin(), curve.amplitude.end()) - curve.amplitude.begin());
  const double lo = grid[best == 0 ? 0 : best - 1];
  const double hi = grid[std::min(best + 1, grid.size() - 1)];
  ResponsePeak grid_peak;
  grid_peak.omega_ratio = grid[best];
  grid_peak.amplitude = curve.amplitude[best];
  grid_peak.blade = curve.blade[best];
  if (!(hi > lo)) return grid_peak;
  PeakSearchOptions o;
  o.dof = dof;
  o.grid_points = 9;
  o.refined_candidates = 3;
  o.tolerance = tolerance * hi;
  const ResponsePeak p = find_response_peak(response, lo, hi, o);
  return p.amplitude >= grid_peak.amplitude ? p : grid_peak;
}

// Golden-section tolerance of the peak search (relative to omega): 1e-13 for rows of N d <= 512
// (undamped peaks are ~|mu_j| wide), 1e-9 for larger rows without computed resonances (their
// peak searches cost a large-row solve each; (1e-9 / 1e-5)^2 = 1e-8 relative error in the
// amplitude of a peak 1e-5 wide).
constexpr double kPeakToleranceResonances = 1e-13;
constexpr double kPeakToleranceLarge = 1e-9;
// Evaluations of one refine_peak (9 grid points, 3 golden sections), for the cost model and
// the progress estimate.
constexpr double kPeakSolvesResonances = 50.0;
constexpr double kPeakSolvesLarge = 85.0;

int peak_dofs(DofModel dof) {
  return dof == DofModel::Coupled ? 2 : 1;
}

std::vector<double> uniform_grid(const ResponseAnalysis& a) {
  ResponseAnalysis u = a;
  u.refine = false;
  return response_grid(u, {});
}

/// results.json's account of the path: {"path", "reason", ...} (see docs/app.md).
void response_report_json(JsonWriter& j, const ResponseSolver& solver) {
  const ResponseReport& r = solver.report();
  j.value("solver", r.path).value("solver_reason", r.reason);
  j.value("mistuned_blades", r.mistuned).value("solves", r.solves);
  j.value("resonances", solver.resonance_source());
  if (r.path == "krylov") {
    j.begin_object("krylov");
    j.value("max_gmres_iterations", r.max_gmres_iterations);
    j.value("max_relative_residual", r.max_gmres_residual);
    j.value("not_converged", r.gmres_not_converged);
    j.end_object();
  }
  if (r.path == "truncated") {
    j.begin_object("truncated");
    j.value("approximation", true).value("max_relative_residual", r.max_truncated_residual);
    j.end_object();
  }
}

void run_response(const RunSpec& run, const BladeRow& row, FlutterEngine& engine,
                  const std::string& dir, Progress& progress, JsonWriter& j,
                  std::string& path_used) {
  const ResponseAnalysis& a = *run.response;
  progress.stage(prefix(run) + "response: aerodynamic coefficients at k = " + format_double(a.k) +
                 " (" + std::to_string(run.blades) + " phase angles)");
  const AeroTable& table = engine.table(a.k);
  const BladeRow tuned = build_tuned_row(run);
  progress.stage(prefix(run) + "response: solver at k = " + format_double(a.k));
  ResponseSolver solver(row, table, run);
  const TunedSymbol tuned_symbol(tuned, table);
  const std::vector<TunedMode> tuned_modes = tuned_symbol.eigen();

  const bool resonances = solver.has_resonances();
  const std::vector<double> first_grid =
      resonances ? response_grid(a, solver.resonances()) : uniform_grid(a);
  const bool fine_peaks =
      resonances ||
      static_cast<long long>(run.blades) * dofs_per_blade(run.dof) <= kAllResonancesMaxUnknowns;
  const double peak_solves =
      (fine_peaks ? kPeakSolvesResonances : kPeakSolvesLarge) * peak_dofs(run.dof);
  const double orders = static_cast<double>(a.engine_orders.size());
  solver.prepare(static_cast<long>(
      orders * (first_grid.size() * (resonances || !a.refine ? 1 : 3) + peak_solves)));
  path_used = solver.report().path + " (" + solver.report().reason + ")";
  const std::size_t chunk = std::max<std::size_t>(
      2 * static_cast<std::size_t>(run.solver_spec.threads), (first_grid.size() + 24) / 25);

  CsvWriter csv(join_path(dir, "response.csv"), kResponseColumns);
  CsvWriter tuned_csv(join_path(dir, "response_tuned.csv"), kResponseColumns);
  CsvWriter peaks(join_path(dir, "response_peaks.csv"), kPeakColumns);
  j.begin_object("response");
  j.value("k", a.k).value("omega_min", a.omega_min).value("omega_max", a.omega_max);
  j.value("uniform_points", a.points)
      .value("refine", a.refine)
      .value("wake_amplitude", a.wake_amplitude);
  j.value("refinement", !a.refine    ? "none"
                        : resonances ? "around every resonance"
                                     : "around the local maxima of the uniform grid");
  j.value("tuned_solver", "tuned");
  j.begin_array("engine_orders");
  for (const int R : a.engine_orders) {
    WakeExcitation wake;
    wake.engine_order = R;
    wake.amplitude = a.wake_amplitude;
    const ResponseFn mistuned_fn = [&](double w) -> Eigen::MatrixXcd {
      Eigen::MatrixXcd X = solver.response(wake, w).blades;
      progress.advance(1.0);
      return X;
    };
    const ResponseFn tuned_fn = [&](double w) -> Eigen::MatrixXcd {
      return tuned_symbol.response(wake, w).blades;
    };
    const auto mistuned_sweep = [&](const std::vector<double>& w) { return solver.sweep(wake, w); };
    const auto tuned_sweep = [&](const std::vector<double>& w) {
      std::vector<ForcedResponse> out;
      for (const double x : w) out.push_back(tuned_symbol.response(wake, x));
      return out;
    };
    std::vector<ComplexFrequency> wave_R;  // the tuned row responds in wave R only
    for (const TunedMode& m : tuned_modes)
      if (m.r == R) wave_R.push_back(m.frequency);
    std::vector<double> grid = first_grid;
    Curve h, al, th, ta;
    if (!resonances && a.refine) {
      // Two passes: the uniform grid's curves locate the peaks, the refined grid is written.
      progress.stage(prefix(run) + "response R = " + std::to_string(R) + ": uniform grid (" +
                     std::to_string(grid.size()) + " frequencies)");
      for (std::size_t first = 0; first < grid.size(); first += chunk) {
        const std::vector<double> part(
            grid.begin() + static_cast<std::ptrdiff_t>(first),
            grid.begin() + static_cast<std::ptrdiff_t>(std::min(grid.size(), first + chunk)));
        for (const ForcedResponse& f : solver.sweep(wake, part)) {
          h.add(f.blades, 0);
          al.add(f.blades, 1);
        }
        progress.advance(static_cast<double>(part.size()));
      }
      grid = local_maxima_grid(grid, local_maxima(h, al));
    }
    const std::vector<double> tuned_grid = response_grid(a, wave_R);
    progress.stage(prefix(run) + "response R = " + std::to_string(R) + " (" +
                   std::to_string(grid.size()) + " frequencies)");
    sweep_and_write(csv, R, a.k, grid, mistuned_sweep, chunk, progress, 1.0, h, al);
    sweep_and_write(tuned_csv, R, a.k, tuned_grid, tuned_sweep, tuned_grid.size(), progress, 0.05,
                    th, ta);

    j.begin_object();
    j.value("R", R).value("frequencies", static_cast<long>(grid.size()));
    j.value("tuned_frequencies", static_cast<long>(tuned_grid.size()));
    j.begin_array("peaks");
    progress.stage(prefix(run) + "response R = " + std::to_string(R) + ": peaks");
    const double tolerance = fine_peaks ? kPeakToleranceResonances : kPeakToleranceLarge;
    const auto peak = [&](const char* which, const char* dof_name, ResponseDof dof,
                          const ResponseFn& fn, const std::vector<double>& g, const Curve& curve) {
      const ResponsePeak p = refine_peak(fn, g, curve, dof, tolerance);
      peaks.add(R)
          .add(std::string(which))
          .add(std::string(dof_name))
          .add(p.omega_ratio)
          .add(p.blade)
          .add(p.amplitude);
      peaks.end_row();
      j.begin_object()
          .value("row", which)
          .value("dof", dof_name)
          .value("omega_ratio", p.omega_ratio);
      j.value("blade", p.blade).value("amplitude", p.amplitude).end_object();
      return p.amplitude;
    };
    double ratio = kNaN;
    if (run.dof != DofModel::BendingOnly) {
      const double m = peak("mistuned", "torsion", ResponseDof::Torsion, mistuned_fn, grid, al);
      const double t = peak("tuned", "torsion", ResponseDof::Torsion, tuned_fn, tuned_grid, ta);
      ratio = m / t;
    }
    if (run.dof != DofModel::TorsionOnly) {
      const double m = peak("mistuned", "bending", ResponseDof::Bending, mistuned_fn, grid, h);
      const double t = peak("tuned", "bending", ResponseDof::Bending, tuned_fn, tuned_grid, th);
      if (run.dof == DofModel::BendingOnly) ratio = m / t;
    }
    j.end_array();
    j.value("peak_ratio_mistuned_over_tuned", ratio);
    j.end_object();
  }
  j.end_array();
  response_report_json(j, solver);
  j.begin_array("tables")
      .value("", "response.csv")
      .value("", "response_tuned.csv")
      .value("", "response_peaks.csv")
      .end_array();
  j.end_object();
  csv.close();
  tuned_csv.close();
  peaks.close();
}

double response_units(const RunSpec& run) {
  const ResponseAnalysis& a = *run.response;
  const double n = static_cast<double>(run.blades) * dofs_per_blade(run.dof);
  const bool resonances = n <= kAllResonancesMaxUnknowns || run.solver_spec.dense_formulation() ||
                          run.solver_spec.forced == SolverChoice::Schur ||
                          run.solver_spec.forced == SolverChoice::Dense;
  const double grid = !a.refine    ? a.points
                      : resonances ? a.points + 11.0 * n * 0.5
                                   : 4.0 * a.points;
  const double peaks = (resonances ? kPeakSolvesResonances : kPeakSolvesLarge) * peak_dofs(run.dof);
  return static_cast<double>(a.engine_orders.size()) * (1.05 * grid + peaks);
}

}  // namespace

double estimate_units(const Case& c) {
  double units = 0.0;
  for (const RunSpec& run : c.runs) {
    if (run.modes) units += static_cast<double>(run.modes->k.size());
    if (run.rootlocus) units += run.rootlocus->range.k_points;
    if (run.flutter) units += 1.5 * run.flutter->range.k_points;
    if (run.sweep)
      units += 1.5 * run.sweep->range.k_points * static_cast<double>(run.sweep->values.size());
    if (run.response) units += response_units(run);
  }
  return units;
}

void run_one(const Case& c, const RunSpec& run, const std::string& dir, Progress& progress,
             JsonWriter& j) {
  (void)c;
  const auto t0 = Clock::now();
  const BladeRow row = build_row(run);
  FlutterEngine engine(run.geometry, run.blades, run.blade.a, run.aero, run.solver);
  write_blades(dir, row);

  j.begin_object();
  j.value("name", run.name)
      .value("label", run.label)
      .value("dir", run.name.empty() ? "." : run.name);
  write_row_json(j, run, row);
  j.begin_object("analyses");
  std::string modes_path, response_path;
  if (run.modes) run_modes(run, row, engine, dir, progress, j, modes_path);
  if (run.rootlocus) run_rootlocus(run, row, engine, dir, progress, j);
  if (run.flutter) run_flutter(run, row, engine, dir, progress, j);
  if (run.sweep) run_sweep(run, engine, dir, progress, j);
  if (run.response) run_response(run, row, engine, dir, progress, j, response_path);
  j.end_object();
  // What ran (known once the analyses have chosen their paths).
  j.begin_object("solver");
  j.value("method", ToString(run.solver));
  j.value("requested", run.solver_spec.method);
  j.value("eigen", FlutterEngine::eigen_solver_name(run.solver, row));
  j.value("flutter_backend", FlutterEngine::backend_name());
  if (run.modes) j.value("modes", modes_path);
  if (run.response) j.value("response", response_path);
  j.value("threads", run.solver_spec.threads);
  j.value("memory_limit_gib", run.solver_spec.memory_limit_gib);
  j.end_object();
  j.begin_object("aero");
  j.value("theory", "Whitehead (1960) incompressible flat-plate cascade (aero/whitehead.hpp)");
  j.value("terms", run.aero.terms).value("reference_axis", run.blade.a);
  j.value("tables_computed", engine.aero_evaluations()).value("seconds", engine.aero_seconds());
  j.value("k_interpolation",
          "root loci, flutter searches and sweeps: Chebyshev interpolant in ln k per k range, "
          "relative error <= 1e-10 (aero/aero_interpolant.hpp); [modes] and [response]: direct");
  j.end_object();
  j.value("seconds", seconds_since(t0));
  j.end_object();
}

void describe_conventions(JsonWriter& j) {
  j.begin_object("conventions");
  j.value("lengths", "semichords b (chord c = 2b)");
  j.value("k", "reduced frequency omega b / V");
  j.value("h", "bending h/b, positive down");
  j.value("alpha", "torsion about the elastic axis [rad], positive nose up");
  j.value("a", "elastic axis, semichords aft of mid-chord");
  j.value("mu", "mass ratio m / (pi rho b^2) (Kaza & Kielb eq. 11)");
  j.value(
      "stagger_deg",
      "angle between chord and axial direction (Rotor 12's 34.4 deg to the cascade line is 55.6)");
  j.value(
      "beta_r",
      "interblade phase angle 2 pi r / N; blade s+1 leads blade s; time dependence e^{i omega t}");
  j.value("gamma", "eigenvalue (omega0/omega)^2 of P (eq. 10-11)");
  j.value("mu_bar_nu_bar",
          "i omega/omega0 = i/sqrt(gamma) = mu_bar + i nu_bar, principal root, nu_bar >= 0 (eq. "
          "12); flutter when mu_bar > 0");
  j.value("omega0", "reference frequency: mean of the blades' omega_alpha unless the case sets it");
  j.value("V_F", "flutter speed V/(b omega0) = nu_bar_F / k_F (eq. 13)");
  j.value("mode_shapes",
          "blade amplitudes X_s (eq. 3) scaled so the largest |entry| over all blades and DOFs is "
          "1 and the first such entry is real positive");
  j.value("mode_ibpa",
          "|Y_r| = sqrt(|h_r/b|^2 + |alpha_r|^2) of the same mode, Y = E^{-1} X (eq. 3-4)");
  j.value("response",
          "blade amplitudes (h/b, alpha) per unit w/V times wake_amplitude, wake in engine order R "
          "(eq. 14-15), k fixed while omega/omega0 sweeps (k-method)");
  j.value("numbers",
          "shortest text that reads back to the same double; nan where a value does not exist");
  j.end_object();
}

void describe_tables(JsonWriter& j) {
  j.begin_object("tables");
  const auto table = [&](const char* name, const char* what,
                         std::vector<std::pair<const char*, const char*>> columns) {
    j.begin_object(name);
    j.value("description", what);
    j.begin_object("columns");
    for (const auto& [c, m] : columns) j.value(c, m);
    j.end_object();
    j.end_object();
  };
  table("blades.csv", "the blades of the row as run (tuned blade, then every mistuning)",
        {{"blade", "s = 0 .. N-1"},
         {"mu", "m/(pi rho b^2)"},
         {"r_alpha", "b"},
         {"x_alpha", "b, c.g. aft of axis"},
         {"a", "b aft of mid-chord"},
         {"omega_h", "case units"},
         {"omega_alpha", "case units"},
         {"zeta_h", "damping ratio"},
         {"zeta_alpha", "damping ratio"}});
  table("eigenvalues.csv",
        "every eigenvalue at every k ([modes]: mode = rank, least stable first; [rootlocus]: mode "
        "= tracked branch)",
        {{"k", "omega b / V"},
         {"mode", "index"},
         {"gamma_re", "(omega0/omega)^2"},
         {"gamma_im", "(omega0/omega)^2"},
         {"mu_bar", "growth rate / omega0, flutter when > 0"},
         {"nu_bar", "frequency / omega0"},
         {"dominant_r", "argmax_r |Y_r|, beta = 360 r / N deg"}});
  table("mode_shapes.csv", "per-blade complex amplitudes of every mode ([modes])",
        {{"k", "omega b / V"},
         {"mode", "as eigenvalues.csv"},
         {"blade", "s"},
         {"h_re", "h/b"},
         {"h_im", "h/b"},
         {"alpha_re", "rad"},
         {"alpha_im", "rad"}});
  table("mode_ibpa.csv", "interblade-phase-angle content of every mode ([modes])",
        {{"k", "omega b / V"},
         {"mode", "as eigenvalues.csv"},
         {"r", "wave, beta_r = 360 r / N deg"},
         {"magnitude", "|Y_r|"}});
  table("flutter.csv",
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
  table("flutter_crossings.csv",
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
  table("flutter_modes.csv", "per-blade amplitudes of the critical flutter mode",
        {{"parameter", "as flutter.csv"},
         {"value", "as flutter.csv"},
         {"blade", "s"},
         {"h_re", "h/b"},
         {"h_im", "h/b"},
         {"alpha_re", "rad"},
         {"alpha_im", "rad"}});
  table("response.csv", "forced response of the case's row, every blade at every frequency",
        {{"R", "engine order"},
         {"k", "omega b / V"},
         {"omega_ratio", "omega/omega0"},
         {"blade", "s"},
         {"h_re", "h/b per unit w/V"},
         {"h_im", "h/b per unit w/V"},
         {"alpha_re", "rad per unit w/V"},
         {"alpha_im", "rad per unit w/V"}});
  table("response_tuned.csv",
        "the same for the tuned row (no mistuning), on its own frequency grid",
        {{"R", "engine order"},
         {"k", "omega b / V"},
         {"omega_ratio", "omega/omega0"},
         {"blade", "s"},
         {"h_re", "h/b per unit w/V"},
         {"h_im", "h/b per unit w/V"},
         {"alpha_re", "rad per unit w/V"},
         {"alpha_im", "rad per unit w/V"}});
  table("response_peaks.csv",
        "largest blade amplitude over the frequency range, refined by golden section",
        {{"R", "engine order"},
         {"row", "mistuned | tuned"},
         {"dof", "torsion | bending"},
         {"omega_ratio", "omega/omega0 of the peak"},
         {"blade", "the blade that attains it"},
         {"amplitude", "|alpha| or |h/b| per unit w/V"}});
  j.end_object();
}

}  // namespace bladerow::cli
