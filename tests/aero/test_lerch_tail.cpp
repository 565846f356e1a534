// The closed-form tail of the subsonic kernel's far modes (lib/src/aero/lerch_tail.hpp): the
// zeta table against direct sums and closed forms, the Lerch expansion of
// F_j(w) = sum_i e^{(a+i) w}/(a+i)^j against the direct sum, the mode factor's u-series
// against the mode factor itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "aero/lerch_tail.hpp"

namespace bladerow {
namespace {

using cdouble = std::complex<double>;
constexpr double kEulerGamma = 0.57721566490153286061;

// sum_{i >= 0} (a + i)^{-s} directly to i < 2e4, the rest by its integral, half its first
// term and the first derivative term s x^{-s-1}/12 (the next, ~s^3 x^{-s-3}/720, < 1e-20 here).
double direct_zeta(int s, double a) {
  const int N = 20000;
  double sum = 0.0;
  for (int i = N - 1; i >= 0; --i) sum += std::pow(a + i, -s);
  const double x = a + N;
  return sum + std::pow(x, 1.0 - s) / (s - 1) + 0.5 * std::pow(x, -s) +
         s * std::pow(x, -s - 1.0) / 12.0;
}

TEST(LerchTail, ZetaTableEqualsDirectSumsAndClosedForms) {
  for (double a : {0.25, 0.5, 1.0, 1.7, 3.25, 19.4}) {
    const int m_lo = -3, m_hi = 22;
    std::vector<double> Z(m_hi - m_lo + 1);
    detail::lerch_zeta_table(a, m_lo, m_hi, Z.data());
    for (int s = 2; s <= m_hi; ++s) {
      const double ref = direct_zeta(s, a);
      EXPECT_LT(std::abs(Z[s - m_lo] - ref), 2e-15 * ref) << a << " " << s;
    }
    // zeta(-k, a) = -B_{k+1}(a)/(k+1), Z_1 = -psi(a)
    const double B1 = a - 0.5, B2 = a * a - a + 1.0 / 6.0, B3 = a * a * a - 1.5 * a * a + 0.5 * a;
    const double B4 = a * a * a * a - 2 * a * a * a + a * a - 1.0 / 30.0;
    const double ref[] = {-B4 / 4, -B3 / 3, -B2 / 2, -B1};
    for (int m = -3; m <= 0; ++m) {
      EXPECT_LT(std::abs(Z[m - m_lo] - ref[m + 3]), 1e-14 * std::max(1.0, std::abs(ref[m + 3])))
          << a << " " << m;
    }
    // psi(1) = -gamma, psi(1/2) = -gamma - 2 ln 2
    if (a == 1.0) {
      EXPECT_NEAR(-Z[1 - m_lo], -kEulerGamma, 1e-15);
    }
    if (a == 0.5) {
      EXPECT_NEAR(-Z[1 - m_lo], -kEulerGamma - 2.0 * std::log(2.0), 1e-15);
    }
  }
  EXPECT_NEAR(detail::digamma(3.25) - detail::digamma(0.25), 1 / 0.25 + 1 / 1.25 + 1 / 2.25, 1e-14);
}

// F_j(w), j = 0 .. J, directly, until the terms are below 1e-20 of the first.
std::vector<cdouble> direct_F(int J, double a, cdouble w) {
  std::vector<cdouble> F(J + 1, 0.0);
  for (long i = 0;; ++i) {
    cdouble term = std::exp((a + i) * w);
    const double inv = 1.0 / (a + i);
    for (int j = 0; j <= J; ++j, term *= inv) F[j] += term;
    if (std::exp(i * w.real()) < 1e-20) break;
  }
  return F;
}

// Sum_j b_j F_j(w) through lerch_tail and the zeta table, for unit b = e_j and a mixed b, at
// |w| from 1.3e-3 (tens of thousands of terms) to the kernel's limits |w| <= 2, a |w| <= 3
// (subsonic_kernel.cpp, kTailW and kTailTau).
TEST(LerchTail, ClosedFormEqualsDirectSum) {
  const int J = 20, n_neg = 40;
  struct P {
    double a;
    cdouble w;
  };
  const P ps[] = {{0.25, {-2e-3, 1e-3}},   {1.0, {-0.01, -0.03}}, {3.7, {-0.2, 0.45}},
                  {0.4, {-0.3, -1.5}},     {1.2, {-1.1, 1.2}},    {19.0, {-0.02, 0.1}},
                  {0.3, {-5e-4, -1.2e-3}}, {2.0, {-0.9, 0.1}},    {2.0, {-1.2, 0.9}},
                  {1.0, {-0.8, -1.8}},     {1.5, {-1.0, 1.7}}};
  for (const P& p : ps) {
    std::vector<double> Z(n_neg + J + 1);
    detail::lerch_zeta_table(p.a, -n_neg, J, Z.data());
    const std::vector<cdouble> F = direct_F(J, p.a, p.w);
    std::vector<cdouble> mixed(J + 1);
    for (int j = 0; j <= J; ++j) mixed[j] = cdouble(std::pow(0.3, j), -0.1 * j * std::pow(0.2, j));
    for (int unit : {0, 1, 2, 5, 20, -1}) {
      std::vector<cdouble> b(J + 1, 0.0);
      if (unit >= 0) b[unit] = 1.0;
      if (unit < 0) b = mixed;
      cdouble ref(0.0);
      double scale = 0.0;
      for (int j = 0; j <= J; ++j) {
        ref += b[j] * F[j];
        scale = std::max(scale, std::abs(b[j] * F[j]));
      }
      const detail::LerchTail tail = detail::lerch_tail(b.data(), J, p.w, n_neg);
      const cdouble got = detail::lerch_tail_value(tail, Z.data(), -n_neg);
      EXPECT_LT(std::abs(got - ref), 1e-13 * scale) << p.a << " " << p.w << " " << unit;
    }
  }
}

// sum_j X_j(z) u^j against the mode factor at |sigma| = 1/u from 8 kappa to 100 kappa.
TEST(LerchTail, FactorSeriesEqualsModeFactor) {
  const int J = 20;
  for (double kappa : {0.005, 1.37, 14.2}) {
    for (double xi : {0.0, 0.6, 1.3}) {
      const double c = std::cos(xi), n = std::sin(xi);
      for (double z : {1e-4, 0.03, std::min(2.0, 2.0 / (9.0 * kappa))}) {
        for (double ssg : {1.0, -1.0}) {
          cdouble X[J + 1];
          detail::far_factor_series(kappa, c, n, z, ssg, J, X);
          for (double rho : {8.0, 20.0, 100.0}) {
            const double as = rho * kappa, u = 1.0 / as;
            const double g = std::sqrt((as - kappa) * (as + kappa)),
                         delta = kappa * kappa / (as + g);
            const double dN = -delta * (c * c * as / g + n * n);
            const cdouble PQ(dN + as * (n * n - c * c), ssg * 2.0 * as * n * c);
            const cdouble ref = dN + std::expm1(delta * z) * PQ;
            cdouble got(0.0), up(1.0);
            for (int j = 0; j <= J; ++j, up *= u) got += X[j] * up;
            EXPECT_LT(std::abs(got - ref), 1e-14 * std::abs(ref))
                << kappa << " " << z << " " << rho;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace bladerow
