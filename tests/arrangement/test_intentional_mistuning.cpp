// Intentional mistuning design (arrangement/intentional_mistuning.hpp) on NASA Rotor 12:
// the alternating threshold found by the search alone against independent references — the
// dense E-matrix eigen-solve called directly on the library's alternating row at the threshold
// +- 0.1 %, the shipped fig. 4 eigenvalue table (examples/rotor12/fig04_eigenvalues.csv) and
// the fig. 6 flutter-speed curve (examples/rotor12/flutter/fig06_torsion_vs_mistuning.csv,
// bench_flutter's dense searches over another k grid).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "bladerow/arrangement/intentional_mistuning.hpp"
#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "support/rotor12.hpp"

namespace bladerow {
namespace {

/// Columns of the data rows (after '#' comments and the header) of examples/`file`.
std::vector<std::vector<std::string>> read_csv(const std::string& file) {
  std::ifstream in(std::string(BLADEROW_EXAMPLES_DIR) + "/" + file);
  EXPECT_TRUE(in.good()) << file;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

/// The least stable mu_bar of the library's alternating row (structure/mistuning.hpp) at level
/// `delta`, k = 0.642, by the dense E-matrix eigen-solve (solvers/eigen_solve.hpp).
double dense_mu_bar(double delta) {
  MistuningSpec m;
  m.kind = MistuningKind::Alternating;
  m.level = delta;
  const BladeRow row = apply_mistuning(test::rotor12::row(DofModel::TorsionOnly), m);
  return eigen_e_matrix(row, test::rotor12::aero().table(0.642)).least_stable().frequency.mu_bar;
}

/// The least-stable target at fig. 4's k = 0.642 (stable: every mu_bar < 0).
DesignTarget stable_at_k0642() {
  DesignTarget t;
  t.k = {0.642};
  return t;
}

DesignOptions design_options(double amplitude_max, int scan_points, double tolerance) {
  DesignOptions o;
  o.amplitude_max = amplitude_max;
  o.scan_points = scan_points;
  o.tolerance = tolerance;
  return o;
}

TEST(IntentionalMistuning, PatternConventions) {
  const int n = 8;
  MistuningPattern k2;
  k2.family = PatternFamily::KLevel;
  k2.levels = 2;
  MistuningPattern sin_n2;
  sin_n2.family = PatternFamily::Sinusoidal;
  sin_n2.harmonic = n / 2;
  const std::vector<double> alt = alternating_deviations(n, 0.02);
  const std::vector<double> a = pattern_deviations(k2, n, 0.02);
  const std::vector<double> b = pattern_deviations(sin_n2, n, 0.02);
  for (int s = 0; s < n; ++s) {
    EXPECT_DOUBLE_EQ(a[s], alt[s]);
    EXPECT_NEAR(b[s], alt[s], 1e-16);
  }
  MistuningPattern k3;
  k3.family = PatternFamily::KLevel;
  k3.levels = 3;
  const std::vector<double> c = pattern_deviations(k3, 7, 0.02);
  const std::vector<double> want = {0.01, 0.0, -0.01, 0.01, 0.0, -0.01, 0.01};
  for (int s = 0; s < 7; ++s) EXPECT_NEAR(c[s], want[s], 1e-17);
  EXPECT_EQ(standard_patterns(8, 4, BladeField::OmegaAlpha, MistuningScale::Relative).size(),
            1u + 2u + 3u);
  sin_n2.harmonic = 5;
  EXPECT_THROW(pattern_deviations(sin_n2, n, 0.01), std::invalid_argument);
}

// Fig. 4's condition (torsion only, k = 0.642, no damping): the tuned row flutters and
// alternating mistuning stabilises it. The threshold from the search alone must be where the
// dense E-matrix solve changes sign, and between the shipped table's 1 % (unstable) and 1.5 %
// (stable) rows.
TEST(IntentionalMistuning, Fig4AlternatingThresholdAtK0642) {
  AeroSource aero = AeroSource::whitehead(test::rotor12::geometry());
  const DesignTarget t = stable_at_k0642();
  const DesignOptions o = design_options(0.05, 10, 1e-7);
  const ThresholdResult r = find_threshold_amplitude(test::rotor12::row(DofModel::TorsionOnly),
                                                     aero, MistuningPattern{}, t, o);
  ASSERT_EQ(r.status, Status::Converged) << r.message;
  ASSERT_TRUE(r.found);
  EXPECT_FALSE(r.stable_tuned);
  EXPECT_TRUE(r.certified);
  EXPECT_LE(r.amplitude - r.lower, o.tolerance);
  EXPECT_GT(dense_mu_bar(r.amplitude * 0.999), 0.0);
  EXPECT_LT(dense_mu_bar(r.amplitude * 1.001), 0.0);
  // The shipped fig. 4 table: level, mode 0 = least stable, mu_bar.
  double mu_1 = 0.0, mu_15 = 0.0;
  for (const auto& row : read_csv("rotor12/fig04_eigenvalues.csv")) {
    if (row[1] != "0") continue;
    if (std::stod(row[0]) == 0.01) mu_1 = std::stod(row[4]);
    if (std::stod(row[0]) == 0.015) mu_15 = std::stod(row[4]);
  }
  ASSERT_GT(mu_1, 0.0);
  ASSERT_LT(mu_15, 0.0);
  EXPECT_GT(r.amplitude, 0.01);
  EXPECT_LT(r.amplitude, 0.015);
}

// Fig. 6 inverted: the smallest alternating level whose flutter speed reaches the shipped
// curve's V_F at 1 % must be 1 % (the curve: dense searches on k in [0.05, 3], 60 points; the
// search here: the automatic path on k in [0.2, 1.5], 30 points).
TEST(IntentionalMistuning, Fig6LevelForTheOnePercentFlutterSpeed) {
  double v_1 = 0.0;
  for (const auto& row : read_csv("rotor12/flutter/fig06_torsion_vs_mistuning.csv"))
    if (std::stod(row[0]) == 1.0 && std::stod(row[1]) == 0.0) v_1 = std::stod(row[5]);
  ASSERT_GT(v_1, 1.0);
  AeroSource aero = AeroSource::whitehead(test::rotor12::geometry());
  DesignTarget t;
  t.objective = DesignObjective::FlutterSpeed;
  t.speed = v_1;
  t.range = {0.2, 1.5, 30, KSpacing::Logarithmic};
  DesignOptions o = design_options(0.04, 8, 1e-8);
  o.certify = false;  // two dense E-matrix flutter searches: the curve is the reference here
  const ThresholdResult r = find_threshold_amplitude(test::rotor12::row(DofModel::TorsionOnly),
                                                     aero, MistuningPattern{}, t, o);
  ASSERT_EQ(r.status, Status::Converged) << r.message;
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.amplitude, 0.01, 2e-6) << r.message;
}

// The best pattern within a 2 % budget at k = 0.642 on a 14-blade torsion row: each
// candidate's margin is the dense E-matrix margin of its row, and the best is the largest.
TEST(IntentionalMistuning, BestPatternIsTheLargestMargin) {
  const BladeRow tuned = make_tuned_row(14, test::rotor12::blade(), DofModel::TorsionOnly);
  AeroSource aero = AeroSource::whitehead(test::rotor12::geometry());
  const DesignTarget t = stable_at_k0642();
  const DesignOptions o = design_options(0.02, 4, 1e-5);
  const auto candidates =
      standard_patterns(14, 4, BladeField::OmegaAlpha, MistuningScale::Relative);
  const BestPatternResult r = best_pattern(tuned, aero, candidates, t, o);
  ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
  ASSERT_EQ(r.candidates.size(), candidates.size());
  AeroCache cache(test::rotor12::geometry(), 14, 0.0);
  const AeroTable& table = cache.table(0.642);
  double best = -1e300;
  for (const PatternCandidate& c : r.candidates) {
    const BladeRow row =
        apply_deviations(tuned, BladeField::OmegaAlpha, pattern_deviations(c.pattern, 14, 0.02));
    const double m = -eigen_e_matrix(row, table).least_stable().frequency.mu_bar;
    EXPECT_NEAR(c.margin, m, 1e-10) << c.pattern.name();
    best = std::max(best, m);
  }
  // The best candidate's dense margin is the largest dense margin (to the solves' agreement).
  EXPECT_NEAR(r.candidates[static_cast<std::size_t>(r.best)].margin, best, 1e-10);
  for (const PatternCandidate& c : r.candidates)
    EXPECT_LE(c.margin, r.candidates[static_cast<std::size_t>(r.best)].margin);
  if (best > 0.0) {
    EXPECT_TRUE(r.threshold.found);
    EXPECT_LE(r.threshold.amplitude, 0.02);
  }
}

}  // namespace
}  // namespace bladerow
