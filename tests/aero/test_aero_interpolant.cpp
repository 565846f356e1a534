// AeroInterpolant against direct evaluations (cascade_coefficients_all) at random k, its
// k-derivative against Richardson-extrapolated central differences of direct evaluations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/aero/whitehead.hpp"

namespace bladerow {
namespace {

const CascadeGeometry kRotor12{0.534, 55.6 * M_PI / 180.0};

std::vector<std::complex<double>> flat(const AeroCoefficients& c) {
  return {c.motion(0, 0), c.motion(0, 1), c.motion(1, 0), c.motion(1, 1), c.wake(0), c.wake(1)};
}

// The interpolant's norm: max over the 12 real numbers of |x - ref|, over r's table magnitude
// max |ref| (complex modulus over the 6 coefficients); the largest over r.
double table_error(const std::vector<AeroCoefficients>& x,
                   const std::vector<AeroCoefficients>& ref) {
  double worst = 0.0;
  for (std::size_t r = 0; r < ref.size(); ++r) {
    const auto a = flat(x[r]), b = flat(ref[r]);
    double diff = 0.0, scale = 0.0;
    for (int i = 0; i < 6; ++i) {
      diff = std::max(
          {diff, std::abs(a[i].real() - b[i].real()), std::abs(a[i].imag() - b[i].imag())});
      scale = std::max(scale, std::abs(b[i]));
    }
    worst = std::max(worst, diff / scale);
  }
  return worst;
}

struct Case {
  const char* name;
  CascadeGeometry geometry;
  int blades;
  double axis;  ///< elastic axis a
  double k_min, k_max;
};

class AeroInterpolantAccuracy : public ::testing::TestWithParam<Case> {};

TEST_P(AeroInterpolantAccuracy, MatchesDirectEvaluationAtRandomK) {
  const Case& c = GetParam();
  const AeroInterpolantOptions options;  // tolerance 1e-10
  const AeroInterpolant interp(c.geometry, c.blades, c.axis, c.k_min, c.k_max, {}, options);
  EXPECT_TRUE(interp.converged());
  EXPECT_LE(interp.error_estimate(), options.tolerance);

  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(std::log(c.k_min), std::log(c.k_max));
  std::vector<double> ks = {c.k_min,         c.k_min * (1 + 1e-12), c.k_min * 1.001,
                            c.k_max * 0.999, c.k_max * (1 - 1e-12), c.k_max};
  for (int i = 0; i < 24; ++i) ks.push_back(std::exp(u(rng)));
  double worst = 0.0;
  for (double k : ks) {
    const AeroTable t = interp.table(k);
    ASSERT_EQ(t.size(), c.blades);
    EXPECT_EQ(t.elastic_axis, c.axis);
    const double e =
        table_error(t.per_r, cascade_coefficients_all(c.geometry, k, c.blades, c.axis));
    worst = std::max(worst, e);
    EXPECT_LE(e, options.tolerance) << c.name << " k=" << k;
  }
  std::printf(
      "%s: N = %d, k in [%g, %g]: %d nodes, %d panel(s), degree <= %d, estimate %.2e, "
      "worst error at %zu random k %.2e\n",
      c.name, c.blades, c.k_min, c.k_max, interp.nodes(), interp.panels(), interp.max_degree(),
      interp.error_estimate(), ks.size(), worst);
}

INSTANTIATE_TEST_SUITE_P(
    Geometries, AeroInterpolantAccuracy,
    ::testing::Values(Case{"Rotor12", kRotor12, 56, 0.0, 0.05, 3.0},
                      Case{"Unstaggered_sc1", {1.0, 0.0}, 13, 0.3, 0.05, 3.0},
                      Case{"WideGap_sc10", {10.0, 30.0 * M_PI / 180.0}, 8, -0.25, 0.02, 2.0}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// The estimate is meant to track the interpolation error, not only to sit under a tolerance
// that rounding meets anyway: at a loose tolerance the accepted interpolant is of low degree,
// and its error at random k must not exceed the estimate.
TEST(AeroInterpolant, EstimateCoversErrorAtLooseTolerance) {
  AeroInterpolantOptions loose;
  loose.tolerance = 1e-4;
  const AeroInterpolant interp(kRotor12, 8, 0.0, 0.05, 3.0, {}, loose);
  EXPECT_TRUE(interp.converged());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(std::log(0.05), std::log(3.0));
  double worst = 0.0;
  for (int i = 0; i < 30; ++i) {
    const double k = std::exp(u(rng));
    worst = std::max(
        worst, table_error(interp.table(k).per_r, cascade_coefficients_all(kRotor12, k, 8, 0.0)));
  }
  std::printf("tolerance 1e-4: %d nodes, estimate %.2e, worst error %.2e\n", interp.nodes(),
              interp.error_estimate(), worst);
  EXPECT_LE(worst, interp.error_estimate());
  EXPECT_GT(worst, 1e-3 * interp.error_estimate());  // an estimate, not a vacuous bound
}

// d/dk against Richardson-extrapolated central differences of direct evaluations on the same
// discretisation (AeroOptions{38}: the interpolant's own modes, so that the direct function is
// smooth in k). Errors are relative to (r's table magnitude)/k, the size of dl/dk.
//  * Interpolant: the error of g is <= E S (E the estimate, S the table scale); differentiating
//    the degree-n series in tau multiplies it by at most n^2 (Markov), dtau/dt = 2/(t1 - t0),
//    and dl/dk = (dg/dt - 2 g)/k^3 adds 2: (2 n^2/(t1 - t0) + 2) E, with E floored at 1e-14
//    (the rounding level of the node values).
//  * Differences: R(h) = (4 D(h/2) - D(h))/3 with D the central difference; its error is
//    estimated by |R(h) - R(h/2)|, taken 4 times.
TEST(AeroInterpolant, DerivativeMatchesRichardsonDifferences) {
  const AeroOptions aero{38};
  const int N = 56;
  const double k_min = 0.05, k_max = 3.0;
  const AeroInterpolant interp(kRotor12, N, 0.1, k_min, k_max, aero);
  const double n = interp.max_degree(), width = std::log(k_max / k_min) / interp.panels();
  const double interp_bound =
      (2.0 * n * n / width + 2.0) * std::max(interp.error_estimate(), 1e-14);
  for (double k : {0.0613, 0.3, 0.642, 1.7, 2.93}) {
    auto direct = [&](double kk) { return cascade_coefficients_all(kRotor12, kk, N, 0.1, aero); };
    auto central = [&](double h) {
      const auto p = direct(k + h), m = direct(k - h);
      std::vector<AeroCoefficients> d(N);
      for (int r = 0; r < N; ++r) {
        d[r].motion = (p[r].motion - m[r].motion) / (2 * h);
        d[r].wake = (p[r].wake - m[r].wake) / (2 * h);
      }
      return d;
    };
    auto richardson = [&](double h) {
      const auto a = central(h), b = central(0.5 * h);
      std::vector<AeroCoefficients> d(N);
      for (int r = 0; r < N; ++r) {
        d[r].motion = (4.0 * b[r].motion - a[r].motion) / 3.0;
        d[r].wake = (4.0 * b[r].wake - a[r].wake) / 3.0;
      }
      return d;
    };
    const double h = 2e-3 * k;
    const auto r1 = richardson(h), r2 = richardson(0.5 * h);
    const auto table = direct(k);
    // Errors relative to |l|/k: scale the derivative tables by k and compare against l's scale.
    auto scaled = [&](std::vector<AeroCoefficients> d) {
      for (auto& c : d) {
        c.motion *= k;
        c.wake *= k;
      }
      return d;
    };
    auto relative = [&](const std::vector<AeroCoefficients>& x,
                        const std::vector<AeroCoefficients>& y) {
      // table_error's numerator with the scale of l (not of y).
      double worst = 0.0;
      for (int r = 0; r < N; ++r) {
        const auto a = flat(x[r]), b = flat(y[r]), l = flat(table[r]);
        double diff = 0.0, scale = 0.0;
        for (int i = 0; i < 6; ++i) {
          diff = std::max(
              {diff, std::abs(a[i].real() - b[i].real()), std::abs(a[i].imag() - b[i].imag())});
          scale = std::max(scale, std::abs(l[i]));
        }
        worst = std::max(worst, diff / scale);
      }
      return worst;
    };
    const double fd_error = relative(scaled(r1), scaled(r2));
    const double e = relative(scaled(interp.derivative(k).per_r), scaled(r2));
    const double bound = interp_bound + 4.0 * fd_error;
    std::printf(
        "k = %.4f: derivative error %.2e (bound %.2e: interpolant %.2e, differences %.2e)\n", k, e,
        bound, interp_bound, fd_error);
    EXPECT_LE(e, bound) << "k=" << k;
  }
}

TEST(AeroInterpolant, BudgetSpentIsAStatusNotAnError) {
  AeroInterpolantOptions tight;
  tight.max_nodes = 17;
  const AeroInterpolant interp(kRotor12, 4, 0.0, 0.05, 3.0, {}, tight);
  EXPECT_FALSE(interp.converged());
  EXPECT_EQ(interp.nodes(), 17);
  EXPECT_GT(interp.error_estimate(), tight.tolerance);
}

TEST(AeroInterpolant, AdapterAndRange) {
  const AeroInterpolant interp(kRotor12, 5, 0.2, 0.5, 1.0);
  const auto fn = interpolated_whitehead_aero(kRotor12, 5, 0.2, 0.5, 1.0);
  const AeroTable a = interp.table(0.77), b = fn(0.77);
  ASSERT_EQ(b.size(), 5);
  EXPECT_EQ(b.elastic_axis, 0.2);
  for (int r = 0; r < 5; ++r) {
    EXPECT_EQ(a.per_r[r].motion, b.per_r[r].motion);
    EXPECT_EQ(a.per_r[r].wake, b.per_r[r].wake);
  }
  EXPECT_THROW(interp.table(0.4999), std::invalid_argument);
  EXPECT_THROW(interp.table(1.0001), std::invalid_argument);
  EXPECT_THROW(interp.derivative(std::nan("")), std::invalid_argument);
  EXPECT_THROW(fn(2.0), std::invalid_argument);
  EXPECT_NO_THROW(interp.table(0.5));
  EXPECT_NO_THROW(interp.derivative(1.0));
}

TEST(AeroInterpolant, BadInputThrows) {
  EXPECT_THROW(AeroInterpolant(kRotor12, 0, 0.0, 0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(AeroInterpolant(kRotor12, 4, 0.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(AeroInterpolant(kRotor12, 4, 0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(AeroInterpolant(kRotor12, 4, 0.0, 0.1, INFINITY), std::invalid_argument);
  EXPECT_THROW(AeroInterpolant(kRotor12, 4, NAN, 0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(AeroInterpolant({-1.0, 0.0}, 4, 0.0, 0.1, 1.0), std::invalid_argument);
  AeroInterpolantOptions bad;
  bad.tolerance = 0.0;
  EXPECT_THROW(AeroInterpolant(kRotor12, 4, 0.0, 0.1, 1.0, {}, bad), std::invalid_argument);
  bad = {};
  bad.max_nodes = 3;
  EXPECT_THROW(AeroInterpolant(kRotor12, 4, 0.0, 0.1, 1.0, {}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
