// Every shipped NASA Rotor 12 case (examples/rotor12/figNN.toml) run by the tool as a user runs
// it, and its tables checked against the library called directly on the same model
// (example_checks.hpp): modes against the dense E-matrix / tuned solvers, root loci as
// eigenvalue sets, every flutter point as a neutral eigenvalue of the dense problem at k_F
// (plus one full library search per sweep), responses against the dense E-matrix / tuned
// response. Labelled `examples` (CTest): ~100 s of CPU in Release, skipped under the
// sanitizers, which run the same code paths in test_cli_run.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/flutter/flutter_sweep.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "bladerow/structure/random_normal.hpp"
#include "bladerow/version.hpp"
#include "example_checks.hpp"
#include "support/search_options.hpp"

namespace {

using namespace bladerow;
using namespace bladerow::clitest;

namespace r12 = bladerow::test::rotor12;

const std::string kExamples = std::string(BLADEROW_SOURCE_DIR) + "/examples/rotor12/";

/// Runs examples/rotor12/<name>.toml into a scratch folder; returns the folder.
std::string run_example(const std::string& name, const std::string& expect_runs) {
  const std::string out = scratch_dir(name) + "/out";
  const Result r = run_cli({"run", kExamples + name + ".toml", "-o", out, "--quiet"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find(expect_runs), std::string::npos) << r.out;
  return out;
}

BladeRow alternating(const BladeRow& tuned, double level) {
  return parameter_row_factory(tuned, SweptParameter::AlternatingMistuning)(level);
}

BladeProperties damped(BladeProperties b, double zeta_h, double zeta_alpha) {
  b.zeta_h = zeta_h;
  b.zeta_alpha = zeta_alpha;
  return b;
}

/// Rotor 12 blade with the elastic axis at a = -0.5 or +0.5 as the case files of figs. 11-12
/// give it (table 1: r_alpha = 0.7638, c.g. at mid-chord, x_alpha = -a), or a = 0.
BladeProperties rotor12_at(double a) {
  BladeProperties b = r12::blade();
  if (a != 0.0) {
    b.a = a;
    b.r_alpha = 0.7638;
    b.x_alpha = -a;
  }
  return b;
}

/// Every flutter row of DIR/flutter.csv against the neutral-eigenvalue check, the row built by
/// `make_row(value)`; rows of another status must be one of the documented ones. Returns the
/// number of flutter rows.
int check_flutter_table(const std::string& dir, const std::string& parameter, std::size_t rows,
                        const std::function<BladeRow(double)>& make_row) {
  const Table f = read_table(dir + "/flutter.csv");
  EXPECT_EQ(join_header(f.header), "parameter,value,k_F,nu_F,V_F,omega_F,dominant_r,status");
  EXPECT_EQ(f.rows.size(), rows) << dir;
  int flutter = 0;
  for (std::size_t i = 0; i < f.rows.size(); ++i) {
    SCOPED_TRACE(dir + " row " + std::to_string(i));
    EXPECT_EQ(f.text(i, "parameter"), parameter);
    const std::string status = f.text(i, "status");
    if (status == "flutter") {
      expect_neutral_point(f, i, make_row(f.number(i, "value")));
      ++flutter;
    } else {
      EXPECT_TRUE(status == "stable-in-range" || status == "unstable-at-k-max" ||
                  status == "unstable-in-range")
          << status;
    }
  }
  return flutter;
}

/// The library's own search (as the tool configures it: the k grid of the case, the automatic
/// back-end, only the critical crossing refined) gives the tool's critical k_F and V_F. They
/// may differ by the refinement tolerance |mu_bar| <= 1e-10 (k_F to ~1e-7), as the tables here
/// are about the blade's axis and the tool's about the case's reference axis.
void expect_library_search(const std::string& dir, std::size_t row_index, const BladeRow& row,
                           double k_min, double k_max, int k_points) {
  const Table f = read_table(dir + "/flutter.csv");
  ASSERT_EQ(f.text(row_index, "status"), "flutter");
  const FlutterSummary s =
      find_flutter(row, r12::geometry(), test::critical_search(k_min, k_max, k_points));
  ASSERT_EQ(s.status, FlutterStatus::Flutter) << s.BriefReport();
  EXPECT_NEAR(s.critical()->k, f.number(row_index, "k_F"), 1e-6 * s.critical()->k);
  EXPECT_NEAR(s.flutter_speed(), f.number(row_index, "V_F"), 1e-6 * s.flutter_speed());
  EXPECT_EQ(static_cast<double>(s.critical()->mode.dominant_r), f.number(row_index, "dominant_r"));
}

// ---- modes at one k (figs. 4, 5, 8, 9) ------------------------------------------------------

// Fig. 4: five alternating-mistuning levels; the tuned and 1 % variants against the library.
TEST(CliExamples, Fig04EigenvaluesMatchLibrary) {
  const std::string out = run_example("fig04", "5 runs");
  const AeroTable table = rotor12_table(0.642, 0.0);
  const BladeRow tuned = make_tuned_row(56, r12::blade(), DofModel::TorsionOnly);
  {
    SCOPED_TRACE("tuned");
    expect_modes_match(out + "/tuned", eigen_tuned(tuned, table), 0.642);
  }
  {
    SCOPED_TRACE("alt-1.0pct");
    expect_modes_match(out + "/alt-1.0pct", eigen_e_matrix(alternating(tuned, 0.01), table), 0.642);
    const Table blades = read_table(out + "/alt-1.0pct/blades.csv");
    EXPECT_EQ(blades.number(0, "omega_alpha"), 1.005);
    EXPECT_EQ(blades.number(1, "omega_alpha"), 0.995);
  }
  const std::string json = slurp(out + "/results.json");
  EXPECT_NE(json.find("\"bladerow_version\": \"" + bladerow::version() + "\""), std::string::npos);
  EXPECT_NE(json.find("\"eigen\": \"dense-e-matrix\""), std::string::npos);
  EXPECT_NE(json.find("\"eigen\": \"tuned\""), std::string::npos);
  EXPECT_NE(json.find("\"text\": \"# NASA Rotor 12"), std::string::npos);  // the case itself
}

// Fig. 5: the least stable modes at 1 % and 1.5 % alternating mistuning.
TEST(CliExamples, Fig05ModesMatchLibrary) {
  const std::string out = run_example("fig05", "2 runs");
  const AeroTable table = rotor12_table(0.642, 0.0);
  const BladeRow tuned = make_tuned_row(56, r12::blade(), DofModel::TorsionOnly);
  for (const auto& [name, level] : {std::pair<const char*, double>{"alt-1.0pct", 0.01},
                                    std::pair<const char*, double>{"alt-1.5pct", 0.015}}) {
    SCOPED_TRACE(name);
    expect_modes_match(out + "/" + name, eigen_e_matrix(alternating(tuned, level), table), 0.642);
  }
}

// Fig. 8: tuned and random (sigma = 0.005, seed 1) through the MistuningSpec path.
TEST(CliExamples, Fig08ModesMatchLibrary) {
  const std::string out = run_example("fig08", "2 runs");
  const AeroTable table = rotor12_table(0.642, 0.0);
  const BladeRow tuned = make_tuned_row(56, r12::blade(), DofModel::TorsionOnly);
  expect_modes_match(out + "/tuned", eigen_tuned(tuned, table), 0.642);
  MistuningSpec spec;
  spec.kind = MistuningKind::RandomNormal;
  spec.field = BladeField::OmegaAlpha;
  spec.level = 0.005;
  spec.seed = 1;
  expect_modes_match(out + "/random-seed1", eigen_e_matrix(apply_mistuning(tuned, spec), table),
                     0.642);
}

// Fig. 9: random mistuning from the documented generator, seed 1.
TEST(CliExamples, Fig09RandomMistuningMatchesLibrary) {
  const std::string out = run_example("fig09", "1 run");
  const BladeRow tuned = make_tuned_row(56, r12::blade(), DofModel::TorsionOnly);
  const BladeRow row =
      apply_deviations(tuned, BladeField::OmegaAlpha, random_normal_deviations(56, 0.005, 1));
  const Table blades = read_table(out + "/blades.csv");
  ASSERT_EQ(blades.rows.size(), 56u);
  for (std::size_t s = 0; s < 56; ++s)
    EXPECT_EQ(blades.number(s, "omega_alpha"), row.blades[s].omega_alpha) << "blade " << s;
  expect_modes_match(out, eigen_e_matrix(row, rotor12_table(0.642, 0.0)), 0.642);
}

// ---- flutter: root locus and sweeps (figs. 6, 10, 11, 12) -----------------------------------

// Fig. 6: torsion only, a = 0; the root locus of the tuned row at both ends of its k range and
// the flutter speed at 11 alternating-mistuning levels, undamped and zeta_alpha = 0.002.
TEST(CliExamples, Fig06RootLocusAndMistuningSweep) {
  const std::string out = run_example("fig06", "2 runs");
  for (const bool damp : {false, true}) {
    const std::string dir = out + (damp ? "/damped" : "/undamped");
    SCOPED_TRACE(dir);
    const BladeRow tuned =
        make_tuned_row(56, damped(r12::blade(), 0.0, damp ? 0.002 : 0.0), DofModel::TorsionOnly);
    const Table locus = read_table(dir + "/eigenvalues.csv");
    ASSERT_EQ(locus.rows.size() % 56, 0u);
    ASSERT_GE(locus.rows.size(), 30u * 56u);
    const std::size_t last = locus.rows.size() - 56;
    EXPECT_EQ(locus.number(0, "k"), 0.2);
    EXPECT_EQ(locus.number(last, "k"), 1.5);
    for (std::size_t i = 1; i < locus.rows.size(); ++i)
      EXPECT_GE(locus.number(i, "k"), locus.number(i - 1, "k")) << "k ascending, row " << i;
    expect_same_eigenvalue_set(locus, 0, 56, eigen_e_matrix(tuned, rotor12_table(0.2, 0.0)), 1e-12);
    expect_same_eigenvalue_set(locus, last, 56, eigen_e_matrix(tuned, rotor12_table(1.5, 0.0)),
                               1e-12);
    const int flutter = check_flutter_table(
        dir, "mistuning-level", 11, [&](double level) { return alternating(tuned, level); });
    EXPECT_EQ(flutter, 11);  // every level flutters inside k in [0.2, 1.5] (docs/flutter.md)
  }
  expect_library_search(out + "/undamped", 2,
                        alternating(make_tuned_row(56, r12::blade(), DofModel::TorsionOnly), 0.005),
                        0.2, 1.5, 30);
}

// Fig. 10: flutter speed vs elastic axis (a = -0.5, 0, 0.5; c.g. at mid-chord), torsion only
// and coupled (omega_h/omega0 = 0.357, 1), zeta = 0.002.
TEST(CliExamples, Fig10ElasticAxisSweep) {
  const std::string out = run_example("fig10", "3 runs");
  struct Variant {
    const char* name;
    DofModel dof;
    double omega_h;
  };
  for (const Variant& v : {Variant{"torsion", DofModel::TorsionOnly, 0.357},
                           Variant{"coupled-wh0.357", DofModel::Coupled, 0.357},
                           Variant{"coupled-wh1", DofModel::Coupled, 1.0}}) {
    const BladeProperties base = r12::blade(0.0, v.omega_h, 0.002);
    const int flutter = check_flutter_table(out + "/" + v.name, "elastic-axis", 3, [&](double a) {
      return make_tuned_row(56, move_elastic_axis(base, a), v.dof);
    });
    EXPECT_EQ(flutter, 3) << v.name;
  }
  // The sweep moves the axis of the a = 0 blade (r_alpha = sqrt(0.5774^2 + 0.25) = 0.76385 at
  // a = 0.5, not the table's rounded 0.7638).
  const BladeProperties b = r12::blade(0.5, 1.0, 0.002);
  expect_library_search(out + "/coupled-wh1", 2, make_tuned_row(56, b, DofModel::Coupled), 0.2, 4.0,
                        40);
}

// Fig. 11: coupled, a = -0.5: flutter speed vs omega_h/omega0, tuned and 1 % alternating,
// with and without damping.
TEST(CliExamples, Fig11BendingFrequencySweep) {
  const std::string out = run_example("fig11", "4 runs");
  struct Variant {
    const char* name;
    double level, zeta;
  };
  int flutter = 0;
  for (const Variant& v :
       {Variant{"tuned", 0.0, 0.0}, Variant{"tuned-damped", 0.0, 0.002},
        Variant{"alt-1pct", 0.01, 0.0}, Variant{"alt-1pct-damped", 0.01, 0.002}}) {
    flutter += check_flutter_table(out + "/" + v.name, "omega_h", 7, [&](double omega_h) {
      BladeProperties b = damped(rotor12_at(-0.5), v.zeta, v.zeta);
      b.omega_h = omega_h;
      return alternating(make_tuned_row(56, b, DofModel::Coupled), v.level);
    });
  }
  EXPECT_GE(flutter, 26);  // the undamped tuned row is unstable at k_max = 8 for omega_h >= 1.25
  BladeProperties b = damped(rotor12_at(-0.5), 0.002, 0.002);
  expect_library_search(out + "/alt-1pct-damped", 1,
                        alternating(make_tuned_row(56, b, DofModel::Coupled), 0.01), 0.3, 2.0, 24);
}

// Fig. 12: coupled, omega_h/omega0 = 0.357: flutter speed vs alternating mistuning for the
// three elastic axes, with and without damping.
TEST(CliExamples, Fig12MistuningSweepThreeAxes) {
  const std::string out = run_example("fig12", "6 runs");
  for (const double a : {-0.5, 0.0, 0.5}) {
    for (const double zeta : {0.0, 0.002}) {
      std::string name = a < 0 ? "a-0.5" : a > 0 ? "a+0.5" : "a0";
      if (zeta > 0) name += "-damped";
      const BladeRow tuned =
          make_tuned_row(56, damped(rotor12_at(a), zeta, zeta), DofModel::Coupled);
      const int flutter =
          check_flutter_table(out + "/" + name, "mistuning-level", 4,
                              [&](double level) { return alternating(tuned, level); });
      EXPECT_EQ(flutter, 4) << name;
    }
  }
  expect_library_search(out + "/a+0.5", 2,
                        alternating(make_tuned_row(56, rotor12_at(0.5), DofModel::Coupled), 0.03),
                        0.25, 1.5, 24);
}

// ---- forced response (figs. 13, 14) ----------------------------------------------------------

// Fig. 13: 1 % alternating mistuning, R = 11 and 39, k = 1.2, undamped and zeta = 0.002.
TEST(CliExamples, Fig13ResponseMatchesLibrary) {
  const std::string out = run_example("fig13", "2 runs");
  const AeroTable table = rotor12_table(1.2, 0.0);
  for (const bool damp : {false, true}) {
    const std::string dir = out + (damp ? "/damped" : "/undamped");
    SCOPED_TRACE(dir);
    const double z = damp ? 0.002 : 0.0;
    const BladeRow tuned = make_tuned_row(56, damped(r12::blade(), z, z), DofModel::Coupled);
    const Table mistuned = read_table(dir + "/response.csv");
    EXPECT_GE(mistuned.rows.size(), 2u * 201u * 56u);  // refinement adds points
    expect_response_rows(mistuned, alternating(tuned, 0.01), table, 1.2, false, 557);
    expect_response_rows(read_table(dir + "/response_tuned.csv"), tuned, table, 1.2, true, 557);
  }
}

// Fig. 14: random mistuning sigma = 0.005 (seed 1), R = 11 and 39, k = 1.2, undamped.
TEST(CliExamples, Fig14RandomResponseMatchesLibrary) {
  const std::string out = run_example("fig14", "1 run");
  const AeroTable table = rotor12_table(1.2, 0.0);
  const BladeRow tuned = make_tuned_row(56, r12::blade(), DofModel::Coupled);
  const BladeRow row =
      apply_deviations(tuned, BladeField::OmegaAlpha, random_normal_deviations(56, 0.005, 1));
  expect_response_rows(read_table(out + "/response.csv"), row, table, 1.2, false, 557);
  expect_response_rows(read_table(out + "/response_tuned.csv"), tuned, table, 1.2, true, 557);
}

}  // namespace
