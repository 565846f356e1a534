// Closed-form steady limits, periodicity, continuity and the stagger symmetry.
#include <gtest/gtest.h>

#include <cmath>

#include "bladerow/aero/whitehead.hpp"
#include "support/aero_reference.hpp"

namespace bladerow {
namespace {

using test::max_relative_difference;

// Lift per unit pitch about mid-chord per (1/2 rho V^2 c) is -pi k^2 l_ha (eq. 8a, a = 0).
double lift_per_pitch(const AeroCoefficients& c, double k) {
  return (-M_PI * k * k * c.l_ha()).real();
}

TEST(CascadeSteadyLimits, InPhaseCascadeAtLowFrequencyHoldsInletAngle) {
  // beta = 0, k -> 0, zero stagger: 2 (s/c) (1 - e^{-pi c/s}).
  for (double sc : {0.25, 0.5, 0.75, 1.0, 2.0, 5.0}) {
    const double k = 1e-5;
    const auto c = cascade_coefficients({sc, 0.0}, k, 0.0, 0.0);
    const double exact = 2.0 * sc * (1.0 - std::exp(-M_PI / sc));
    EXPECT_NEAR(lift_per_pitch(c, k), exact, 1e-4 * exact) << "s/c=" << sc;
  }
}

TEST(CascadeSteadyLimits, VectorMeanSteadyCascade) {
  // No shed wake, cotangent kernel: 4 (s/c) tanh(pi c / (2 s)).
  for (double sc : {0.25, 0.5, 0.75, 1.0, 2.0, 5.0, 100.0}) {
    const double exact = 4.0 * sc * std::tanh(M_PI / (2.0 * sc));
    EXPECT_NEAR(steady_lift_slope({sc, 0.0}), exact, 1e-8 * exact) << "s/c=" << sc;
  }
  // Wide gap -> thin-airfoil 2 pi, any stagger.
  EXPECT_NEAR(steady_lift_slope({1e4, 0.7}), 2.0 * M_PI, 1e-6);
}

TEST(CascadeSteadyLimits, ContinuousAsFrequencyVanishesForNonzeroPhase) {
  // The force integrals (k^2 l) converge as k -> 0 for beta != 0.
  const CascadeGeometry g{0.534, 55.6 * M_PI / 180.0};
  for (double beta : {0.3, 2.0, 4.5}) {
    auto scaled = [&](double k) {
      auto c = cascade_coefficients(g, k, beta, 0.0);
      c.motion(0, 1) *= k * k;  // lift and moment per unit pitch
      c.motion(1, 1) *= k * k;
      return c;
    };
    const auto c3 = scaled(1e-3), c4 = scaled(1e-4), c5 = scaled(1e-5);
    const double d34 = std::abs(c3.l_ha() - c4.l_ha()), d45 = std::abs(c4.l_ha() - c5.l_ha());
    EXPECT_LT(d45, 0.2 * d34 + 1e-12) << "beta=" << beta;
    EXPECT_LT(d45, 1e-3 * std::abs(c5.l_ha()));
    EXPECT_LT(std::abs(c4.l_aa() - c5.l_aa()), 1e-3 * std::abs(c5.l_aa()));
  }
}

TEST(CascadeProperties, PeriodicAndContinuousInPhaseAngle) {
  const CascadeGeometry g{0.75, 0.6};
  const double k = 0.642, a = 0.2;
  const auto c0 = cascade_coefficients(g, k, 0.0, a);
  EXPECT_LT(max_relative_difference(cascade_coefficients(g, k, 2 * M_PI, a), c0), 1e-13);
  EXPECT_LT(max_relative_difference(cascade_coefficients(g, k, -2 * M_PI, a), c0), 1e-13);
  // Continuity through beta = 0 from both sides (0+ and 2 pi-).
  for (double eps : {1e-4, 1e-6, 1e-8}) {
    const double tol = 50.0 * eps;
    EXPECT_LT(max_relative_difference(cascade_coefficients(g, k, eps, a), c0), tol) << eps;
    EXPECT_LT(max_relative_difference(cascade_coefficients(g, k, -eps, a), c0), tol) << eps;
    EXPECT_LT(max_relative_difference(cascade_coefficients(g, k, 2 * M_PI - eps, a), c0), tol);
  }
  // Elsewhere too: a small step in beta gives a small change.
  const auto c1 = cascade_coefficients(g, k, 1.3, a);
  EXPECT_LT(max_relative_difference(cascade_coefficients(g, k, 1.3 + 1e-7, a), c1), 1e-5);
}

TEST(CascadeProperties, StaggerPhaseSymmetry) {
  // Mirror the cascade line: (xi, beta) and (-xi, -beta) describe the same flow.
  for (double xi : {0.3, 0.97, 1.2}) {
    for (double beta : {0.4, 2.0, 3.9}) {
      for (double sc : {0.5, 1.0}) {
        const auto p = cascade_coefficients({sc, xi}, 1.2, beta, -0.3);
        const auto m = cascade_coefficients({sc, -xi}, 1.2, -beta, -0.3);
        EXPECT_LT(max_relative_difference(p, m), 1e-12) << xi << " " << beta << " " << sc;
      }
    }
  }
}

TEST(CascadeProperties, AllPhaseAnglesTableMatchesSingleCalls) {
  const CascadeGeometry g{0.534, 55.6 * M_PI / 180.0};
  const auto table = cascade_coefficients_all(g, 0.642, 7, 0.1);
  ASSERT_EQ(table.size(), 7u);
  for (int r = 0; r < 7; ++r) {
    const auto c = cascade_coefficients(g, 0.642, 2 * M_PI * r / 7, 0.1);
    EXPECT_LT(max_relative_difference(table[r], c), 1e-14);
  }
}

}  // namespace
}  // namespace bladerow
