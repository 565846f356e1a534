// The secular back-end of the flutter search (every eigenvalue of a row with a few mistuned
// blades by the determinant equation, fast/secular_eigen.hpp) against the dense E-matrix search
// of every branch: the same V_F and k_F; and where Automatic takes it (a few mistuned blades,
// a common elastic axis, N d above the dense limit), where it does not.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "flutter/spectral_model.hpp"
#include "support/rotor12.hpp"
#include "support/search_options.hpp"

namespace bladerow {
namespace {

namespace r12 = test::rotor12;

/// Rotor 12 (tests/support/rotor12.hpp) with N blades, `rogues` of them at omega_alpha + 2 %,
/// + 3 %, ... (blades 5, 12, 19, ...).
BladeRow rogue_row(int n, DofModel dof, double zeta, int rogues) {
  const BladeRow row = make_tuned_row(n, r12::blade(0.0, r12::kOmegaHRatio, zeta), dof);
  std::vector<double> dev(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < rogues; ++i) dev[static_cast<std::size_t>((5 + 7 * i) % n)] = 0.02 + 0.01 * i;
  return apply_deviations(row, BladeField::OmegaAlpha, dev);
}

/// The searches of this file: k in [0.3, 1.6], 10 points, every crossing refined to 1e-13.
FlutterOptions options_with(EigenBackend backend) {
  FlutterOptions o = test::critical_search(0.3, 1.6, 10);
  o.refine_all = true;
  o.mu_tolerance = 1e-13;
  o.locus.eigen = make_eigen_strategy(backend);
  return o;
}

TEST(SecularSearch, EqualsTheDenseEMatrixSearch) {
  // (N, rogue blades, model, damping): coupled damped, two rogues, torsion-only undamped.
  const std::vector<std::tuple<int, int, DofModel, double>> rows = {
      {12, 1, DofModel::Coupled, 0.002},
      {16, 2, DofModel::Coupled, 0.0},
      {24, 1, DofModel::TorsionOnly, 0.0}};
  for (const auto& [n, rogues, dof, zeta] : rows) {
    SCOPED_TRACE("N = " + std::to_string(n) + ", " + std::to_string(rogues) + " rogue(s)");
    const BladeRow row = rogue_row(n, dof, zeta, rogues);
    AeroCache aero(r12::geometry(), n, 0.0);
    const FlutterSummary dense = find_flutter(row, aero, options_with(EigenBackend::DenseEMatrix));
    const FlutterSummary secular = find_flutter(row, aero, options_with(EigenBackend::Secular));
    EXPECT_EQ(secular.path, "secular");
    EXPECT_TRUE(secular.all_branches && secular.certified);
    ASSERT_EQ(dense.status, FlutterStatus::Flutter) << dense.FullReport();
    ASSERT_EQ(secular.status, dense.status) << secular.FullReport();
    EXPECT_NEAR(secular.flutter_speed() / dense.flutter_speed(), 1.0, 1e-8) << secular.FullReport();
    EXPECT_NEAR(secular.critical()->k / dense.critical()->k, 1.0, 1e-8);
    EXPECT_EQ(secular.crossings.size(), dense.crossings.size());
  }
}

// The refinement's trial points are evaluated, not cached (aero_cache.hpp's evaluate): after a
// search the cache holds the locus points' tables only, however many crossings were refined
// (kept, the trial tables of the 4096-blade example took ~1 GB).
TEST(SecularSearch, TrialTablesAreNotCached) {
  AeroCache aero(r12::geometry(), 12, 0.0);
  FlutterOptions o = options_with(EigenBackend::Automatic);
  o.keep_locus = true;
  const FlutterSummary s = find_flutter(rogue_row(12, DofModel::Coupled, 0.0, 1), aero, o);
  ASSERT_TRUE(s.locus);
  ASSERT_GE(s.crossings.size(), 2u) << s.FullReport();
  int trials = 0;
  for (const FlutterCrossing& c : s.crossings) trials += c.iterations;
  EXPECT_GT(trials, 0);
  EXPECT_EQ(aero.size(), s.locus->k.size());
  EXPECT_GE(s.eigen_solves + s.local_solves, aero.evaluations());
}

TEST(SecularSearch, AutomaticTakesItForAFewMistunedBladesAboveTheDenseLimit) {
  const EigenStrategy automatic = make_eigen_strategy(EigenBackend::Automatic);
  // N d = 600 > 512 with 2 rogue blades: secular (every branch).
  const BladeRow rogues = rogue_row(300, DofModel::Coupled, 0.0, 2);
  EXPECT_EQ(detail::mistuned_blade_count(rogues), 2);
  EXPECT_EQ(describe_eigen_path(rogues, automatic).path, "secular");
  // The same row below the dense limit stays dense-physical.
  EXPECT_EQ(describe_eigen_path(rogue_row(200, DofModel::Coupled, 0.0, 2), automatic).path,
            "dense-physical");
  // Too many mistuned blades (m d = 18 > 16), or every blade: the least-stable subset.
  EXPECT_EQ(describe_eigen_path(rogue_row(300, DofModel::Coupled, 0.0, 9), automatic).path,
            "least-stable");
  const BladeRow random =
      apply_deviations(rogue_row(300, DofModel::Coupled, 0.0, 0), BladeField::OmegaAlpha,
                       random_normal_deviations(300, 0.005, 3));
  EXPECT_EQ(detail::mistuned_blade_count(random), 300);  // no majority blade
  EXPECT_EQ(describe_eigen_path(random, automatic).path, "least-stable");
  // A rogue elastic axis: the secular equation needs a common axis.
  std::vector<double> axis(300, 0.0);
  axis[4] = 0.1;
  const BladeRow rogue_axis =
      apply_deviations(rogue_row(300, DofModel::Coupled, 0.0, 0), BladeField::ElasticAxis, axis,
                       MistuningScale::Absolute);
  EXPECT_EQ(describe_eigen_path(rogue_axis, automatic).path, "least-stable");
  EXPECT_THROW(detail::make_spectral_model(rogue_axis, make_eigen_strategy(EigenBackend::Secular)),
               std::invalid_argument);
  EXPECT_EQ(EigenBackendFromString("secular"), EigenBackend::Secular);
}

}  // namespace
}  // namespace bladerow
