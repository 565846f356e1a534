// `bladerow run` with [statistics] (issue 14): samples.csv against the library's run_sample
// called directly on a spec built here, each sample's amplification and mu_bar against the
// tool's own single-row [response] / [modes] (the dense paths) on the sample's blades read
// back from sample_blades.csv, sigma = 0 giving amplification exactly 1, and `validate`
// refusing exactly what `run` refuses in [statistics] (the field named, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bladerow/statistics/counter_random.hpp"
#include "bladerow/statistics/study.hpp"
#include "cli_cases.hpp"
#include "cli_process.hpp"

namespace {

using namespace bladerow;
using namespace bladerow::clitest;

constexpr double kPi = 3.14159265358979323846;
const std::string kBladeExtra = "zeta_h = 0.004\nzeta_alpha = 0.004\n";
const std::string kQuantities =
    "\n[response]\nk = 0.8\nengine_orders = [1, 2]\nomega_min = 0.9\nomega_max = 1.1\npoints = "
    "41\n\n[modes]\nk = 0.5\n\n[flutter]\nk_min = 0.2\nk_max = 2.0\nk_points = 12\n";
const std::string kModel =
    "\n[mistuning]\nkind = \"random-normal\"\nproperty = \"omega_alpha\"\nlevel = 0.02\n";
const std::string kStudy = "\n[statistics]\nsamples = 3\nseed = 5\nlevels = [0.01, 0.03]\n";

std::string study_case(const std::string& study = kStudy) {
  return small_row(6, kBladeExtra) + kModel + kQuantities + study;
}

/// The same study built here from small_row's numbers (cli_cases.hpp).
StudySpec direct_spec() {
  StudySpec s;
  const BladeProperties b{60.0, 0.6, 0.0, 0.0, 0.6, 1.0, 0.004, 0.004};
  s.tuned = make_tuned_row(6, b, DofModel::Coupled);
  CascadeGeometry g;
  g.gap_chord = 0.8;
  g.stagger = 40.0 * kPi / 180.0;
  s.aero = AeroSource::whitehead(g);
  PropertyModel p;
  p.field = BladeField::OmegaAlpha;
  s.model.properties = {p};
  s.levels = {0.01, 0.03};
  s.samples = 3;
  s.seed = 5;
  StudyResponse r;
  r.k = 0.8;
  r.engine_orders = {1, 2};
  r.band = {0.9, 1.1, 41};
  s.response = r;
  s.modes = StudyModes{0.5};
  StudyFlutter f;
  f.range = {0.2, 2.0, 12, KSpacing::Logarithmic};
  s.flutter = f;
  return s;
}

std::string cell(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

TEST(CliStatistics, SamplesEqualTheLibrarysRunSample) {
  const std::string dir = scratch_dir("stats_lib");
  write_file(dir + "/case.toml", study_case());
  const Result r = run_cli({"run", dir + "/case.toml", "-o", dir + "/out", "-q", "--threads", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = read_table(dir + "/out/samples.csv");
  EXPECT_EQ(join_header(t.header), "level,sample,seed,quantity,R,k,value,blade,omega_ratio");
  const PreparedStudy st = prepare_study(direct_spec());
  std::size_t row = 0;
  for (const double level : {0.01, 0.03})
    for (int i = 0; i < 3; ++i)
      for (const SampleRecord& e : run_sample(st, level, i)) {
        ASSERT_LT(row, t.rows.size());
        EXPECT_EQ(t.number(row, "level"), level);
        EXPECT_EQ(t.text(row, "sample"), std::to_string(i));
        EXPECT_EQ(t.text(row, "seed"), std::to_string(sample_seed(5, static_cast<unsigned>(i))));
        EXPECT_EQ(t.text(row, "quantity"), ToString(e.quantity));
        EXPECT_EQ(t.text(row, "R"), e.R < 0 ? "nan" : std::to_string(e.R));
        EXPECT_EQ(t.text(row, "blade"), e.blade < 0 ? "nan" : std::to_string(e.blade));
        // Shortest round-trip text: the same doubles, bit for bit.
        EXPECT_EQ(cell(t.number(row, "value")), cell(e.value)) << row;
        EXPECT_EQ(cell(t.number(row, "k")), cell(e.k)) << row;
        EXPECT_EQ(cell(t.number(row, "omega_ratio")), cell(e.omega_ratio)) << row;
        ++row;
      }
  EXPECT_EQ(row, t.rows.size());
  EXPECT_EQ(row, 2u * 3u * 5u);  // 2 engine orders, mu_bar, localisation, flutter_speed
}

/// The blades of (level, sample) from sample_blades.csv as an explicit per-blade CSV table.
std::string blade_table(const Table& blades, double level, int sample) {
  std::string csv = "blade,omega_alpha\n";
  for (std::size_t i = 0; i < blades.rows.size(); ++i)
    if (blades.number(i, "level") == level && blades.text(i, "sample") == std::to_string(sample))
      csv += blades.text(i, "blade") + "," + blades.text(i, "omega_alpha") + "\n";
  return csv;
}

TEST(CliStatistics, EachSampleEqualsASingleRowRunOfItsBlades) {
  const std::string dir = scratch_dir("stats_row");
  write_file(dir + "/case.toml", study_case(kStudy + "keep_blades = true\n"));
  const Result r = run_cli({"run", dir + "/case.toml", "-o", dir + "/out", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Table samples = read_table(dir + "/out/samples.csv");
  const Table blades = read_table(dir + "/out/sample_blades.csv");
  ASSERT_EQ(blades.rows.size(), 2u * 3u * 6u);
  // Sample 1 of level 0.03 (rows 5 * (3 + 1) ..): the tool's own dense single-row analyses.
  write_file(dir + "/blades.csv", blade_table(blades, 0.03, 1));
  write_file(dir + "/row.toml", small_row(6, kBladeExtra) +
                                    "\n[mistuning]\nkind = \"explicit\"\nfile = \"blades.csv\"\n" +
                                    "\n[response]\nk = 0.8\nengine_orders = [1, 2]\nomega_min = "
                                    "0.9\nomega_max = 1.1\npoints = 41\n\n[modes]\nk = 0.5\n");
  const Result single = run_cli({"run", dir + "/row.toml", "-o", dir + "/row", "-q"});
  ASSERT_EQ(single.status, 0) << single.err;
  const std::size_t first = 5 * 4;
  ASSERT_EQ(samples.text(first, "sample"), "1");
  ASSERT_EQ(samples.number(first, "level"), 0.03);
  const Table peaks = read_table(dir + "/row/response_peaks.csv");
  for (std::size_t o = 0; o < 2; ++o) {
    double mistuned = 0.0, tuned = 0.0;
    for (std::size_t i = 0; i < peaks.rows.size(); ++i) {
      if (peaks.text(i, "R") != std::to_string(o + 1) || peaks.text(i, "dof") != "torsion")
        continue;
      (peaks.text(i, "row") == "mistuned" ? mistuned : tuned) = peaks.number(i, "amplitude");
    }
    EXPECT_NEAR(samples.number(first + o, "value"), mistuned / tuned, 1e-7) << "R " << o + 1;
  }
  const Table eig = read_table(dir + "/row/eigenvalues.csv");
  double mu_max = -1e300;
  for (std::size_t i = 0; i < eig.rows.size(); ++i)
    mu_max = std::max(mu_max, eig.number(i, "mu_bar"));
  EXPECT_EQ(samples.text(first + 2, "quantity"), "mu_bar");
  EXPECT_NEAR(samples.number(first + 2, "value"), mu_max, 1e-10);
}

TEST(CliStatistics, TunedLevelGivesAmplificationExactlyOne) {
  const std::string dir = scratch_dir("stats_tuned");
  write_file(dir + "/case.toml",
             small_row(6, kBladeExtra) + kModel +
                 "\n[response]\nk = 0.8\nengine_orders = [0, 1, 3]\nomega_min = 0.9\nomega_max = "
                 "1.1\n\n[statistics]\nsamples = 4\nseed = 9\nlevels = [0.0]\n");
  const Result r = run_cli({"run", dir + "/case.toml", "-o", dir + "/out", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = read_table(dir + "/out/samples.csv");
  ASSERT_EQ(t.rows.size(), 12u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.text(i, "quantity"), "amplification");
    EXPECT_EQ(t.text(i, "value"), "1") << i;
  }
  const Table s = read_table(dir + "/out/statistics.csv");
  ASSERT_EQ(s.rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s.text(i, "mean"), "1");
    EXPECT_EQ(s.text(i, "std"), "0");
    EXPECT_EQ(s.text(i, "interval"), "order-statistic");
  }
}

TEST(CliStatistics, ValidateRefusesExactlyWhatRunRefuses) {
  const std::string dir = scratch_dir("stats_bad");
  struct Bad {
    std::string text, field;
  };
  const std::string base = small_row(6, kBladeExtra) + kModel + kQuantities;
  const std::string model = "[[statistics.properties]]\nproperty = \"omega_alpha\"\n";
  const std::vector<Bad> bad = {
      {base + "\n[statistics]\nsamples = 0\nseed = 1\n", "statistics.samples"},
      {base + "\n[statistics]\nsamples = 2\nseed = -3\n", "statistics.seed"},
      {base + "\n[statistics]\nsamples = 2\nseed = 1\nlevels = [0.01, -0.01]\n",
       "statistics.levels[1]"},
      {base + "\n[statistics]\nsamples = 2\nseed = 1\nkeep_blades = 1\n", "statistics.keep_blades"},
      {base + "\n[statistics]\nsamples = 2\nseed = 1\nconfidence = 1.5\n", "statistics.confidence"},
      {base + "\n[statistics]\nsamples = 2\nseed = 1\nspectrum = \"qr\"\n", "statistics.spectrum"},
      {base + "\n[statistics]\nsamples = 2\nseed = 1\nsample = 3\n", "statistics.sample"},
      {small_row(6, kBladeExtra) + kQuantities +
           "\n[statistics]\nsamples = 2\nseed = 1\nlevels = [0.01]\n\n" + model +
           "distribution = \"cauchy\"\n",
       "statistics.properties[0].distribution"},
      {small_row(6, kBladeExtra) + kQuantities +
           "\n[statistics]\nsamples = 2\nseed = 1\nlevels = [0.01]\ncorrelation = [[1.0, 0.5], "
           "[0.5, 1.0]]\n\n" +
           model,
       "statistics.correlation"},
      {small_row(6, kBladeExtra) + kQuantities + "\n[statistics]\nsamples = 2\nseed = 1\n" + model,
       "statistics.levels"},
      {small_row(6, kBladeExtra) + kQuantities + "\n[statistics]\nsamples = 2\nseed = 1\n",
       "statistics"},
      {small_row(6, kBladeExtra) + kModel + "seed = 4\n" + kQuantities + kStudy, "mistuning.seed"},
      {base + "\n[rootlocus]\nk_min = 0.1\nk_max = 1.0\n" + kStudy, "rootlocus"},
      {base + "\n[solver]\nmethod = \"e-matrix\"\n" + kStudy, "solver.method"},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string file = dir + "/bad" + std::to_string(i) + ".toml";
    write_file(file, bad[i].text);
    const Result v = run_cli({"validate", file});
    const Result r = run_cli({"run", file, "-o", dir + "/out", "-q"});
    EXPECT_EQ(v.status, 2) << bad[i].field << ": " << v.out;
    EXPECT_EQ(r.status, 2) << bad[i].field;
    EXPECT_EQ(v.err, r.err);
    EXPECT_NE(v.err.find(": " + bad[i].field + ":"), std::string::npos) << bad[i].field << "\n"
                                                                        << v.err;
    EXPECT_FALSE(fs::exists(dir + "/out"));
  }
  fs::remove_all(dir);
}

// A subsonic study ([aero] mach): results.json says which tables the searches read — one
// SubsonicInterpolant from 32 searches (StudySpec::subsonic_interpolant_min_searches), direct
// tables below — and both give the same flutter speeds (the library's StudySubsonic test
// compares the two to 1e-9; here the tool's plumbing).
TEST(CliStatistics, SubsonicStudySaysWhichTablesItsSearchesRead) {
  const std::string flutter =
      "\n[aero]\nmach = 0.5\n\n[flutter]\nk_min = 0.3\nk_max = 1.6\nk_points = 12\n";
  std::vector<double> speeds[2];
  for (const int samples : {32, 2}) {
    const std::string dir = scratch_dir("stats_subsonic");
    write_file(dir + "/case.toml", small_row(3) + kModel + flutter + "\n[statistics]\nsamples = " +
                                       std::to_string(samples) + "\nseed = 5\nlevels = [0.02]\n");
    const Result r = run_cli({"run", dir + "/case.toml", "-o", dir + "/out", "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string json = slurp(dir + "/out/results.json");
    const std::string want = samples == 32 ? "\"flutter_tables\": \"subsonic-interpolant\""
                                           : "\"flutter_tables\": \"direct (2 searches";
    EXPECT_NE(json.find(want), std::string::npos) << json;
    const Table t = read_table(dir + "/out/samples.csv");
    for (std::size_t i = 0; i < 2; ++i)
      speeds[samples == 32 ? 0 : 1].push_back(t.number(i, "value"));
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (std::isinf(speeds[1][i])) {
      EXPECT_TRUE(std::isinf(speeds[0][i]));
      continue;
    }
    EXPECT_NEAR(speeds[0][i], speeds[1][i], 1e-9 * speeds[1][i]);
  }
}

}  // namespace
