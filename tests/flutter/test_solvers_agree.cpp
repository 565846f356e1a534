// The flutter speed does not depend on the eigen back-end: the tuned per-r solver and both
// dense formulations agree on Rotor 12, tuned and randomly mistuned; and (d) dense vs fast.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bladerow/fast/secular_eigen.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "support/rotor12.hpp"
#include "support/secular_strategy.hpp"

namespace bladerow {
namespace {

namespace r12 = test::rotor12;

FlutterSummary search(const BladeRow& row, EigenBackend backend, double k_min, double k_max) {
  FlutterOptions o;
  o.locus.k_min = k_min;
  o.locus.k_max = k_max;
  o.locus.k_points = 6;
  o.locus.eigen = make_eigen_strategy(backend);
  // |mu_bar| <= 1e-13 pins k_F to ~1e-10 (d mu_bar / dk ~ 1e-3 here), below the 1e-9 compared.
  o.mu_tolerance = 1e-13;
  o.refine_all = false;
  return find_flutter(row, r12::aero(), o);
}

TEST(SolversAgree, TunedRowAllBackends) {
  const BladeRow row = r12::row(DofModel::TorsionOnly);
  const FlutterSummary tuned = search(row, EigenBackend::Tuned, 0.95, 1.2);
  ASSERT_EQ(tuned.status, FlutterStatus::Flutter) << tuned.FullReport();
  for (EigenBackend b : {EigenBackend::DenseEMatrix, EigenBackend::DensePhysical}) {
    const FlutterSummary dense = search(row, b, 0.95, 1.2);
    ASSERT_EQ(dense.status, FlutterStatus::Flutter) << ToString(b);
    EXPECT_NEAR(dense.flutter_speed() / tuned.flutter_speed(), 1.0, 1e-9) << ToString(b);
    EXPECT_EQ(dense.critical()->dominant_phases.front().r,
              tuned.critical()->dominant_phases.front().r);
  }
}

TEST(SolversAgree, RandomlyMistunedRowBothFormulations) {
  const BladeRow row = apply_deviations(r12::row(DofModel::TorsionOnly), BladeField::OmegaAlpha,
                                        random_normal_deviations(r12::kBlades, 0.005, 5));
  const FlutterSummary e = search(row, EigenBackend::DenseEMatrix, 0.6, 1.2);
  const FlutterSummary p = search(row, EigenBackend::DensePhysical, 0.6, 1.2);
  ASSERT_EQ(e.status, FlutterStatus::Flutter) << e.FullReport();
  ASSERT_EQ(p.status, FlutterStatus::Flutter) << p.FullReport();
  EXPECT_NEAR(p.flutter_speed() / e.flutter_speed(), 1.0, 1e-9);
  RecordProperty("V_F", std::to_string(e.flutter_speed()));
}

// (d) The fast all-eigenvalue solver (fast/secular_eigen.hpp: Aberth iteration on the
// Woodbury determinant, issue 4) plugged in as an EigenStrategy: the flutter speed equals the
// dense one to 1e-8 for a rogue blade (m = 1 mistuned blade) and for alternating mistuning
// (m = N/2), torsion-only and coupled.
using test::secular_strategy;

struct FastCase {
  const char* name;
  DofModel dof;
  MistuningKind kind;
  double level, k_min, k_max;
};

class DenseVersusFast : public ::testing::TestWithParam<FastCase> {};

TEST_P(DenseVersusFast, FlutterSpeedsAgree) {
  const FastCase c = GetParam();
  MistuningSpec spec;
  spec.kind = c.kind;
  spec.level = c.level;
  spec.blade = 17;
  const BladeRow row = apply_mistuning(r12::row(c.dof), spec);
  FlutterOptions o;
  o.locus.k_min = c.k_min;
  o.locus.k_max = c.k_max;
  o.locus.k_points = 5;
  o.mu_tolerance = 1e-13;
  o.refine_all = false;
  o.locus.eigen = make_eigen_strategy(EigenBackend::DensePhysical);
  const FlutterSummary dense = find_flutter(row, r12::aero(), o);
  o.locus.eigen = secular_strategy();
  const FlutterSummary fast = find_flutter(row, r12::aero(), o);
  ASSERT_EQ(dense.status, FlutterStatus::Flutter) << dense.FullReport();
  ASSERT_EQ(fast.status, FlutterStatus::Flutter) << fast.FullReport();
  EXPECT_NEAR(fast.flutter_speed() / dense.flutter_speed(), 1.0, 1e-8)
      << dense.BriefReport() << "\n"
      << fast.BriefReport();
  EXPECT_EQ(fast.critical()->dominant_phases.front().r,
            dense.critical()->dominant_phases.front().r);
  const double rel = std::abs(fast.flutter_speed() / dense.flutter_speed() - 1.0);
  std::printf("[ DenseVsFast ] %s: V_F dense %.12f, fast %.12f, relative difference %.1e\n", c.name,
              dense.flutter_speed(), fast.flutter_speed(), rel);
  RecordProperty("V_F_relative_difference", std::to_string(rel));
}

INSTANTIATE_TEST_SUITE_P(Rotor12, DenseVersusFast,
                         ::testing::Values(FastCase{"TorsionRogueBlade", DofModel::TorsionOnly,
                                                    MistuningKind::RogueBlade, 0.03, 0.9, 1.2},
                                           FastCase{"TorsionAlternating1pc", DofModel::TorsionOnly,
                                                    MistuningKind::Alternating, 0.01, 0.6, 0.7},
                                           FastCase{"CoupledRogueBlade", DofModel::Coupled,
                                                    MistuningKind::RogueBlade, 0.03, 0.9, 1.2}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace bladerow
