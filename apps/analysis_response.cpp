// [response]: wake forced response in each engine order at one k (k-method: k fixed, omega /
// omega0 swept), of the case's row on the path response_solver.hpp chooses and of the tuned row
// (its per-r symbol), with the peak of each refined by golden section (response_grid.hpp).
//   response.csv, response_tuned.csv  R,k,omega_ratio,blade,h_re,h_im,alpha_re,alpha_im
//   response_peaks.csv  R,row,dof,omega_ratio,blade,amplitude
#include <algorithm>

#include "analysis_registry.hpp"
#include "bladerow/fast/tuned_symbol.hpp"
#include "bladerow/solvers/wake_excitation.hpp"
#include "bladerow/structure/admissible_structure.hpp"
#include "case_schema.hpp"
#include "response_grid.hpp"
#include "response_solver.hpp"

namespace bladerow::cli {
namespace {

constexpr int kMaxResponsePoints = 1000000;

const std::vector<std::string> kResponseColumns = {"R",    "k",    "omega_ratio", "blade",
                                                   "h_re", "h_im", "alpha_re",    "alpha_im"};
const std::vector<std::string> kPeakColumns = {"R",           "row",   "dof",
                                               "omega_ratio", "blade", "amplitude"};

void read_engine_orders(Reader& r, const Scope& s, const RunSpec& run, ResponseAnalysis& a,
                        bool& ok) {
  if (run.blades < 2) return;  // reported with [row]
  const auto orders = r.integer_list(s, "engine_orders", true, 0, run.blades - 1);
  if (!orders) {
    ok = false;
    return;
  }
  const std::vector<long long> unique = [&] {
    std::vector<long long> u = *orders;
    std::sort(u.begin(), u.end());
    u.erase(std::unique(u.begin(), u.end()), u.end());
    return u;
  }();
  if (unique.size() != orders->size()) {
    r.error(s.find("engine_orders"), s.field("engine_orders"), "lists an engine order twice");
    ok = false;
  }
  for (const long long o : *orders) a.engine_orders.push_back(static_cast<int>(o));
}

void read(Reader& r, const Scope& s, RunSpec& run, bool& ok) {
  r.check_keys(
      s, {"k", "engine_orders", "omega_min", "omega_max", "points", "refine", "wake_amplitude"});
  ResponseAnalysis a;
  if (const auto v = r.real(s, "k", true, rule::positive, "must be > 0"))
    a.k = *v;
  else
    ok = false;
  read_engine_orders(r, s, run, a, ok);
  // The library's domain (structure/admissible_structure.hpp).
  const auto forcing = [](double v) { return check_forcing_frequency_domain(v).ok; };
  const std::string forcing_rule =
      "must be in [" + message_number(StructureDomain::forcing_ratio_min) + ", " +
      message_number(StructureDomain::forcing_ratio_max) + "] (omega/omega0)";
  if (const auto v = r.real(s, "omega_min", true, forcing, forcing_rule))
    a.omega_min = *v;
  else
    ok = false;
  if (const auto v = r.real(s, "omega_max", true, forcing, forcing_rule))
    a.omega_max = *v;
  else
    ok = false;
  if (a.omega_min > 0 && a.omega_max > 0 && !(a.omega_max > a.omega_min)) {
    r.error(s.find("omega_max"), s.field("omega_max"),
            "must be > omega_min (" + message_number(a.omega_min) + "), got " +
                message_number(a.omega_max));
    ok = false;
  }
  if (s.find("points")) {
    if (const auto n = r.integer(s, "points", false, 2, kMaxResponsePoints))
      a.points = static_cast<int>(*n);
    else
      ok = false;
  }
  if (const auto b = r.boolean(s, "refine"))
    a.refine = *b;
  else if (s.find("refine"))
    ok = false;
  if (s.find("wake_amplitude")) {
    if (const auto v = r.real(
            s, "wake_amplitude", false, [](double v) { return check_wake_amplitude_domain(v).ok; },
            "must be in [" + message_number(StructureDomain::wake_amplitude_min) + ", " +
                message_number(StructureDomain::wake_amplitude_max) + "]"))
      a.wake_amplitude = *v;
    else
      ok = false;
  }
  run.response = a;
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

/// Everything one engine order needs: the two rows' solvers, the grid, the tables.
struct OrderSweep {
  const RunSpec& run;
  const ResponseAnalysis& a;
  ResponseSolver& solver;
  const TunedSymbol& tuned_symbol;
  const std::vector<TunedMode>& tuned_modes;
  const std::vector<double>& first_grid;
  bool resonances = false;  ///< the mistuned row's resonances are known (refine around them)
  bool fine_peaks = false;  ///< the small-row peak tolerance
  std::size_t chunk = 1;    ///< frequencies per progress step
  Progress& progress;
  CsvWriter& csv;
  CsvWriter& tuned_csv;
  CsvWriter& peaks;
  JsonWriter& j;

  /// Engine order R: both sweeps, both rows' peaks, its results.json entry.
  void order(int R);

 private:
  /// The refined peak of one row and DOF: a row of response_peaks.csv and of results.json.
  double peak(int R, const char* which, const char* dof_name, ResponseDof dof, const ResponseFn& fn,
              const std::vector<double>& grid, const Curve& curve);
};

void OrderSweep::order(int R) {
  const std::string stage = stage_prefix(run) + "response R = " + std::to_string(R);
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
    progress.stage(stage + ": uniform grid (" + std::to_string(grid.size()) + " frequencies)");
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
  progress.stage(stage + " (" + std::to_string(grid.size()) + " frequencies)");
  sweep_and_write(csv, R, a.k, grid, mistuned_sweep, chunk, progress, 1.0, h, al);
  sweep_and_write(tuned_csv, R, a.k, tuned_grid, tuned_sweep, tuned_grid.size(), progress, 0.05, th,
                  ta);

  j.begin_object();
  j.value("R", R).value("frequencies", static_cast<long>(grid.size()));
  j.value("tuned_frequencies", static_cast<long>(tuned_grid.size()));
  j.begin_array("peaks");
  progress.stage(stage + ": peaks");
  double ratio = kNaN;
  if (run.dof != DofModel::BendingOnly) {
    const double m = peak(R, "mistuned", "torsion", ResponseDof::Torsion, mistuned_fn, grid, al);
    const double t = peak(R, "tuned", "torsion", ResponseDof::Torsion, tuned_fn, tuned_grid, ta);
    ratio = m / t;
  }
  if (run.dof != DofModel::TorsionOnly) {
    const double m = peak(R, "mistuned", "bending", ResponseDof::Bending, mistuned_fn, grid, h);
    const double t = peak(R, "tuned", "bending", ResponseDof::Bending, tuned_fn, tuned_grid, th);
    if (run.dof == DofModel::BendingOnly) ratio = m / t;
  }
  j.end_array();
  j.value("peak_ratio_mistuned_over_tuned", ratio);
  j.end_object();
}

double OrderSweep::peak(int R, const char* which, const char* dof_name, ResponseDof dof,
                        const ResponseFn& fn, const std::vector<double>& grid, const Curve& curve) {
  const double tolerance = fine_peaks ? kPeakToleranceResonances : kPeakToleranceLarge;
  const ResponsePeak p = refine_peak(fn, grid, curve, dof, tolerance);
  peaks.add(R)
      .add(std::string(which))
      .add(std::string(dof_name))
      .add(p.omega_ratio)
      .add(p.blade)
      .add(p.amplitude);
  peaks.end_row();
  j.begin_object().value("row", which).value("dof", dof_name).value("omega_ratio", p.omega_ratio);
  j.value("blade", p.blade).value("amplitude", p.amplitude).end_object();
  return p.amplitude;
}

void analysis_json(JsonWriter& j, const ResponseAnalysis& a, bool resonances) {
  j.value("k", a.k).value("omega_min", a.omega_min).value("omega_max", a.omega_max);
  j.value("uniform_points", a.points)
      .value("refine", a.refine)
      .value("wake_amplitude", a.wake_amplitude);
  j.value("refinement", !a.refine    ? "none"
                        : resonances ? "around every resonance"
                                     : "around the local maxima of the uniform grid");
  j.value("tuned_solver", "tuned");
}

std::string run(const AnalysisContext& ctx, JsonWriter& j) {
  const RunSpec& run = ctx.run;
  const ResponseAnalysis& a = *run.response;
  ctx.progress.stage(stage_prefix(run) + "response: aerodynamic coefficients at k = " +
                     format_double(a.k) + " (" + std::to_string(run.blades) + " phase angles)");
  const AeroTable& table = ctx.engine.table(a.k);
  const BladeRow tuned = build_tuned_row(run);
  ctx.progress.stage(stage_prefix(run) + "response: solver at k = " + format_double(a.k));
  ResponseSolver solver(ctx.row, table, run);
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
  const std::string path_used = solver.report().path + " (" + solver.report().reason + ")";
  const std::size_t chunk = std::max<std::size_t>(
      2 * static_cast<std::size_t>(run.solver_spec.threads), (first_grid.size() + 24) / 25);

  CsvWriter csv(table_path(ctx.dir, "response.csv"), kResponseColumns);
  CsvWriter tuned_csv(table_path(ctx.dir, "response_tuned.csv"), kResponseColumns);
  CsvWriter peaks(table_path(ctx.dir, "response_peaks.csv"), kPeakColumns);
  j.begin_object("response");
  analysis_json(j, a, resonances);
  j.begin_array("engine_orders");
  OrderSweep sweep{run,        a,          solver, tuned_symbol, tuned_modes, first_grid,
                   resonances, fine_peaks, chunk,  ctx.progress, csv,         tuned_csv,
                   peaks,      j};
  for (const int R : a.engine_orders) sweep.order(R);
  j.end_array();
  response_report_json(j, solver);
  tables_json(j, response_analysis().tables);
  j.end_object();
  csv.close();
  tuned_csv.close();
  peaks.close();
  return path_used;
}

double units(const RunSpec& run) {
  const ResponseAnalysis& a = *run.response;
  const double n = static_cast<double>(run.blades) * dofs_per_blade(run.dof);
  const bool resonances =
      n <= kAllResonancesMaxUnknowns || is_dense_method(run.solver) || run.solver == Method::Schur;
  const double grid = !a.refine    ? a.points
                      : resonances ? a.points + 11.0 * n * 0.5
                                   : 4.0 * a.points;
  const double peaks = (resonances ? kPeakSolvesResonances : kPeakSolvesLarge) * peak_dofs(run.dof);
  return static_cast<double>(a.engine_orders.size()) * (1.05 * grid + peaks);
}

void describe(JsonWriter& j) {
  const std::vector<std::pair<const char*, const char*>> response_columns = {
      {"R", "engine order"},
      {"k", "omega b / V"},
      {"omega_ratio", "omega/omega0"},
      {"blade", "s"},
      {"h_re", "h/b per unit w/V"},
      {"h_im", "h/b per unit w/V"},
      {"alpha_re", "rad per unit w/V"},
      {"alpha_im", "rad per unit w/V"}};
  describe_table(j, "response.csv",
                 "forced response of the case's row, every blade at every frequency",
                 response_columns);
  describe_table(j, "response_tuned.csv",
                 "the same for the tuned row (no mistuning), on its own frequency grid",
                 response_columns);
  describe_table(j, "response_peaks.csv",
                 "largest blade amplitude over the frequency range, refined by golden section",
                 {{"R", "engine order"},
                  {"row", "mistuned | tuned"},
                  {"dof", "torsion | bending"},
                  {"omega_ratio", "omega/omega0 of the peak"},
                  {"blade", "the blade that attains it"},
                  {"amplitude", "|alpha| or |h/b| per unit w/V"}});
}

bool present(const RunSpec& run) {
  return run.response.has_value();
}

}  // namespace

const Analysis& response_analysis() {
  static const Analysis a{"response", {"response.csv", "response_tuned.csv", "response_peaks.csv"},
                          present,    read,
                          units,      run,
                          "response", describe};
  return a;
}

}  // namespace bladerow::cli
