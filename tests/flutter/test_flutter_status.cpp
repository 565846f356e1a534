// (c) Outcomes that are not flutter are results with a status, not errors.
#include <gtest/gtest.h>

#include "bladerow/flutter/flutter_search.hpp"
#include "support/rotor12.hpp"

namespace bladerow {
namespace {

namespace r12 = test::rotor12;

FlutterSummary search(double k_min, double k_max) {
  static AeroCache aero(r12::geometry(), r12::kBlades, 0.0);
  FlutterOptions o;
  o.locus.k_min = k_min;
  o.locus.k_max = k_max;
  o.locus.k_points = 8;
  o.locus.eigen = make_eigen_strategy(EigenBackend::Tuned);
  return find_flutter(r12::row(DofModel::TorsionOnly), aero, o);
}

TEST(FlutterStatus, StableOverRange) {
  // Tuned torsion-only Rotor 12 flutters at k_F = 1.067 (r = 11): stable above k = 1.5.
  const FlutterSummary s = search(1.5, 3.0);
  EXPECT_EQ(s.status, FlutterStatus::StableOverRange);
  EXPECT_TRUE(s.crossings.empty());
  EXPECT_EQ(s.critical(), nullptr);
  EXPECT_THROW(s.flutter_speed(), std::logic_error);
  EXPECT_NE(s.BriefReport().find("Stable over k in [1.5, 3]"), std::string::npos)
      << s.BriefReport();
}

TEST(FlutterStatus, UnstableOverRange) {
  // Between the crossings of r = 15 (k = 0.924) and r = 16 (k = 0.846) no branch crosses, and
  // r = 7 .. 14 are unstable throughout.
  const FlutterSummary s = search(0.86, 0.9);
  EXPECT_EQ(s.status, FlutterStatus::UnstableOverRange) << s.FullReport();
  EXPECT_TRUE(s.crossings.empty());
  EXPECT_EQ(s.unstable_at_k_max.size(), 10u) << s.FullReport();
  EXPECT_NE(s.BriefReport().find("Unstable over k in [0.86, 0.9]"), std::string::npos);
}

TEST(FlutterStatus, UnstableAtKMaxStillReportsCrossings) {
  const FlutterSummary s = search(0.5, 0.8);
  EXPECT_EQ(s.status, FlutterStatus::UnstableAtKMax) << s.FullReport();
  EXPECT_FALSE(s.crossings.empty());
  ASSERT_NE(s.critical(), nullptr);
  EXPECT_GE(s.critical()->k, 0.5);
  EXPECT_LE(s.critical()->k, 0.8);
  EXPECT_NE(s.BriefReport().find("Unstable at k_max = 0.8"), std::string::npos);
}

TEST(FlutterStatus, FlutterReportNamesTheMode) {
  const FlutterSummary s = search(0.9, 1.3);
  ASSERT_EQ(s.status, FlutterStatus::Flutter) << s.FullReport();
  const FlutterCrossing& c = *s.critical();
  EXPECT_EQ(c.direction, CrossingDirection::Onset);
  EXPECT_TRUE(c.converged);
  ASSERT_FALSE(c.dominant_phases.empty());
  EXPECT_EQ(c.dominant_phases.front().r, 11);  // a pure travelling wave: one r only
  EXPECT_EQ(c.dominant_phases.size(), 1u);
  EXPECT_NEAR(c.omega_ratio(), c.nu_bar, 0.0);
  EXPECT_NEAR(c.speed, c.nu_bar / c.k, 1e-15);
  // A tuned mode has equal amplitude on every blade.
  EXPECT_NEAR(c.mode.blades.col(1).cwiseAbs().minCoeff(), 1.0, 1e-12);
  const std::string brief = s.BriefReport();
  EXPECT_NE(brief.find("Flutter: k_F = "), std::string::npos) << brief;
  EXPECT_NE(brief.find("dominant r = 11"), std::string::npos) << brief;
  EXPECT_NE(s.FullReport().find("onset"), std::string::npos);
}

}  // namespace
}  // namespace bladerow
