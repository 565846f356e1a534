// Isolated-airfoil limit: a very wide cascade must reproduce Theodorsen and Sears.
#include <gtest/gtest.h>

#include <cmath>

#include "bladerow/aero/whitehead.hpp"
#include "support/aero_reference.hpp"

namespace bladerow {
namespace {

using test::isolated_airfoil;
using test::max_relative_difference;

const double kFrequencies[] = {0.01, 0.1, 0.5, 1.0, 2.0, 5.0};

// At s/c = 1e5 the neighbours' interference is ~1e-9 relative for every k of the list.
TEST(IsolatedLimit, MatchesTheodorsenAndSearsAtVeryWideGap) {
  for (double k : kFrequencies) {
    for (double a : {-0.5, 0.0, 0.4}) {
      const auto c = cascade_coefficients({1e5, 0.0}, k, 0.7, a);
      EXPECT_LT(max_relative_difference(c, isolated_airfoil(k, a)), 1e-7)
          << "k=" << k << " a=" << a;
    }
  }
}

// At s/c = 1000 the cascade is not yet isolated for small k: the neighbours (their bound
// vortex and the first wavelength of their wake, a dipole of moment ~ Gamma/k) change the
// coefficients by ~ (c/s)^2 / k. Check the 1e-6 match where the physics allows it (k >= 0.5), and
// that what remains for smaller k is exactly that (c/s)^2 interference: halving the gap's
// inverse quarters the difference, and Richardson extrapolation in (c/s)^2 recovers the limit.
TEST(IsolatedLimit, GapOfThousandChords) {
  for (double k : kFrequencies) {
    for (double beta : {0.0, 0.7, M_PI}) {
      const double a = 0.25;
      const auto ref = isolated_airfoil(k, a);
      const auto c1 = cascade_coefficients({1000.0, 0.0}, k, beta, a);
      const auto c2 = cascade_coefficients({2000.0, 0.0}, k, beta, a);
      const double e1 = max_relative_difference(c1, ref);
      const double e2 = max_relative_difference(c2, ref);
      if (k >= 0.5) {
        EXPECT_LT(e1, 1e-6) << "k=" << k << " beta=" << beta;
      }
      EXPECT_NEAR(e1 / e2, 4.0, 0.2) << "k=" << k << " beta=" << beta;
      AeroCoefficients extrapolated;
      extrapolated.motion = (4.0 * c2.motion - c1.motion) / 3.0;
      extrapolated.wake = (4.0 * c2.wake - c1.wake) / 3.0;
      EXPECT_LT(max_relative_difference(extrapolated, ref), 1e-6) << "k=" << k << " beta=" << beta;
    }
  }
}

}  // namespace
}  // namespace bladerow
