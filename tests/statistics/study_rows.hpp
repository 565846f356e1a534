#pragma once
// Rows and specs of the statistics tests: NASA Rotor 12 blades (read from the shipped
// examples/rotor12 case by tests/support/rotor12.hpp: mu 258.5, r_alpha 0.5774, x_alpha 0, a 0,
// omega_h/omega0 0.357, s/c 0.534, stagger 55.6 deg) on fewer blades, and the dense references'
// direct tables.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "bladerow/bladerow.hpp"
#include "bladerow/statistics/study.hpp"
#include "support/rotor12.hpp"

namespace bladerow::stats_test {

inline CascadeGeometry rotor12_geometry() {
  return test::rotor12::geometry();
}

/// The shipped Rotor-12 blade (tests/support/rotor12.hpp) with zeta_h = zeta_alpha = zeta.
inline BladeProperties rotor12_blade(double zeta = 0.0) {
  return test::rotor12::blade(0.0, test::rotor12::kOmegaHRatio, zeta);
}

inline AeroTable direct_table(int n, double k) {
  AeroTable t;
  t.elastic_axis = 0.0;
  t.per_r = cascade_coefficients_all(rotor12_geometry(), k, n, 0.0);
  return t;
}

/// sigma on omega_alpha (relative, normal): the simplest study of issue 14.
inline RandomModel omega_alpha_model(Distribution d = Distribution::Normal) {
  RandomModel m;
  PropertyModel p;
  p.field = BladeField::OmegaAlpha;
  p.distribution = d;
  m.properties.push_back(p);
  return m;
}

inline StudySpec rotor12_spec(int n, DofModel dof, double zeta) {
  StudySpec s;
  s.tuned = make_tuned_row(n, rotor12_blade(zeta), dof);
  s.aero = AeroSource::whitehead(rotor12_geometry());
  s.model = omega_alpha_model();
  s.levels = {0.0, 0.01};
  s.samples = 3;
  s.seed = 2026;
  return s;
}

constexpr int kStudyBlades = 6;

/// Every quantity on kStudyBlades coupled blades (2 levels x 3 samples, 2 engine orders).
inline StudySpec full_spec() {
  StudySpec s = rotor12_spec(kStudyBlades, DofModel::Coupled, 0.002);
  s.response = StudyResponse{};
  s.response->k = 1.2;
  s.response->engine_orders = {1, 4};
  s.response->band = FrequencyBand{0.95, 1.05, 101};
  s.modes = StudyModes{0.8};
  s.flutter = StudyFlutter{};
  s.flutter->range = FlutterRange{0.3, 1.6, 12};
  s.flutter->options.flutter.mu_tolerance = 1e-13;
  return s;
}

inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Records equal field by field, doubles bit for bit.
inline void expect_identical(const std::vector<SampleRecord>& a,
                             const std::vector<SampleRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(same_bits(a[i].level, b[i].level));
    EXPECT_EQ(a[i].sample, b[i].sample);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].quantity, b[i].quantity);
    EXPECT_EQ(a[i].R, b[i].R);
    EXPECT_TRUE(same_bits(a[i].k, b[i].k)) << i;
    EXPECT_TRUE(same_bits(a[i].value, b[i].value)) << i;
    EXPECT_EQ(a[i].blade, b[i].blade);
    EXPECT_TRUE(same_bits(a[i].omega_ratio, b[i].omega_ratio)) << i;
    EXPECT_EQ(a[i].status, b[i].status);
  }
}

}  // namespace bladerow::stats_test
