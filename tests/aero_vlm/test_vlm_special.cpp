// Checks of the vortex-lattice reference's own special functions (vlm_special.hpp): the
// exponential integral, the phase-shifted row sum f(z), Gauss-Legendre, Theodorsen/Sears.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "vlm_kernel.hpp"
#include "vlm_special.hpp"

namespace {

using vlm::cplx;
constexpr double kPi = 3.14159265358979323846;
const cplx kI{0.0, 1.0};

// E1(iy) = e^{-iy} int_0^inf e^{-t}/(t + iy) dt (|arg z| < pi), by composite Gauss-Legendre:
// an independent representation (no series, no continued fraction).
cplx e1_by_quadrature(double y) {
  std::vector<double> x, w;
  vlm::gauss_legendre(20, x, w);
  const cplx z{0.0, y};
  cplx sum{0.0, 0.0};
  auto panel = [&](double a, double b) {
    const double hl = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double t = mid + hl * x[j];
      sum += hl * w[j] * std::exp(-t) / (t + z);
    }
  };
  double a = std::min(y, 0.5);
  panel(0.0, a);
  while (a < 60.0) {
    const double b = std::min(2.0 * a, a + 1.0);
    panel(a, b);
    a = b;
  }
  return std::exp(-z) * sum;
}

TEST(VlmSpecial, ExpIntegralImaginaryArgument) {
  // Both branches (series |z| <= 2, continued fraction beyond) and across the switch.
  for (double y : {1e-3, 0.01, 0.1, 0.5, 1.0, 1.999, 2.0, 2.001, 3.0, 5.0, 12.0, 30.0, 1e3}) {
    const cplx e = vlm::exp_integral_e1({0.0, y});
    const cplx q = e1_by_quadrature(y);
    EXPECT_LT(std::abs(e - q), 1e-13 * std::abs(q)) << "y = " << y;
  }
  // Classical values: E1(ix) = -Ci(x) + i (Si(x) - pi/2); Ci(1) = 0.337403922900968...,
  // Si(1) = 0.946083070367183...
  const cplx e1 = vlm::exp_integral_e1({0.0, 1.0});
  EXPECT_NEAR(e1.real(), -0.337403922900968, 1e-14);
  EXPECT_NEAR(e1.imag(), 0.946083070367183 - 0.5 * kPi, 1e-14);
}

TEST(VlmSpecial, ExpIntegralRealArgument) {
  // E1(1) = 0.219383934395520..., E1(5) = 0.001148295591275...
  EXPECT_NEAR(vlm::exp_integral_e1({1.0, 0.0}).real(), 0.219383934395520, 1e-14);
  EXPECT_NEAR(vlm::exp_integral_e1({5.0, 0.0}).real(), 0.001148295591275, 1e-15);
}

TEST(VlmSpecial, Expm1) {
  for (cplx w : {cplx{1e-9, 2e-9}, cplx{0.1, -0.3}, cplx{0.0, 0.49}, cplx{0.7, 0.2}}) {
    // e^w - 1 = 2 i e^{w/2} sin(w/(2i)): no cancellation.
    const cplx ref = 2.0 * kI * std::exp(0.5 * w) * std::sin(w / (2.0 * kI));
    EXPECT_LT(std::abs(vlm::expm1(w) - ref), 1e-15 * std::abs(ref)) << w;
  }
}

// Symmetric partial sum sum_{n=-N}^{N} e^{i n beta}/(z - n).
cplx symmetric_partial_sum(cplx z, double beta, int N) {
  cplx s = 1.0 / z;
  for (int n = N; n >= 1; --n)  // small terms first
    s += std::exp(kI * (n * beta)) / (z - static_cast<double>(n)) +
         std::exp(-kI * (n * beta)) / (z + static_cast<double>(n));
  return s;
}

TEST(VlmSpecial, RowSumMatchesLongPartialSum) {
  const int N = 400000;
  const std::vector<cplx> zs = {{0.3, 0.2}, {-0.7, -0.45}, {2.2, 0.05}, {0.1, -1.3}, {0.5, 0.0}};
  for (int r = 1; r < 8; ++r) {
    const double beta = 2.0 * kPi * r / 8.0;
    for (const cplx z : zs) {
      const cplx f = vlm::row_sum(z, beta);
      // The symmetric sum converges like 1/N (bounded partial sums of e^{i n beta}):
      // tail <= ~ 2 / (N |sin(beta/2)|) for |z| << N.
      const double tail = 4.0 / (N * std::abs(std::sin(0.5 * beta)));
      EXPECT_LT(std::abs(f - symmetric_partial_sum(z, beta, N)), tail)
          << "beta = " << beta << " z = " << z;
      // Accelerated: pair n and -n and subtract sum_{n>=1} sin(n beta)/n = (pi - beta)/2
      // (0 < beta < 2 pi); the remainder converges like 1/N^2.
      cplx acc = 1.0 / z - kI * (kPi - beta);
      for (int n = 20000; n >= 1; --n) {
        const double c = std::cos(n * beta), s = std::sin(n * beta);
        acc +=
            (2.0 * z * c) / (z * z - static_cast<double>(n) * n) +
            2.0 * kI * s * z * z / (static_cast<double>(n) * (z * z - static_cast<double>(n) * n));
      }
      EXPECT_LT(std::abs(f - acc), 1e-7) << "beta = " << beta << " z = " << z;
      // Any representative of beta mod 2 pi.
      EXPECT_LT(std::abs(vlm::row_sum(z, beta - 2.0 * kPi) - f), 1e-12 * std::abs(f));
    }
  }
  // beta = 0: the formula is the beta -> 0+ limit, pi cot(pi z) - pi i; the symmetric sum is
  // pi cot(pi z) (absolutely convergent when paired; the tail sum_{n>N} 2z/(z^2 - n^2) is
  // -2z/(N + 1/2) + O(|z|^3/N^3, |z|/N^3)).
  const int M = 20000;
  for (const cplx z : zs) {
    cplx sym = 1.0 / z - 2.0 * z / (M + 0.5);
    for (int n = M; n >= 1; --n) sym += 2.0 * z / (z * z - static_cast<double>(n) * n);
    EXPECT_LT(std::abs(vlm::row_sum(z, 0.0) + kI * kPi - sym), 1e-10) << z;
    EXPECT_LT(std::abs(kPi * std::cos(kPi * z) / std::sin(kPi * z) - sym), 1e-10) << z;
  }
}

TEST(VlmSpecial, RowSumRegularPart) {
  for (int r = 0; r < 8; ++r) {
    const double beta = 2.0 * kPi * r / 8.0;
    // Away from 0 both forms agree; across the switch |z| = 0.25 it is continuous.
    for (const cplx z : {cplx{0.2, 0.1}, cplx{0.0, 0.2499999}, cplx{0.0, 0.2500001},
                         cplx{-0.1, -0.22}, cplx{0.4, 0.3}}) {
      const cplx ref = vlm::row_sum(z, beta) - 1.0 / z;
      EXPECT_LT(std::abs(vlm::row_sum_regular(z, beta) - ref), 1e-13) << beta << " " << z;
    }
    // At z -> 0: f - 1/z -> sum_{n != 0} e^{i n beta}/(-n) = -2i sum sin(n beta)/n
    //   = -i (pi - beta) for beta in (0, 2 pi), and -i pi for the beta -> 0+ form.
    const double limit = r == 0 ? -kPi : -(kPi - beta);
    const cplx at0 = vlm::row_sum_regular(cplx{1e-12, 0.0}, beta);
    EXPECT_NEAR(at0.real(), 0.0, 1e-9) << beta;
    EXPECT_NEAR(at0.imag(), limit, 1e-9) << beta;
  }
}

TEST(VlmSpecial, GaussLegendreIsExactForPolynomials) {
  for (int n : {1, 2, 5, 16, 33}) {
    std::vector<double> x, w;
    vlm::gauss_legendre(n, x, w);
    for (int p = 0; p <= 2 * n - 1; ++p) {
      double s = 0.0;
      for (int j = 0; j < n; ++j) s += w[j] * std::pow(x[j], p);
      const double exact = (p % 2 == 1) ? 0.0 : 2.0 / (p + 1);
      EXPECT_NEAR(s, exact, 1e-14) << "n = " << n << " p = " << p;
    }
  }
}

TEST(VlmSpecial, TheodorsenAndSears) {
  // C(k) tabulated values (Bisplinghoff, Ashley & Halfman): C(0.5) = 0.5979 - 0.1507i,
  // C(1) = 0.5394 - 0.1003i; C -> 1 as k -> 0 and 1/2 as k -> inf.
  EXPECT_NEAR(vlm::theodorsen(0.5).real(), 0.5979, 1e-4);
  EXPECT_NEAR(vlm::theodorsen(0.5).imag(), -0.1507, 1e-4);
  EXPECT_NEAR(vlm::theodorsen(1.0).real(), 0.5394, 1e-4);
  EXPECT_NEAR(vlm::theodorsen(1.0).imag(), -0.1003, 1e-4);
  EXPECT_LT(std::abs(vlm::theodorsen(1e-6) - 1.0), 1e-4);
  EXPECT_LT(std::abs(vlm::theodorsen(1e4) - 0.5), 1e-4);
  EXPECT_LT(std::abs(vlm::sears(1e-6) - 1.0), 1e-4);
}

}  // namespace
