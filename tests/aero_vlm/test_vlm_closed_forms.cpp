// The vortex-lattice reference (vlm_lattice.hpp) against closed forms: Theodorsen and Sears for
// the isolated airfoil, the steady in-phase cascade limit, and its own convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "vlm_lattice.hpp"
#include "vlm_test_grid.hpp"

namespace {

using vlm::cplx;
constexpr double kPi = 3.14159265358979323846;
const cplx kI{0.0, 1.0};
const char* const kNames[6] = {"l_hh", "l_ha", "l_ah", "l_aa", "l_wh", "l_wa"};

// Isolated typical section (bladerow/aero/coefficients.hpp): Theodorsen and Sears.
vlm::Coefficients isolated(double k, double a) {
  const cplx C = vlm::theodorsen(k), S = vlm::sears(k);
  return {1.0 - 2.0 * kI * C / k,
          -a - kI / k - 2.0 * C / (k * k) - 2.0 * kI * C * (0.5 - a) / k,
          -a + 2.0 * kI * C * (0.5 + a) / k,
          0.125 + a * a - kI * (0.5 - a) / k + 2.0 * C * (0.5 + a) / (k * k) +
              2.0 * kI * C * (0.5 + a) * (0.5 - a) / k,
          -2.0 * S / (k * k),
          2.0 * S * (0.5 + a) / (k * k)};
}

double rel(cplx a, cplx b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

const std::vector<double> kAxes = {0.0, -0.3, 0.4};
const std::vector<double> kFreqs = {0.05, 0.3, 0.642, 1.2, 3.0};

// Blade 0 and its own wake only (the other blades dropped): the lattice + Richardson alone.
TEST(VlmClosedForms, IsolatedKernelMatchesTheodorsenAndSears) {
  vlm::VlmOptions opt;
  opt.blades = vlm::Blades::isolated;
  double worst = 0.0;
  for (double k : kFreqs) {
    const vlm::VlmResult r = vlm::vlm_coefficients(1.0, 0.0, k, 0.0, kAxes, opt);
    for (std::size_t ia = 0; ia < kAxes.size(); ++ia) {
      const vlm::Coefficients ex = isolated(k, kAxes[ia]);
      for (int q = 0; q < 6; ++q) {
        const double e = rel(r.coefficients[ia][q], ex[q]);
        worst = std::max(worst, e);
        EXPECT_LT(e, 1e-6) << kNames[q] << " k " << k << " a " << kAxes[ia];
      }
    }
  }
  std::printf("isolated kernel, lattices 8..256: worst relative error %.2e\n", worst);
}

// The true cascade kernel at s/c = 1000. The other blades are not negligible at 1e-6 for all
// k: near blade 0 the row adds K_row ~ c0 + c1 Delta with c1 = O(1/s~^2) (e.g. -(pi/6) cos(2 xi)
// / s~^2 at beta = 0), and integrated over the oscillating wake (Abel) the linear part gives a
// relative change O(1/(k s~^2)): ~1e-6 at k = 0.3, ~1e-4 at k = 0.01. So the tolerance here
// is 3e-6 for k >= 0.3, and a second test shows the deviation is this physics (it scales like
// (s/c)^-2), not discretisation.
TEST(VlmClosedForms, FarCascadeMatchesTheodorsenAndSears) {
  double worst = 0.0;
  char where[160] = "";
  const bool full = vlm::full_grid();
  for (double k : full ? std::vector<double>{0.3, 3.0} : std::vector<double>{0.3}) {
    for (double xi_deg : {0.0, 60.0}) {
      for (int r : full ? std::vector<int>{0, 1, 4} : std::vector<int>{0, 4}) {
        const double beta = 2.0 * kPi * r / 8.0;
        const vlm::VlmResult res =
            vlm::vlm_coefficients(1000.0, xi_deg * kPi / 180.0, k, beta, kAxes);
        for (std::size_t ia = 0; ia < kAxes.size(); ++ia) {
          const vlm::Coefficients ex = isolated(k, kAxes[ia]);
          for (int q = 0; q < 6; ++q) {
            const double e = rel(res.coefficients[ia][q], ex[q]);
            if (e > worst) {
              worst = e;
              std::snprintf(where, sizeof where, "%s, k %g xi %g beta 2pi*%d/8 a %g", kNames[q], k,
                            xi_deg, r, kAxes[ia]);
            }
            EXPECT_LT(e, 3e-6) << kNames[q] << " k " << k << " xi " << xi_deg << " r " << r << " a "
                               << kAxes[ia];
          }
        }
      }
    }
  }
  std::printf("s/c = 1000 cascade vs isolated closed forms: worst %.2e (%s)\n", worst, where);
}

TEST(VlmClosedForms, FarCascadeDeviationScalesLikeInverseGapSquared) {
  const double k = 0.05;
  for (int r : {0, 4}) {
    const double beta = 2.0 * kPi * r / 8.0;
    const vlm::Coefficients ex = isolated(k, 0.0);
    const vlm::VlmResult r1 = vlm::vlm_coefficients(1000.0, 0.0, k, beta, {0.0});
    const vlm::VlmResult r2 = vlm::vlm_coefficients(2000.0, 0.0, k, beta, {0.0});
    for (int q : {0, 4}) {  // l_hh, l_wh
      const double d1 = std::abs(r1.coefficients[0][q] - ex[q]);
      const double d2 = std::abs(r2.coefficients[0][q] - ex[q]);
      std::printf("beta %.4f %s: |cascade - isolated| = %.3e (s/c 1000), %.3e (s/c 2000)\n", beta,
                  kNames[q], d1 / std::abs(ex[q]), d2 / std::abs(ex[q]));
      EXPECT_GT(d1 / d2, 3.6) << kNames[q] << " r " << r;
      EXPECT_LT(d1 / d2, 4.4) << kNames[q] << " r " << r;
    }
  }
}

// Unstaggered in-phase cascade, k -> 0: the lift per unit pitch (about mid-chord) per
// 1/2 rho V^2 c, i.e. int p_alpha dx = -pi k^2 l_ha, tends to 2 (s/c)(1 - e^{-pi c/s}) (the shed
// wakes of the in-phase row hold the inlet angle). Exercises the Abel-sense in-phase wake.
TEST(VlmClosedForms, InPhaseSteadyLimit) {
  const double k = 1e-5;
  for (double sc : {0.5, 0.75, 1.0, 2.0}) {
    const vlm::VlmResult r = vlm::vlm_coefficients(sc, 0.0, k, 0.0, {0.0});
    const cplx lift = -kPi * k * k * r.coefficients[0][1];
    const double exact = 2.0 * sc * (1.0 - std::exp(-kPi / sc));
    EXPECT_LT(std::abs(lift - exact), 1e-4 * exact) << "s/c " << sc << ": " << lift;
  }
}

// beta -> 0 from both sides (and 0 vs 2 pi), and the mirror symmetry (xi, beta) <-> (-xi, -beta).
TEST(VlmClosedForms, PhaseContinuityAndMirrorSymmetry) {
  const double sc = 0.75, xi = 34.4 * kPi / 180.0, k = 0.642;
  vlm::VlmOptions opt;
  opt.levels = 3;
  const vlm::VlmResult at0 = vlm::vlm_coefficients(sc, xi, k, 0.0, kAxes, opt);
  const vlm::VlmResult at2pi = vlm::vlm_coefficients(sc, xi, k, 2.0 * kPi, kAxes, opt);
  const vlm::VlmResult above = vlm::vlm_coefficients(sc, xi, k, 1e-7, kAxes, opt);
  const vlm::VlmResult below = vlm::vlm_coefficients(sc, xi, k, -1e-7, kAxes, opt);
  for (std::size_t ia = 0; ia < kAxes.size(); ++ia) {
    for (int q = 0; q < 6; ++q) {
      const cplx c = at0.coefficients[ia][q];
      EXPECT_LT(rel(at2pi.coefficients[ia][q], c), 1e-12) << kNames[q];
      EXPECT_LT(rel(above.coefficients[ia][q], c), 1e-5) << kNames[q];
      EXPECT_LT(rel(below.coefficients[ia][q], c), 1e-5) << kNames[q];
    }
  }
  for (int r : {0, 1, 3, 5}) {
    const double beta = 2.0 * kPi * r / 8.0;
    const vlm::VlmResult p = vlm::vlm_coefficients(sc, xi, k, beta, kAxes, opt);
    const vlm::VlmResult m = vlm::vlm_coefficients(sc, -xi, k, -beta, kAxes, opt);
    for (std::size_t ia = 0; ia < kAxes.size(); ++ia)
      for (int q = 0; q < 6; ++q)
        EXPECT_LT(rel(m.coefficients[ia][q], p.coefficients[ia][q]), 1e-12)
            << kNames[q] << " r " << r;
  }
}

// Convergence study (documentation that can fail): the lattice error is c1 h + c2 h^2 + ...,
// so each Richardson column gains one order. Printed for the hardest frequency of the grid.
TEST(VlmClosedForms, RichardsonConvergenceStudy) {
  const double k = 3.0, a = 0.0;
  const vlm::CascadeKernel kernel(1.0, 0.0, 0.0, vlm::Blades::isolated);
  const vlm::WakeIntegral wake(kernel, k, 2.0);
  const vlm::Coefficients ex = isolated(k, a);
  const int levels = 7;
  std::vector<std::vector<vlm::Coefficients>> t(levels);
  std::printf(
      "isolated, k = 3: max relative error over the six coefficients\n"
      "   n    lattice   Richardson columns 1..\n");
  std::vector<double> col0;
  for (int l = 0; l < levels; ++l) {
    const int n = 8 << l;
    t[l].push_back(vlm::solve_lattice(kernel, wake, k, n, 1.0, {a})[0]);
    for (int j = 1; j <= l; ++j) {
      const double f = std::ldexp(1.0, j);
      vlm::Coefficients c;
      for (int q = 0; q < 6; ++q) c[q] = (f * t[l][j - 1][q] - t[l - 1][j - 1][q]) / (f - 1.0);
      t[l].push_back(c);
    }
    std::printf("%5d", n);
    for (int j = 0; j <= l; ++j) {
      double e = 0.0;
      for (int q = 0; q < 6; ++q) e = std::max(e, rel(t[l][j][q], ex[q]));
      if (j == 0) col0.push_back(e);
      std::printf("  %9.2e", e);
    }
    std::printf("\n");
  }
  // First order: halving h halves the error.
  for (int l = 3; l < levels; ++l) {
    EXPECT_GT(col0[l - 1] / col0[l], 1.9);
    EXPECT_LT(col0[l - 1] / col0[l], 2.1);
  }
  double e = 0.0;
  for (int q = 0; q < 6; ++q) e = std::max(e, rel(t[levels - 1][levels - 1][q], ex[q]));
  EXPECT_LT(e, 1e-10);
}

// The shipped extrapolation (8 .. 256 panels, h^1 .. h^5 removed) against a finer one (32 .. 1024
// panels) at the hardest point of the comparison grid (k = 3, closest blades, largest stagger;
// l_wa is small there, so its relative error is the largest).
TEST(VlmClosedForms, ShippedLevelsAgainstFinerLattice) {
  const double sc = 0.5, xi = 60.0 * kPi / 180.0, k = 3.0, beta = kPi;
  vlm::VlmOptions fine;
  fine.coarsest = 32;
  fine.levels = 6;
  const vlm::VlmResult shipped = vlm::vlm_coefficients(sc, xi, k, beta, kAxes);
  const vlm::VlmResult ref = vlm::vlm_coefficients(sc, xi, k, beta, kAxes, fine);
  EXPECT_LT(ref.error_estimate, 1e-9);
  double worst = 0.0;
  for (std::size_t ia = 0; ia < kAxes.size(); ++ia)
    for (int q = 0; q < 6; ++q)
      worst = std::max(worst, rel(shipped.coefficients[ia][q], ref.coefficients[ia][q]));
  std::printf("8..256 vs 32..1024 panels at k 3, s/c 0.5, xi 60, beta pi: %.2e (estimate %.2e)\n",
              worst, shipped.error_estimate);
  EXPECT_LT(worst, 5e-8);
  EXPECT_LT(worst, 3.0 * shipped.error_estimate);  // the estimate is not optimistic here
}

}  // namespace
