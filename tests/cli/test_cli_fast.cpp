// `bladerow run` through the library's fast paths (solver.method automatic, and each path
// forced): the tool's tables against the dense E-matrix solve of the same row, built here from
// the library's primitives, and results.json naming the path that ran. A row above the former
// 4096-blade cap goes through GMRES + KLU; its tables are checked against the exact operator
// (the residual of Z(gamma) X = -F_wake, row_impedance.hpp), since no dense solve fits there.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/solvers/complex_frequency.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "example_checks.hpp"

namespace {

using namespace bladerow;
using namespace bladerow::clitest;

/// [mistuning]: every blade's omega_alpha random, sigma = 1 %, from `seed`.
std::string random_omega_alpha(int seed) {
  return "\n[mistuning]\nkind = \"random-normal\"\nproperty = \"omega_alpha\"\nlevel = 0.01\nseed "
         "= " +
         std::to_string(seed) + "\n";
}

/// A Rotor-12-like coupled row of N blades with zeta = 0.002 (the geometry of examples/rotor12).
std::string rotor_row(int blades, const std::string& dof = "coupled") {
  return "[row]\nblades = " + std::to_string(blades) +
         "\ngap_chord = 0.534\nstagger_deg = 55.6\ndof = \"" + dof +
         "\"\n\n[blade]\nmu = 258.5\nr_alpha = 0.5774\nomega_h = 0.357\nomega_alpha = 1.0\n"
         "zeta_h = 0.002\nzeta_alpha = 0.002\n";
}

BladeRow rotor_tuned(int blades, DofModel dof = DofModel::Coupled) {
  BladeProperties b = test::rotor12::base_case().blade();  // the shipped Rotor-12 blade
  b.zeta_h = b.zeta_alpha = 0.002;
  return make_tuned_row(blades, b, dof);
}

AeroTable rotor_table(double k, int blades) {
  return table_at(0.534, 55.6, k, blades, 0.0);
}

/// Runs `toml` (written as case.toml in a scratch folder) into DIR/out; returns DIR/out.
/// `err` (if given) gets stderr.
std::string run_case(const std::string& tag, const std::string& toml,
                     const std::vector<std::string>& extra = {"-q"}, std::string* err = nullptr) {
  const std::string dir = scratch_dir(tag);
  write_file(dir + "/case.toml", toml);
  std::vector<std::string> args = {"run", dir + "/case.toml", "-o", dir + "/out"};
  args.insert(args.end(), extra.begin(), extra.end());
  const Result r = run_cli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  if (err != nullptr) *err = r.err;
  return dir + "/out";
}

/// The JSON text of the run named `name` in results.json (up to the next run).
std::string run_json(const std::string& json, const std::string& name) {
  const auto at = json.find("\"name\": \"" + name + "\"");
  if (at == std::string::npos) return "";
  const auto next = json.find("\"name\": \"", at + 1);
  return json.substr(at, next == std::string::npos ? std::string::npos : next - at);
}

/// Every peak of response_peaks.csv against the dense E-matrix response at its frequency.
void expect_peaks_match(const std::string& dir, const BladeRow& row, const AeroTable& table) {
  const Table peaks = read_table(dir + "/response_peaks.csv");
  ASSERT_FALSE(peaks.rows.empty());
  for (std::size_t i = 0; i < peaks.rows.size(); ++i) {
    if (peaks.text(i, "row") != "mistuned") continue;
    WakeExcitation wake;
    wake.engine_order = static_cast<int>(peaks.number(i, "R"));
    const ForcedResponse at = response_e_matrix(row, table, wake, peaks.number(i, "omega_ratio"));
    const int col = peaks.text(i, "dof") == "torsion" ? 1 : 0;
    EXPECT_NEAR(peaks.number(i, "amplitude"), at.blades.col(col).cwiseAbs().maxCoeff(),
                1e-10 * peaks.number(i, "amplitude"))
        << "peak " << i;
  }
}

// ---- forced response: automatic and forced paths against the dense E-matrix form ------------

// N = 56, every blade mistuned (random) or one rogue blade: automatic takes GMRES + KLU for a
// short sweep, the Schur form when the refinement makes the sweep long, Woodbury for one
// mistuned blade. Each table equals the dense E-matrix response to 1e-10.
TEST(CliFast, AutomaticResponseEqualsDenseEMatrix) {
  const std::string out = run_case("auto", rotor_row(56) + random_omega_alpha(3) + R"(
[response]
k = 1.2
engine_orders = [11]
omega_min = 0.98
omega_max = 1.02
points = 21

[[variants]]
name = "short"
response = { refine = false }

[[variants]]
name = "refined"

[[variants]]
name = "rogue"
mistuning = { kind = "rogue-blade", blade = 3, level = 0.03 }
)");
  const std::string json = slurp(out + "/results.json");
  const AeroTable table = rotor_table(1.2, 56);
  const BladeRow tuned = rotor_tuned(56);
  const BladeRow random =
      apply_deviations(tuned, BladeField::OmegaAlpha, random_normal_deviations(56, 0.01, 3));
  const BladeRow rogue =
      apply_deviations(tuned, BladeField::OmegaAlpha, rogue_blade_deviations(56, 3, 0.03));
  struct Expect {
    const char* name;
    const BladeRow& row;
    const char* path;
  };
  for (const Expect& e : {Expect{"short", random, "krylov"}, Expect{"refined", random, "schur"},
                          Expect{"rogue", rogue, "woodbury"}}) {
    SCOPED_TRACE(e.name);
    const std::string dir = out + "/" + e.name;
    const Table t = read_table(dir + "/response.csv");
    EXPECT_EQ(t.rows.size() % 56, 0u);
    expect_response_rows(t, e.row, table, 1.2, false, 331);
    expect_response_rows(read_table(dir + "/response_tuned.csv"), tuned, table, 1.2, true, 97);
    expect_peaks_match(dir, e.row, table);
    const std::string run = run_json(json, e.name);
    EXPECT_NE(run.find("\"response\": \"" + std::string(e.path) + " ("), std::string::npos) << run;
    EXPECT_NE(run.find("\"requested\": \"automatic\""), std::string::npos) << run;
  }
  EXPECT_NE(run_json(json, "refined").find("\"resonances\": \"Schur form\""), std::string::npos);
  EXPECT_NE(run_json(json, "short").find("\"not_converged\": 0"), std::string::npos);
}

// Every library path forced by solver.method, and the app's dense formulations, on a row with
// a rogue blade (every path applies): the same tables as the dense E-matrix solve; the
// truncated path is an approximation and reports its residual instead.
TEST(CliFast, ForcedResponsePathsEqualDenseEMatrix) {
  std::string toml = rotor_row(9) + R"(
[mistuning]
kind = "rogue-blade"
property = "omega_alpha"
level = 0.02
blade = 4

[response]
k = 0.9
engine_orders = [2, 7]
omega_min = 0.97
omega_max = 1.03
points = 15
)";
  const std::vector<std::pair<std::string, std::string>> methods = {
      {"auto", "woodbury"},           {"woodbury", "woodbury"},
      {"krylov", "krylov"},           {"schur", "schur"},
      {"dense", "dense-physical"},    {"e-matrix", "dense-e-matrix"},
      {"physical", "dense-physical"}, {"truncated", "truncated"}};
  for (const auto& [method, path] : methods)
    toml += "\n[[variants]]\nname = \"" + method + "\"\nsolver = { method = \"" + method + "\" }\n";
  const std::string out = run_case("forced", toml);
  const std::string json = slurp(out + "/results.json");
  const AeroTable table = rotor_table(0.9, 9);
  const BladeRow row =
      apply_deviations(rotor_tuned(9), BladeField::OmegaAlpha, rogue_blade_deviations(9, 4, 0.02));
  for (const auto& [method, path] : methods) {
    SCOPED_TRACE(method);
    const std::string run = run_json(json, method);
    EXPECT_NE(run.find("\"solver\": \"" + path + "\""), std::string::npos) << run;
    EXPECT_NE(run.find("\"requested\": \"" + method + "\""), std::string::npos) << run;
    const Table t = read_table(out + "/" + method + "/response.csv");
    if (method == "truncated") {
      EXPECT_NE(run.find("\"approximation\": true"), std::string::npos) << run;
      EXPECT_NE(run.find("\"max_relative_residual\""), std::string::npos) << run;
      continue;
    }
    expect_response_rows(t, row, table, 0.9, false, 5);
    expect_peaks_match(out + "/" + method, row, table);
  }
}

// ---- modes: the least stable `count` --------------------------------------------------------

/// eigenvalues.csv of a `count` run against the first `count` modes of the dense E-matrix solve.
void expect_least_stable(const std::string& dir, const EigenResult& dense, int count, int blades) {
  const Table eig = read_table(dir + "/eigenvalues.csv");
  ASSERT_EQ(eig.rows.size(), static_cast<std::size_t>(count));
  for (int m = 0; m < count; ++m) {
    const Eigenmode& e = dense.modes[static_cast<std::size_t>(m)];
    const auto i = static_cast<std::size_t>(m);
    SCOPED_TRACE("mode " + std::to_string(m));
    EXPECT_NEAR(eig.number(i, "mu_bar"), e.frequency.mu_bar, 1e-10);
    EXPECT_NEAR(eig.number(i, "nu_bar"), e.frequency.nu_bar, 1e-10);
    EXPECT_NEAR(eig.number(i, "gamma_re"), e.gamma.real(), 1e-10 * std::abs(e.gamma));
    EXPECT_NEAR(eig.number(i, "gamma_im"), e.gamma.imag(), 1e-10 * std::abs(e.gamma));
  }
  EXPECT_EQ(read_table(dir + "/mode_shapes.csv").rows.size(),
            static_cast<std::size_t>(count) * blades);
  EXPECT_EQ(read_table(dir + "/mode_ibpa.csv").rows.size(),
            static_cast<std::size_t>(count) * blades);
}

// modes.count: a small row (every eigenvalue computed, the first kept) and one with N d > 400,
// where automatic takes shift-invert Arnoldi; both equal the dense E-matrix solve's head. (At
// k = 0.642 the same row's Arnoldi search returns the least stable torsion modes but misses the
// bending branch, which is less stable there; results.json then says certified: false.)
TEST(CliFast, ModesCountEqualsDenseHead) {
  const std::string out = run_case("count", rotor_row(7) + random_omega_alpha(11) + R"(
[modes]
k = 1.2
count = 3

[[variants]]
name = "small"

[[variants]]
name = "large"
row = { blades = 211 }
modes = { count = 4 }
)");
  const std::string json = slurp(out + "/results.json");
  for (const int n : {7, 211}) {
    const std::string name = n == 7 ? "small" : "large";
    SCOPED_TRACE(name);
    const BladeRow row = apply_deviations(rotor_tuned(n), BladeField::OmegaAlpha,
                                          random_normal_deviations(n, 0.01, 11));
    const EigenResult dense = eigen_e_matrix(row, rotor_table(1.2, n));
    expect_least_stable(out + "/" + name, dense, n == 7 ? 3 : 4, n);
    const std::string run = run_json(json, name);
    EXPECT_NE(run.find("\"certified\":"), std::string::npos) << run;
    EXPECT_NE(run.find("\"count\": " + std::to_string(n == 7 ? 3 : 4)), std::string::npos) << run;
    if (n == 211) {
      EXPECT_NE(run.find("\"solver\": \"krylov\""), std::string::npos) << run;
      EXPECT_NE(run.find("\"least_stable_eigen\""), std::string::npos) << run;
      EXPECT_NE(run.find("\"max_residual\""), std::string::npos) << run;
    }
  }
}

// ---- above the former cap ---------------------------------------------------------------------

// The 65536-blade examples (examples/large, run by hand: minutes) are admissible as shipped.
TEST(CliFast, LargeExamplesValidate) {
  for (const char* name : {"response_65536", "modes_65536"}) {
    const Result r = run_cli(
        {"validate", std::string(BLADEROW_SOURCE_DIR) + "/examples/large/" + name + ".toml"});
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_NE(r.out.find("N = 65536"), std::string::npos) << r.out;
  }
}

// N = 4100 (the cap was 4096), every blade mistuned, a few frequencies: GMRES + KLU; every
// written response satisfies the exact equations Z(gamma) X = -F_wake to 1e-10. Takes a few
// seconds in Release (the aerodynamic table of 4100 phase angles is most of it).
TEST(CliFast, ResponseAboveFormerCapThroughKrylov) {
  constexpr int kBlades = 4100;
  const auto t0 = std::chrono::steady_clock::now();
  std::string err;
  const std::string out = run_case("n4100", rotor_row(kBlades) + random_omega_alpha(7) + R"(
[response]
k = 1.2
engine_orders = [11]
omega_min = 0.985
omega_max = 1.015
points = 5
)",
                                   {}, &err);  // not quiet: progress on stderr
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("tool_seconds", std::to_string(seconds));
  // Progress: a plain line every 5 s once the run has taken a second (stderr is a file here).
  if (seconds > 2.0) {
    EXPECT_NE(err.find("bladerow: "), std::string::npos) << "no progress line:\n" << err;
  }
  const std::string json = slurp(out + "/results.json");
  EXPECT_NE(json.find("\"response\": \"krylov ("), std::string::npos);
  EXPECT_NE(json.find("\"not_converged\": 0"), std::string::npos);
  EXPECT_NE(json.find("\"refinement\": \"around the local maxima of the uniform grid\""),
            std::string::npos);
  EXPECT_EQ(read_table(out + "/blades.csv").rows.size(), static_cast<std::size_t>(kBlades));

  const BladeRow row = apply_deviations(rotor_tuned(kBlades), BladeField::OmegaAlpha,
                                        random_normal_deviations(kBlades, 0.01, 7));
  const RowImpedance z(row, rotor_table(1.2, kBlades));
  const Table t = read_table(out + "/response.csv");
  ASSERT_EQ(t.rows.size() % kBlades, 0u);
  const std::size_t frequencies = t.rows.size() / kBlades;
  EXPECT_GE(frequencies, 5u);
  WakeExcitation wake;
  wake.engine_order = 11;
  const Eigen::VectorXcd f = z.wake_force(wake);
  for (const std::size_t i : {std::size_t{0}, frequencies / 2, frequencies - 1}) {
    Eigen::VectorXcd x(2 * kBlades);
    for (int s = 0; s < kBlades; ++s) {
      const std::size_t row_i = i * kBlades + static_cast<std::size_t>(s);
      ASSERT_EQ(t.number(row_i, "blade"), s);
      x(2 * s) = {t.number(row_i, "h_re"), t.number(row_i, "h_im")};
      x(2 * s + 1) = {t.number(row_i, "alpha_re"), t.number(row_i, "alpha_im")};
    }
    const double w = t.number(i * kBlades, "omega_ratio");
    Eigen::VectorXcd y(2 * kBlades);
    z.apply(gamma_from_omega_ratio(w), x, y);
    EXPECT_LE((y + f).norm(), 1e-10 * f.norm()) << "omega/omega0 = " << w;
  }
}

}  // namespace
