// [modes]: eigenvalues and mode shapes at each k (every mode, or the `count` least stable),
// solved on the path analysis_paths.hpp chooses (modes_solver.hpp).
//   eigenvalues.csv   k,mode,gamma_re,gamma_im,mu_bar,nu_bar,dominant_r
//   mode_shapes.csv   k,mode,blade,h_re,h_im,alpha_re,alpha_im
//   mode_ibpa.csv     k,mode,r,magnitude
#include "analysis_registry.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "case_schema.hpp"
#include "csv_writer.hpp"
#include "eigen_table.hpp"
#include "modes_solver.hpp"

namespace bladerow::cli {
namespace {

const std::vector<std::string> kShapeColumns = {"k",    "mode",     "blade",   "h_re",
                                                "h_im", "alpha_re", "alpha_im"};
const std::vector<std::string> kIbpaColumns = {"k", "mode", "r", "magnitude"};

void read(Reader& r, const Scope& s, RunSpec& run, bool& ok) {
  r.check_keys(s, {"k", "count"});
  ModesAnalysis a;
  if (const auto k = r.real_list(s, "k", true, rule::positive, "must be > 0", 1000))
    a.k = *k;
  else
    ok = false;
  if (s.find("count") && run.blades >= 2) {
    const long long modes = static_cast<long long>(run.blades) * dofs_per_blade(run.dof);
    if (const auto n = r.integer(s, "count", false, 1, modes))
      a.count = static_cast<int>(*n);
    else
      ok = false;
  }
  run.modes = a;
}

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

/// The three tables of one k.
struct ModeTables {
  explicit ModeTables(const std::string& dir)
      : eig(table_path(dir, "eigenvalues.csv"), eigen_table_columns()),
        shapes(table_path(dir, "mode_shapes.csv"), kShapeColumns),
        ibpa(table_path(dir, "mode_ibpa.csv"), kIbpaColumns) {}
  void add(double k, int mode, const Eigenmode& e) {
    add_eigen_row(eig, k, mode, e.gamma, e.frequency, e.dominant_r);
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
  void close() {
    eig.close();
    shapes.close();
    ibpa.close();
  }
  CsvWriter eig, shapes, ibpa;
};

/// results.json's entry of one k: the least stable mode and what ran.
void k_json(JsonWriter& j, double k, const EigenResult& res, const ModesReport& report) {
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
}

std::string run(const AnalysisContext& ctx, JsonWriter& j) {
  const RunSpec& run = ctx.run;
  ModeTables tables(ctx.dir);
  j.begin_object("modes");
  if (run.modes->count)
    j.value("count", *run.modes->count);
  else
    j.value("count", "all");
  std::string used, path_used;
  j.begin_array("least_stable");
  int i = 0;
  for (const double k : run.modes->k) {
    ctx.progress.stage(stage_prefix(run) + "modes at k = " + format_double(k) + " (" +
                       std::to_string(++i) + "/" + std::to_string(run.modes->k.size()) + ")");
    ModesReport report;
    const EigenResult res = solve_modes(run, ctx.row, ctx.engine, k, report);
    used = report.path;
    path_used = report.path + " (" + report.reason + ")";
    for (std::size_t m = 0; m < res.modes.size(); ++m)
      tables.add(k, static_cast<int>(m), res.modes[m]);
    k_json(j, k, res, report);
    ctx.progress.advance();
  }
  j.end_array();
  j.value("solver", used);
  tables_json(j, modes_analysis().tables);
  j.end_object();
  tables.close();
  return path_used;
}

double units(const RunSpec& run) {
  return static_cast<double>(run.modes->k.size());
}

void describe(JsonWriter& j) {
  describe_eigen_table(j);
  describe_table(j, "mode_shapes.csv", "per-blade complex amplitudes of every mode ([modes])",
                 {{"k", "omega b / V"},
                  {"mode", "as eigenvalues.csv"},
                  {"blade", "s"},
                  {"h_re", "h/b"},
                  {"h_im", "h/b"},
                  {"alpha_re", "rad"},
                  {"alpha_im", "rad"}});
  describe_table(j, "mode_ibpa.csv", "interblade-phase-angle content of every mode ([modes])",
                 {{"k", "omega b / V"},
                  {"mode", "as eigenvalues.csv"},
                  {"r", "wave, beta_r = 360 r / N deg"},
                  {"magnitude", "|Y_r|"}});
}

bool present(const RunSpec& run) {
  return run.modes.has_value();
}

}  // namespace

const Analysis& modes_analysis() {
  static const Analysis a{"modes", {"eigenvalues.csv", "mode_shapes.csv", "mode_ibpa.csv"},
                          present, read,
                          units,   run,
                          "modes", describe};
  return a;
}

}  // namespace bladerow::cli
