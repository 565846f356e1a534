// Running a validated case (run_case.hpp): the row of each run, its blades.csv and its
// results.json entry, then every analysis of the registry (analysis_registry.hpp) in order.
#include "run_case.hpp"

#include <chrono>

#include "analysis_registry.hpp"
#include "compressible.hpp"
#include "csv_writer.hpp"
#include "flutter_engine.hpp"

namespace bladerow::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

const std::vector<std::string> kBladeColumns = {
    "blade", "mu", "r_alpha", "x_alpha", "a", "omega_h", "omega_alpha", "zeta_h", "zeta_alpha"};

void write_blades(const std::string& dir, const BladeRow& row) {
  CsvWriter csv(table_path(dir, "blades.csv"), kBladeColumns);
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
        if (m.spec.kind == MistuningKind::RandomNormal && !run.statistics)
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
/// results.json's "solver" of a run: what ran (known once the analyses have chosen their
/// paths); `paths`: (key, path) of the analyses that report one.
void solver_json(JsonWriter& j, const RunSpec& run, const BladeRow& row,
                 const std::vector<std::pair<const char*, std::string>>& paths) {
  j.begin_object("solver");
  j.value("method", ToString(run.solver));
  j.value("requested", run.solver_spec.method);
  j.value("eigen", FlutterEngine::eigen_solver_name(run.solver, row));
  j.value("flutter_backend", FlutterEngine::backend_name());
  for (const auto& [key, path] : paths) j.value(key, path);
  j.value("threads", run.solver_spec.threads);
  j.value("memory_limit_gib", run.solver_spec.memory_limit_gib);
  j.end_object();
}

void aero_json(JsonWriter& j, const RunSpec& run, const FlutterEngine& engine) {
  j.begin_object("aero");
  const bool subsonic = run.theory == AeroTheory::Subsonic;
  if (!subsonic) {
    j.value("theory", "Whitehead (1960) incompressible flat-plate cascade (aero/whitehead.hpp)");
  } else {
    j.value("theory",
            "subsonic compressible flat-plate cascade, linear theory of Smith (1972) "
            "(aero/subsonic_cascade.hpp, docs/compressible.md)");
  }
  j.value("model", ToString(run.theory)).value("mach", run.mach);
  j.value("terms", run.aero.terms).value("reference_axis", run.blade.a);
  j.value("tables_computed", engine.aero_evaluations()).value("seconds", engine.aero_seconds());
  j.value("k_interpolation",
          subsonic ? "none: every table computed directly at its k and kept (the acoustic "
                     "resonances put square-root cusps in k inside a range; aero_source.hpp)"
                   : "root loci, flutter searches and sweeps: Chebyshev interpolant in ln k per "
                     "k range, relative error <= 1e-10 (aero/aero_interpolant.hpp); [modes] and "
                     "[response]: direct");
  if (subsonic) acoustic_resonances_json(j, run);
  j.end_object();
}

}  // namespace

double estimate_units(const Case& c) {
  double units = 0.0;
  for (const RunSpec& run : c.runs)
    for (const Analysis* a : analyses())
      if (runs_in(*a, run)) units += a->units(run);
  return units;
}

bool runs_in(const Analysis& a, const RunSpec& run) {
  return a.present(run) && (!run.statistics || std::string(a.key) == "statistics");
}

void run_one(const Case& c, const RunSpec& run, const std::string& dir, Progress& progress,
             JsonWriter& j, const RunOptions& options) {
  (void)c;
  const auto t0 = Clock::now();
  // A study's blades.csv is its tuned row (the samples are in sample_blades.csv).
  const BladeRow row = run.statistics ? build_tuned_row(run) : build_row(run);
  FlutterEngine engine(
      run.geometry, run.blades, run.blade.a, run.aero, run.solver,
      run.theory == AeroTheory::Subsonic ? std::optional<double>(run.mach) : std::nullopt);
  write_blades(dir, row);

  j.begin_object();
  j.value("name", run.name)
      .value("label", run.label)
      .value("dir", run.name.empty() ? "." : run.name);
  write_row_json(j, run, row);
  j.begin_object("analyses");
  const AnalysisContext ctx{run, row, engine, dir, progress, options};
  std::vector<std::pair<const char*, std::string>> paths;
  for (const Analysis* a : analyses()) {
    if (!runs_in(*a, run)) continue;
    std::string path = a->run(ctx, j);
    if (a->solver_key != nullptr) paths.emplace_back(a->solver_key, std::move(path));
  }
  j.end_object();
  solver_json(j, run, row, paths);
  aero_json(j, run, engine);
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
void describe_table(JsonWriter& j, const char* name, const char* what,
                    const std::vector<std::pair<const char*, const char*>>& columns) {
  j.begin_object(name);
  j.value("description", what);
  j.begin_object("columns");
  for (const auto& [c, m] : columns) j.value(c, m);
  j.end_object();
  j.end_object();
}

void describe_tables(JsonWriter& j) {
  j.begin_object("tables");
  describe_table(j, "blades.csv",
                 "the blades of the row as run (tuned blade, then every mistuning)",
                 {{"blade", "s = 0 .. N-1"},
                  {"mu", "m/(pi rho b^2)"},
                  {"r_alpha", "b"},
                  {"x_alpha", "b, c.g. aft of axis"},
                  {"a", "b aft of mid-chord"},
                  {"omega_h", "case units"},
                  {"omega_alpha", "case units"},
                  {"zeta_h", "damping ratio"},
                  {"zeta_alpha", "damping ratio"}});
  for (const Analysis* a : analyses())
    if (a->describe != nullptr) a->describe(j);
  j.end_object();
}

}  // namespace bladerow::cli
