// E1 of imaginary argument against an independent quadrature and tabulated Si/Ci values.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/exp_integral.hpp"
#include "aero/gauss_legendre.hpp"

namespace bladerow::detail {
namespace {

// E1(z) = e^{-z} int_0^inf e^{-s}/(z + s) ds for |arg z| < pi (A&S 5.1.28 form), by composite
// Gauss-Legendre on [0, 60] with small panels near s = 0 (where 1/(iy + s) varies on scale y).
std::complex<double> e1_by_quadrature(double y) {
  const QuadratureRule& gl = gauss_legendre(20);
  std::complex<double> sum = 0.0;
  double a = 0.0;
  double h = std::min(0.05, y / 4.0);
  while (a < 60.0) {
    const double b = std::min(60.0, a + h);
    for (int i = 0; i < 20; ++i) {
      const double s = 0.5 * (a + b) + 0.5 * (b - a) * gl.nodes[i];
      sum += 0.5 * (b - a) * gl.weights[i] * std::exp(-s) / std::complex<double>(s, y);
    }
    a = b;
    h = std::min(2.0, h * 1.5);
  }
  return std::exp(std::complex<double>(0.0, -y)) * sum;
}

TEST(ExpIntegral, MatchesQuadrature) {
  for (double y : {1e-6, 1e-3, 0.1, 0.5, 1.0, 2.0, 3.9, 4.0, 4.1, 7.0, 20.0, 100.0, 1e4}) {
    const auto ref = e1_by_quadrature(y);
    EXPECT_LT(std::abs(exp_integral_e1_imag(y) - ref), 1e-13 * std::max(1.0, std::abs(ref)))
        << "y=" << y;
  }
}

TEST(ExpIntegral, TabulatedSineAndCosineIntegrals) {
  // A&S table 5.1: Si(1), Ci(1), Si(10), Ci(10). E1(iy) = -Ci(y) + i (Si(y) - pi/2).
  const auto e1 = exp_integral_e1_imag(1.0);
  EXPECT_NEAR(-e1.real(), 0.337403922900968, 1e-14);
  EXPECT_NEAR(e1.imag() + M_PI / 2, 0.946083070367183, 1e-14);
  const auto e10 = exp_integral_e1_imag(10.0);
  EXPECT_NEAR(-e10.real(), -0.0454564330044554, 1e-14);
  EXPECT_NEAR(e10.imag() + M_PI / 2, 1.658347594218874, 1e-14);
}

TEST(ExpIntegral, RejectsNonPositive) {
  EXPECT_THROW(exp_integral_e1_imag(0.0), std::invalid_argument);
  EXPECT_THROW(exp_integral_e1_imag(-1.0), std::invalid_argument);
  EXPECT_THROW(exp_integral_e1_imag(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow::detail
