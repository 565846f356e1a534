// (a) A tuned row with a known flutter point: the isolated typical section. With s/c = 1e4 the
// cascade interference, ~(c/s)^2/k (docs/aero.md: 5e-6 at k = 0.1 for s/c = 1000, falling as
// (c/s)^2), is ~1e-8 at the flutter k, so the row must flutter where the classical section
// does, to better than the 1e-6 asked. The reference is the k-method written out independently
// here: Theodorsen's C(k) from std::cyl_bessel_j / std::cyl_neumann, Bisplinghoff-Ashley-Halfman's
// coefficients (flutter_models.hpp) and the flutter determinant in
//   X = (omega_alpha/omega)^2 (1 + i g)
// (g: the artificial damping of the V-g method), solved as a quadratic at each k, the flutter
// branch located by a scan and g = 0 found by bisection to machine precision. Then
// omega_F/omega_alpha = 1/sqrt(X_F) and V_F/(b omega_alpha) = 1/(k_F sqrt(X_F)).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "bladerow/flutter/flutter_search.hpp"
#include "flutter_models.hpp"

namespace bladerow {
namespace {

using flutter_test::cd;

struct Section {
  const char* name;
  double mu, a, x_alpha, r_alpha, sigma;  // sigma = omega_h / omega_alpha
  double zeta_h, zeta_alpha;              // structural damping: stiffness (1 + 2 i zeta)
};

/// Both roots X of the section's flutter determinant at k.
///   | mu (1 - sigma^2 (1 + 2 i zeta_h) X) + L_h'       mu x_alpha + L_alpha'          |
///   | mu x_alpha + M_h'                   mu r^2 (1 - (1 + 2 i zeta_alpha) X) + M_alpha' | = 0
/// (primes: the loads about the elastic axis; bending row / pi rho b^3 w^2, torsion row /
/// pi rho b^4 w^2 of the section's equations of motion).
std::array<cd, 2> determinant_roots(const Section& s, double k) {
  const flutter_test::ClassicalLoads l = flutter_test::classical_loads(k, s.a);
  const cd i(0.0, 1.0);
  const cd p11 = s.mu + l.lift_h, q11 = -s.mu * s.sigma * s.sigma * (1.0 + 2.0 * i * s.zeta_h);
  const cd p22 = s.mu * s.r_alpha * s.r_alpha + l.moment_alpha;
  const cd q22 = -s.mu * s.r_alpha * s.r_alpha * (1.0 + 2.0 * i * s.zeta_alpha);
  const cd p12 = s.mu * s.x_alpha + l.lift_alpha, p21 = s.mu * s.x_alpha + l.moment_h;
  // (p11 + q11 X)(p22 + q22 X) - p12 p21 = A X^2 + B X + C.
  const cd A = q11 * q22, B = p11 * q22 + p22 * q11, C = p11 * p22 - p12 * p21;
  const cd root = std::sqrt(B * B - 4.0 * A * C);
  const cd x1 = (-B + root) / (2.0 * A), x2 = (-B - root) / (2.0 * A);
  return {x1, x2};
}

double g_of(cd x) {
  return x.imag() / x.real();
}

struct Reference {
  double k, nu, speed;
};

/// The lowest-speed g = 0 crossing from g < 0 to g > 0 as k decreases.
Reference classical_flutter(const Section& s) {
  Reference best{0.0, 0.0, INFINITY};
  const int n = 4000;
  const double k_lo = 0.02, k_hi = 4.0;
  auto k_at = [&](int j) { return k_lo * std::pow(k_hi / k_lo, static_cast<double>(j) / n); };
  // Follow both roots by continuity (nearest root) from k_hi down.
  std::array<cd, 2> prev = determinant_roots(s, k_at(n));
  for (int j = n - 1; j >= 0; --j) {
    std::array<cd, 2> now = determinant_roots(s, k_at(j));
    if (std::abs(now[0] - prev[0]) + std::abs(now[1] - prev[1]) >
        std::abs(now[1] - prev[0]) + std::abs(now[0] - prev[1])) {
      std::swap(now[0], now[1]);
    }
    for (int b = 0; b < 2; ++b) {
      if (!(g_of(prev[b]) <= 0.0 && g_of(now[b]) > 0.0)) continue;
      // Bisection on [k_at(j), k_at(j+1)], the branch picked by nearness at each trial.
      double lo = k_at(j), hi = k_at(j + 1);
      cd x_lo = now[b], x_hi = prev[b];
      for (int it = 0; it < 200 && hi - lo > 4e-16 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        const std::array<cd, 2> r = determinant_roots(s, mid);
        const cd guess = 0.5 * (x_lo + x_hi);
        const cd x = std::abs(r[0] - guess) < std::abs(r[1] - guess) ? r[0] : r[1];
        if (g_of(x) > 0.0) {
          lo = mid;
          x_lo = x;
        } else {
          hi = mid;
          x_hi = x;
        }
      }
      const double k_f = 0.5 * (lo + hi);
      const std::array<cd, 2> r = determinant_roots(s, k_f);
      const cd x = std::abs(g_of(r[0])) < std::abs(g_of(r[1])) ? r[0] : r[1];
      const double nu = 1.0 / std::sqrt(std::abs(x));
      if (nu / k_f < best.speed) best = {k_f, nu, nu / k_f};
    }
    prev = now;
  }
  return best;
}

class IsolatedSectionFlutter : public ::testing::TestWithParam<Section> {};

TEST_P(IsolatedSectionFlutter, RecoversClassicalFlutterSpeed) {
  const Section s = GetParam();
  const Reference ref = classical_flutter(s);
  ASSERT_TRUE(std::isfinite(ref.speed)) << "reference found no flutter";

  BladeProperties b;
  b.omega_alpha = 1.0;  // the reference frequency
  b.mu = s.mu;
  b.a = s.a;
  b.x_alpha = s.x_alpha;
  b.r_alpha = s.r_alpha;
  b.omega_h = s.sigma;
  b.zeta_h = s.zeta_h;
  b.zeta_alpha = s.zeta_alpha;
  const BladeRow row = make_tuned_row(2, b, DofModel::Coupled);
  CascadeGeometry wide;
  wide.gap_chord = 1e4;  // the cascade's cost grows with s/c: ~50 ms per (k, beta) here
  wide.stagger = 0.3;
  FlutterOptions o;
  o.locus.k_min = 0.1;
  o.locus.k_max = 2.0;
  o.locus.k_points = 10;
  o.locus.eigen = make_eigen_strategy(EigenBackend::DenseEMatrix);
  const FlutterSummary f = find_flutter(row, wide, o);
  ASSERT_EQ(f.status, FlutterStatus::Flutter) << f.FullReport();
  const FlutterCrossing& c = *f.critical();
  EXPECT_LE(std::abs(c.mu_bar), 1e-10);
  EXPECT_NEAR(c.speed / ref.speed, 1.0, 1e-6) << f.FullReport();
  EXPECT_NEAR(c.k / ref.k, 1.0, 1e-6);
  EXPECT_NEAR(c.nu_bar / ref.nu, 1.0, 1e-6);
  // Both waves (r = 0, 1: two copies of the section to ~1e-8) flutter: 2 onset crossings.
  ASSERT_EQ(f.crossings.size(), 2u) << f.FullReport();
  EXPECT_NEAR(f.crossings[1].speed / ref.speed, 1.0, 1e-6);
  std::printf("[ Isolated ] %s: V_F = %.12f (reference %.12f), k_F = %.10f, nu_F = %.10f\n", s.name,
              c.speed, ref.speed, c.k, c.nu_bar);
  RecordProperty("V_F", std::to_string(c.speed));
  RecordProperty("V_F_reference", std::to_string(ref.speed));

  // The same with the closed-form isolated table (no cascade at all): the difference is the
  // cascade interference only, and both agree with the reference to the root tolerance.
  AeroCache isolated(flutter_test::isolated_aero(2, s.a));
  const FlutterSummary g = find_flutter(row, isolated, o);
  ASSERT_EQ(g.status, FlutterStatus::Flutter);
  EXPECT_NEAR(g.critical()->speed / ref.speed, 1.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Sections, IsolatedSectionFlutter,
    ::testing::Values(
        // Hodges & Pierce's textbook section (a = -1/5, e = -1/10, r^2 = 6/25, sigma = 2/5).
        Section{"HodgesPierce", 20.0, -0.2, 0.1, std::sqrt(0.24), 0.4, 0.0, 0.0},
        // Axis forward, heavier, with structural damping in both DOFs.
        Section{"DampedForwardAxis", 50.0, -0.4, 0.2, 0.5, 0.5, 0.01, 0.02}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace bladerow
