// Options, enums, the aerodynamic cache, the sweep factories and misuse (std::invalid_argument
// with a message naming the field), on cheap inputs (the isolated Theodorsen table).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/flutter/flutter_sweep.hpp"
#include "flutter_models.hpp"
#include "support/rotor12.hpp"

namespace bladerow {
namespace {

BladeProperties section() {
  BladeProperties b;
  b.mu = 20.0;
  b.a = -0.2;
  b.x_alpha = 0.1;
  b.r_alpha = std::sqrt(0.24);
  b.omega_h = 0.4;
  b.omega_alpha = 1.0;
  return b;
}

FlutterOptions cheap_options() {
  FlutterOptions o;
  o.locus.k_min = 0.1;
  o.locus.k_max = 2.0;
  o.locus.k_points = 20;
  return o;
}

/// Default options with one field spoiled: not valid, the message names `field`, validate()
/// throws.
void expect_invalid(const std::string& field, const std::function<void(FlutterOptions&)>& spoil) {
  FlutterOptions o;
  spoil(o);
  std::string error;
  EXPECT_FALSE(o.IsValid(&error)) << field;
  EXPECT_NE(error.find(field), std::string::npos) << error;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(FlutterOptions, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(FlutterOptions{}.IsValid(&error)) << error;
  EXPECT_TRUE(RootLocusOptions{}.IsValid(&error)) << error;
  EXPECT_TRUE(BranchTrackingOptions{}.IsValid(&error)) << error;
}

TEST(FlutterOptions, EachFieldIsChecked) {
  expect_invalid("k_min", [](FlutterOptions& o) { o.locus.k_min = 0.0; });
  expect_invalid("k_max", [](FlutterOptions& o) { o.locus.k_max = o.locus.k_min; });
  expect_invalid("k_points", [](FlutterOptions& o) { o.locus.k_points = 1; });
  expect_invalid("eigen.solve", [](FlutterOptions& o) { o.locus.eigen.solve = nullptr; });
  expect_invalid("mu_tolerance", [](FlutterOptions& o) { o.mu_tolerance = -1.0; });
  expect_invalid("max_iterations", [](FlutterOptions& o) { o.max_iterations = 0; });
  expect_invalid("dominant_phases", [](FlutterOptions& o) { o.dominant_phases = 0; });
  expect_invalid("distance_ratio",
                 [](FlutterOptions& o) { o.locus.tracking.distance_ratio = 1.0; });
  expect_invalid("overlap_margin",
                 [](FlutterOptions& o) { o.locus.tracking.overlap_margin = 0.0; });
  expect_invalid("cluster_tolerance",
                 [](FlutterOptions& o) { o.locus.tracking.cluster_tolerance = 0.5; });
  expect_invalid("max_bisections", [](FlutterOptions& o) { o.locus.tracking.max_bisections = 41; });
}

TEST(FlutterOptions, MisuseThrows) {
  AeroCache aero(flutter_test::isolated_aero(2, -0.2));
  const BladeRow row = make_tuned_row(2, section(), DofModel::Coupled);
  FlutterOptions bad = cheap_options();
  bad.locus.k_min = -1.0;
  EXPECT_THROW(find_flutter(row, aero, bad), std::invalid_argument);
  BladeRow one_blade = row;
  one_blade.blades.pop_back();
  EXPECT_THROW(find_flutter(one_blade, aero, cheap_options()), std::invalid_argument);
  BladeRow negative_mu = row;
  negative_mu.blades[1].mu = -3.0;
  EXPECT_THROW(find_flutter(negative_mu, aero, cheap_options()), std::invalid_argument);
  // A table of the wrong size is the solver's misuse error.
  AeroCache wrong(flutter_test::isolated_aero(3, -0.2));
  EXPECT_THROW(find_flutter(row, wrong, cheap_options()), std::invalid_argument);
  EXPECT_THROW(AeroCache(AeroTableFn{}), std::invalid_argument);
  EXPECT_THROW(aero.table(0.0), std::invalid_argument);
}

TEST(FlutterOptions, InconsistentEigenStrategyIsReported) {
  AeroCache aero(flutter_test::isolated_aero(2, -0.2));
  const BladeRow row = make_tuned_row(2, section(), DofModel::Coupled);
  FlutterOptions o = cheap_options();
  int calls = 0;
  const EigenStrategy dense = make_eigen_strategy(EigenBackend::DenseEMatrix);
  o.locus.eigen = {"drops-a-mode", [&](const BladeRow& r, const AeroTable& t) {
                     EigenResult e = dense.solve(r, t);
                     if (++calls > 1) e.modes.pop_back();
                     return e;
                   }};
  EXPECT_THROW(find_flutter(row, aero, o), std::runtime_error);
}

TEST(FlutterOptions, EnumsRoundTrip) {
  for (auto s :
       {FlutterStatus::Flutter, FlutterStatus::StableOverRange, FlutterStatus::UnstableAtKMax,
        FlutterStatus::UnstableOverRange, FlutterStatus::NotConverged}) {
    EXPECT_EQ(FlutterStatusFromString(ToString(s)), s);
  }
  for (auto d : {CrossingDirection::Onset, CrossingDirection::Recovery}) {
    EXPECT_EQ(CrossingDirectionFromString(ToString(d)), d);
  }
  for (auto b : {EigenBackend::DenseEMatrix, EigenBackend::DensePhysical, EigenBackend::Tuned,
                 EigenBackend::Automatic}) {
    EXPECT_EQ(EigenBackendFromString(ToString(b)), b);
    EXPECT_EQ(make_eigen_strategy(b).name, ToString(b));
  }
  for (auto p : {SweptParameter::AlternatingMistuning, SweptParameter::Damping,
                 SweptParameter::ElasticAxis, SweptParameter::BendingFrequency}) {
    EXPECT_EQ(SweptParameterFromString(ToString(p)), p);
  }
  EXPECT_THROW(FlutterStatusFromString("fluttering"), std::invalid_argument);
  EXPECT_THROW(EigenBackendFromString("fft"), std::invalid_argument);
  EXPECT_THROW(SweptParameterFromString("speed"), std::invalid_argument);
}

TEST(AeroCache, OneTablePerK) {
  int calls = 0;
  const AeroTableFn source = flutter_test::isolated_aero(2, 0.0);
  AeroCache aero([&](double k) {
    ++calls;
    return source(k);
  });
  aero.table(0.5);
  aero.table(0.5);
  aero.table(0.7);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(aero.evaluations(), 2);
  EXPECT_EQ(aero.hits(), 1);
  EXPECT_EQ(aero.size(), 2u);
  // A whole search evaluates each k once, however many branches it follows.
  calls = 0;
  aero.clear();
  const BladeRow row = make_tuned_row(2, section(), DofModel::Coupled);
  FlutterOptions o = cheap_options();
  o.keep_locus = true;
  const FlutterSummary s = find_flutter(row, aero, o);
  ASSERT_TRUE(s.locus);
  EXPECT_EQ(calls, s.aero_evaluations);
  EXPECT_EQ(s.branches, 4);
  // The locus solves each k once, for all 4 branches (a rejected trial step is kept, not
  // re-solved). The refinement may solve a cached k again: here the two blades' identical
  // brackets take the same trial points (each a full solve or a local continuation).
  EXPECT_EQ(s.locus->eigen_solves, static_cast<int>(s.locus->k.size()));
  EXPECT_GE(s.eigen_solves + s.local_solves, calls);
}

TEST(Sweep, MoveElasticAxisKeepsTheCentreOfGravity) {
  const BladeProperties mid = test::rotor12::blade(0.0);
  for (double a : {-0.5, 0.5}) {
    const BladeProperties b = move_elastic_axis(mid, a);
    EXPECT_NEAR(b.r_alpha, 0.7638, 5e-5);  // table 1
    EXPECT_DOUBLE_EQ(b.x_alpha, -a);       // c.g. at mid-chord
    EXPECT_DOUBLE_EQ(b.a + b.x_alpha, 0.0);
    const BladeProperties back = move_elastic_axis(b, 0.0);
    EXPECT_NEAR(back.r_alpha, mid.r_alpha, 1e-15);
    EXPECT_NEAR(back.x_alpha, 0.0, 1e-15);
  }
}

TEST(Sweep, FactoriesChangeTheirField) {
  const BladeRow base = make_tuned_row(4, section(), DofModel::Coupled);
  const BladeRow m = parameter_row_factory(base, SweptParameter::AlternatingMistuning)(0.02);
  EXPECT_DOUBLE_EQ(m.blades[0].omega_alpha, 1.01);
  EXPECT_DOUBLE_EQ(m.blades[1].omega_alpha, 0.99);
  const BladeRow z = parameter_row_factory(base, SweptParameter::Damping)(0.003);
  EXPECT_EQ(z.blades[3].zeta_h, 0.003);
  EXPECT_EQ(z.blades[3].zeta_alpha, 0.003);
  const BladeRow a = parameter_row_factory(base, SweptParameter::ElasticAxis)(0.1);
  EXPECT_EQ(a.blades[2].a, 0.1);
  EXPECT_DOUBLE_EQ(a.blades[2].x_alpha, -0.2);
  const BladeRow h = parameter_row_factory(base, SweptParameter::BendingFrequency)(0.8);
  EXPECT_EQ(h.blades[1].omega_h, 0.8);
}

TEST(Sweep, DampingRaisesTheSectionFlutterSpeed) {
  AeroCache aero(flutter_test::isolated_aero(2, -0.2));
  const BladeRow base = make_tuned_row(2, section(), DofModel::Coupled);
  const std::vector<SweepPoint> sweep =
      flutter_sweep({0.0, 0.01, 0.02}, parameter_row_factory(base, SweptParameter::Damping), aero,
                    cheap_options());
  ASSERT_EQ(sweep.size(), 3u);
  for (const SweepPoint& p : sweep) ASSERT_EQ(p.summary.status, FlutterStatus::Flutter);
  EXPECT_LT(sweep[0].summary.flutter_speed(), sweep[1].summary.flutter_speed());
  EXPECT_LT(sweep[1].summary.flutter_speed(), sweep[2].summary.flutter_speed());
  EXPECT_THROW(flutter_sweep({0.0}, RowFactory{}, aero, cheap_options()), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
