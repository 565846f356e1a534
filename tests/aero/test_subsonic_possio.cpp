// Issue 16's isolated-aerofoil limit: the tests' own converged solution of Possio's equation
// (possio_reference.hpp: physical-frame kernel with Hankel functions, Glauert modes, product
// integration) against Theodorsen / Sears at M -> 0, its spectral convergence, and the library's
// subsonic cascade at a large gap (docs/compressible.md §8: the interblade-phase average, which
// tends to the isolated plate like 1/gap; a single beta does only like gap^{-1/2}).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "bladerow/aero/subsonic_cascade.hpp"
#include "possio_reference.hpp"
#include "support/aero_reference.hpp"

namespace bladerow {
namespace {

using test::isolated_airfoil;
using test::max_relative_difference;
using test::possio_coefficients;

// M = 1e-6: the compressible corrections are ~M^2 ln M ~ 1e-11, so Possio's kernel must give
// Theodorsen (motion) and Sears (gust) to the discretisation error.
TEST(PossioReference, MachToZeroIsTheodorsenAndSears) {
  for (double k : {0.05, 0.5, 3.0}) {
    for (double a : {-0.5, 0.25}) {
      const AeroCoefficients c = possio_coefficients(1e-6, k, a, 16, 32, 24);
      EXPECT_LT(max_relative_difference(c, isolated_airfoil(k, a)), 1e-9) << "k=" << k;
    }
  }
}

// k -> 0: the pitching plate's lift tends to Prandtl-Glauert's 2 pi alpha / B (F = -pi k^2 l_ha),
// the difference O(k ln k): measured |F B / (2 pi) - 1| = 8.7e-3 (M 0.5) and 1.9e-2 (M 0.8) at
// k = 1e-3, 1.2e-3 and 2.5e-3 at k = 1e-4 (bound 4e-3).
TEST(PossioReference, SteadyLimitIsPrandtlGlauert) {
  for (double mach : {0.5, 0.8}) {
    const double k = 1e-4;
    const AeroCoefficients c = possio_coefficients(mach, k, 0.0, 16, 28, 24);
    const std::complex<double> lift = -M_PI * k * k * c.l_ha();
    EXPECT_LT(std::abs(lift / (2.0 * M_PI / std::sqrt(1.0 - mach * mach)) - 1.0), 4e-3);
  }
}

// Spectral convergence in the Glauert modes (the quadrature and s-integrals refined with them):
// 16 -> 32 modes agree to 1e-10 where the chord holds a few acoustic wavelengths (measured
// <= 1e-14 at M <= 0.7, k <= 3 and M = 0.9, k = 0.5; M = 0.9, k = 3 needs ~64 modes).
TEST(PossioReference, ConvergesInGlauertModes) {
  struct Case {
    double mach, k;
  };
  for (const Case& c : {Case{0.5, 3.0}, Case{0.7, 1.5}, Case{0.9, 0.5}}) {
    const AeroCoefficients lo = possio_coefficients(c.mach, c.k, 0.25, 20, 34, 26);
    const AeroCoefficients hi = possio_coefficients(c.mach, c.k, 0.25, 32, 52, 32);
    EXPECT_LT(max_relative_difference(lo, hi), 1e-10) << "M=" << c.mach << " k=" << c.k;
    // Compressibility matters here: Possio is far from Theodorsen (the test can fail).
    EXPECT_GT(max_relative_difference(hi, isolated_airfoil(c.k, 0.25)), 0.05);
  }
}

// (1/2 pi) int_0^{2 pi} l(beta) d beta = the reference blade's own-motion coefficient in the
// row (all other blades fixed). Between the two resonant angles l is analytic in the root of
// the distance to them (docs/compressible.md §3): Gauss-Legendre in x with
// beta = b1 + (b2 - b1) sin^2(pi (x + 1)/4) on each of the two arcs.
AeroCoefficients beta_average(const CascadeGeometry& g, double k, double mach, double a, int n) {
  const AcousticResonances res = acoustic_resonances(g, k, mach);
  const double ends[3] = {res.betas[0], res.betas[1], res.betas[0] + 2.0 * M_PI};
  const test::LogGauss q = test::log_gauss(n);
  AeroCoefficients sum;
  for (int p = 0; p < 2; ++p) {
    const double w = ends[p + 1] - ends[p];
    for (int j = 0; j < n; ++j) {
      const double u = M_PI / 2.0 * q.s[j];
      const double beta = ends[p] + w * std::sin(u) * std::sin(u);
      const double weight = q.w[j] * w * (M_PI / 2.0) * std::sin(2.0 * u) / (2.0 * M_PI);
      const AeroCoefficients c = subsonic_cascade_coefficients(g, k, beta, a, mach);
      sum.motion += weight * c.motion;
      sum.wake += weight * c.wake;
    }
  }
  return sum;
}

// The library's cascade at a large gap against Possio. The phase average tends to the isolated
// plate like C / (s/c), C oscillating with the gap (waves reflected by the other blades); measured
// on these cases over s/c = 4 ... 64: C <= 0.10, 0.046, 0.028 (docs/compressible.md §8),
// bound 0.15. At s/c = 32 that is 5e-3, 15 to 200 times below the compressible effect
// (|Possio - Theodorsen|), so a wrong isolated kernel of the library fails it.
TEST(SubsonicCascade, PhaseAverageTendsToPossioLikeOneOverGap) {
  struct Case {
    double mach, k, stagger_deg;
  };
  const double gap = 32.0, a = 0.25;
  for (const Case& c : {Case{0.5, 0.5, 0.0}, Case{0.8, 0.3, 45.0}, Case{0.9, 0.2, 60.0}}) {
    const AeroCoefficients possio = possio_coefficients(c.mach, c.k, a, 20, 34, 26);
    CascadeGeometry g;
    g.gap_chord = gap;
    g.stagger = c.stagger_deg * M_PI / 180.0;
    const AeroCoefficients avg = beta_average(g, c.k, c.mach, a, 12);
    const double e = max_relative_difference(avg, possio);
    EXPECT_LT(e * gap, 0.15) << "M=" << c.mach << " k=" << c.k << " e=" << e;
    EXPECT_GT(max_relative_difference(possio, isolated_airfoil(c.k, a)), 10.0 * 0.15 / gap);
  }
}

// The issue grid at s/c = 64 (docs/compressible.md §8; ~2 min, run with
// --gtest_also_run_disabled_tests): M 0.1-0.9 x k 0.05-3 x stagger 0 / 45 deg, 40 cases.
// Measured err (s/c) <= 2.7 unstaggered (pre-asymptotic, §8) and <= 0.11 at 45 deg.
TEST(SubsonicCascade, DISABLED_PhaseAverageOnTheIssueGrid) {
  const double gap = 64.0, a = 0.25;
  for (double mach : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    for (double k : {0.05, 0.3, 1.0, 3.0}) {
      // Modes: ~3 per unit of the fastest chordwise wavenumber k (1 + M) / B^2 (converged to
      // ~1e-14 against 4/3 as many on this grid).
      const int n = (20 + static_cast<int>(3.0 * k * (1.0 + mach) / (1.0 - mach * mach))) * 4 / 3;
      const AeroCoefficients possio = possio_coefficients(mach, k, a, n, n + n / 2 + 4, 16 + n / 2);
      for (double stagger_deg : {0.0, 45.0}) {
        CascadeGeometry g;
        g.gap_chord = gap;
        g.stagger = stagger_deg * M_PI / 180.0;
        const double e = max_relative_difference(beta_average(g, k, mach, a, 20), possio);
        std::printf("M=%.1f k=%.2f xi=%2.0f  |average - Possio| %.2e (x s/c %.3f)\n", mach, k,
                    stagger_deg, e, e * gap);
        EXPECT_LT(e * gap, stagger_deg > 0.0 ? 0.15 : 3.0);
      }
    }
  }
}

}  // namespace
}  // namespace bladerow
