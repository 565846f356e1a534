// The admissible domain (bladerow/aero/admissible_domain.hpp): values just inside each bound
// give finite coefficients at every entry point; values just outside are rejected, by the check
// function (field, value, range) and by the entry points (std::invalid_argument naming the
// field), before any memory is allocated for them.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>

#include "bladerow/aero/admissible_domain.hpp"
#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/aero/whitehead.hpp"

namespace bladerow {
namespace {

using D = AeroDomain;
constexpr double kDeg = M_PI / 180.0;
const CascadeGeometry kRotor12{0.534, 55.6 * kDeg};

bool finite(const AeroCoefficients& c) {
  for (const auto z : {c.l_hh(), c.l_ha(), c.l_ah(), c.l_aa(), c.l_wh(), c.l_wa()})
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) return false;
  return true;
}

void expect_rejected(const std::function<void()>& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "accepted; expected a rejection naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

void expect_outside(const DomainCheck& c, const std::string& field) {
  EXPECT_FALSE(c.ok) << field;
  EXPECT_EQ(c.field, field) << c.message;
  EXPECT_FALSE(c.range.empty()) << c.message;
  EXPECT_NE(c.message.find(field), std::string::npos) << c.message;
}

// Inside: finite at the bounds themselves, through both entry points.
TEST(AdmissibleDomain, JustInsideIsFinite) {
  const double up = 1.0 - 1e-12;  // a hair inside an upper bound
  struct Case {
    CascadeGeometry g;
    double k, a;
  };
  const Case cases[] = {
      {kRotor12, D::k_min, 0.0},
      {kRotor12, D::k_max * up, 0.0},
      {kRotor12, 0.642, D::elastic_axis_max * up},
      {kRotor12, 0.642, -D::elastic_axis_max * up},
      {{D::gap_chord_min * (1 + 1e-12), 0.0}, 1.0, 0.0},
      {{2.0, D::stagger_max_deg * kDeg * up}, 0.642, 0.0},
      {{2.0, -D::stagger_max_deg * kDeg * up}, 0.642, 0.0},
      // normal gap (s/c) cos(stagger) just above 0.02 at a high stagger
      {{D::normal_gap_min / std::cos(80 * kDeg) * (1 + 1e-9), 80 * kDeg}, 1.0, 0.0},
  };
  for (const Case& c : cases) {
    const DomainCheck check = check_aero_domain(c.g, c.k, c.a);
    EXPECT_TRUE(check.ok) << check.message;
    EXPECT_TRUE(finite(cascade_coefficients(c.g, c.k, 0.0, c.a)))
        << c.g.gap_chord << " " << c.g.stagger / kDeg << " " << c.k;
    EXPECT_TRUE(finite(cascade_coefficients(c.g, c.k, 2.0, c.a)));
  }
  for (const auto& all : cascade_coefficients_all(kRotor12, D::k_min, 3, 0.0))
    EXPECT_TRUE(finite(all));
  EXPECT_TRUE(finite(cascade_coefficients(kRotor12, 1.0, 0.5, 0.0, AeroOptions{D::terms_min})));
}

// Outside: the check names the field and the range; the entry points throw, naming it.
TEST(AdmissibleDomain, JustOutsideIsRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double over = 1.0 + 1e-9;
  expect_outside(check_aero_domain(kRotor12, D::k_min / over, 0.0), "k");
  expect_outside(check_aero_domain(kRotor12, D::k_max * over, 0.0), "k");
  expect_outside(check_aero_domain(kRotor12, nan, 0.0), "k");
  expect_outside(check_aero_domain(kRotor12, 1.0, D::elastic_axis_max * over), "elastic_axis");
  expect_outside(check_aero_domain(kRotor12, 1.0, 0.0, AeroOptions{3}), "terms");
  expect_outside(check_aero_domain(kRotor12, 1.0, 0.0, AeroOptions{D::terms_max + 1}), "terms");
  expect_outside(check_geometry_domain({D::gap_chord_min / over, 0.0}), "gap_chord");
  expect_outside(check_geometry_domain({D::gap_chord_max * over, 0.0}), "gap_chord");
  expect_outside(check_geometry_domain({2.0, D::stagger_max_deg * kDeg * over}), "stagger");
  expect_outside(check_geometry_domain({2.0, -D::stagger_max_deg * kDeg * over}), "stagger");
  expect_outside(check_geometry_domain({D::normal_gap_min / std::cos(80 * kDeg) / over, 80 * kDeg}),
                 "gap_chord");
  expect_outside(check_blades_domain(0), "blades");
  expect_outside(check_blades_domain(D::blades_max + 1L), "blades");

  expect_rejected([] { cascade_coefficients(kRotor12, 1e6, 0.0, 0.0); }, "k (reduced frequency)");
  expect_rejected([] { cascade_coefficients(kRotor12, 1e-200, 0.0, 0.0); }, "k");
  expect_rejected([] { cascade_coefficients({1e-6, 0.0}, 1.0, 0.0, 0.0); }, "gap_chord");
  expect_rejected([] { cascade_coefficients({1.0, 0.0}, 1.0, 0.0, 1e200); }, "elastic_axis");
  expect_rejected([] { cascade_coefficients_all(kRotor12, 100.0, 4, 0.0); }, "k");
  expect_rejected([] { steady_lift_slope({0.01, 0.0}); }, "gap_chord");
  expect_rejected([] { AeroInterpolant(kRotor12, 4, 0.0, 0.1, 50.0); }, "k_max");
  expect_rejected([] { AeroInterpolant(kRotor12, 4, 0.0, 1e-7, 1.0); }, "k");
}

// The blow-up of issue 13: stagger 89.99 deg needed 14.7 million near-upstream nodes and ended
// in std::bad_alloc after ~470 MB; it is now rejected at once (no allocation, no time).
TEST(AdmissibleDomain, NearNinetyDegreesRejectedAtOnce) {
  const auto t0 = std::chrono::steady_clock::now();
  for (double deg : {88.5, 89.0, 89.99, -89.99})
    expect_rejected([&] { cascade_coefficients({1.0, deg * kDeg}, 1.0, 0.5, 0.0); }, "stagger");
  expect_rejected(
      [] {
        cascade_coefficients_all({1000.0, 89.99 * kDeg}, 1e-3, 56, 0.0);
      },
      "stagger");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.1);
}

// Geometry and k together: a wide gap at a low k needs a long near region; the check names k
// and gives the lowest admissible k, which is itself admissible (and finite).
TEST(AdmissibleDomain, WideGapLowestK) {
  const CascadeGeometry wide{1e5, 0.0};
  const double lowest = lowest_admissible_k(wide);
  EXPECT_GT(lowest, D::k_min);
  EXPECT_LT(lowest, 0.01);  // the isolated-limit tests run s/c = 1e5 from k = 0.01
  EXPECT_TRUE(check_aero_domain(wide, lowest, 0.0).ok);
  const DomainCheck below = check_aero_domain(wide, 0.9 * lowest, 0.0);
  expect_outside(below, "k");
  EXPECT_NE(below.message.find("near-upstream"), std::string::npos) << below.message;
  EXPECT_TRUE(finite(cascade_coefficients(wide, 0.01, 0.7, 0.0)));
  expect_rejected([&] { cascade_coefficients(wide, 0.5 * lowest, 0.7, 0.0); }, "k");
  EXPECT_EQ(lowest_admissible_k(kRotor12), D::k_min);
}

// Property: for random inputs on both sides of every bound, the entry point accepts exactly
// what the check accepts (so the tool, which calls the check, and the library agree), with the
// check's message, and what it accepts is finite.
TEST(AdmissibleDomain, EntryPointAgreesWithTheCheck) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) {
    return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * u(rng));
  };
  int accepted = 0, rejected = 0;
  for (int i = 0; i < 60; ++i) {
    CascadeGeometry g;
    g.gap_chord = log_uniform(0.005, 4e5);
    g.stagger = (-90.0 + 180.0 * u(rng)) * kDeg;
    const double k = log_uniform(1e-8, 200.0);
    const double a = (u(rng) < 0.8 ? 2.0 : 300.0) * (2.0 * u(rng) - 1.0);
    const int terms = u(rng) < 0.7 ? 0 : static_cast<int>(600 * u(rng));
    // Inside but expensive (wide gap near the low-k bound, stagger near 88 deg): ~0.1-0.4 s
    // each; the bounds themselves are tested above. Keep the test fast.
    const DomainCheck check = check_aero_domain(g, k, a, AeroOptions{terms});
    if (check.ok && (g.gap_chord > 1e3 || std::abs(g.stagger) > 80 * kDeg || terms > 128)) continue;
    try {
      const AeroCoefficients c =
          cascade_coefficients(g, k, 2.0 * M_PI * u(rng), a, AeroOptions{terms});
      EXPECT_TRUE(check.ok) << "accepted what the check rejects: " << check.message;
      EXPECT_TRUE(finite(c)) << g.gap_chord << " " << g.stagger / kDeg << " " << k << " " << a;
      ++accepted;
    } catch (const std::invalid_argument& e) {
      EXPECT_FALSE(check.ok) << "rejected what the check accepts: " << e.what();
      if (!check.ok) {
        EXPECT_EQ(std::string(e.what()), check.message);
      }
      ++rejected;
    }
  }
  EXPECT_GT(accepted, 5);
  EXPECT_GT(rejected, 5);
}

}  // namespace
}  // namespace bladerow
