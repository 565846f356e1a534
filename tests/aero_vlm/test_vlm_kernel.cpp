// Checks of the vortex-lattice reference's kernel and wake integral (vlm_kernel.hpp) against
// brute force: a direct sum over the blades' vortices, and direct quadrature of the wake.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "vlm_kernel.hpp"

namespace {

using vlm::cplx;
constexpr double kPi = 3.14159265358979323846;
const cplx kI{0.0, 1.0};

TEST(VlmKernel, IsolatedPartIsTheSingleVortex) {
  const vlm::CascadeKernel iso(1.0, 0.3, 0.7, vlm::Blades::isolated);
  for (double delta : {-1.5, -0.01, 0.02, 1.9}) {
    EXPECT_NEAR(std::abs(iso(delta) + 1.0 / (2.0 * kPi * delta)), 0.0, 1e-15);
    EXPECT_EQ(iso.regular(delta), cplx(0.0, 0.0));
  }
}

// Normal velocity of a unit clockwise vortex at z0, at the real point x: u - iv = i/(2 pi (x-z0)),
// so v = -Re(1/(2 pi (x - z0))) (linear in the strength, hence valid for complex amplitudes).
TEST(VlmKernel, MatchesDirectSumOverBlades) {
  const int N = 50000;
  for (double sc : {0.5, 2.0}) {
    for (double xi_deg : {0.0, 34.4, -60.0}) {
      const double xi = xi_deg * kPi / 180.0;
      const cplx d = 2.0 * sc * cplx{std::sin(xi), std::cos(xi)};  // blade n at n d
      for (int r : {1, 3, 4, 7}) {
        const double beta = 2.0 * kPi * r / 8.0;
        const vlm::CascadeKernel K(sc, xi, beta);
        for (double delta : {-1.9, -0.3, 0.05, 1.2}) {
          cplx direct = -1.0 / (2.0 * kPi * delta);
          for (int n = N; n >= 1; --n) {
            const cplx nd = static_cast<double>(n) * d;
            direct += -std::exp(kI * (n * beta)) * std::real(1.0 / (delta - nd)) / (2.0 * kPi);
            direct += -std::exp(-kI * (n * beta)) * std::real(1.0 / (delta + nd)) / (2.0 * kPi);
          }
          // Partial sums of e^{i n beta} are bounded: the tail is O(1/(N s~)).
          const double tail = 2.0 / (N * std::abs(std::sin(0.5 * beta)) * 2.0 * sc * kPi);
          EXPECT_LT(std::abs(K(delta) - direct), tail)
              << "s/c " << sc << " xi " << xi_deg << " beta " << beta << " delta " << delta;
        }
      }
    }
  }
}

// int_a^b g(x') dx' by composite 16-point Gauss-Legendre on panels of length <= panel.
template <class F>
cplx integrate(F g, double a, double b, double panel) {
  std::vector<double> x, w;
  vlm::gauss_legendre(16, x, w);
  const int np = static_cast<int>(std::ceil((b - a) / panel));
  const double hl = 0.5 * (b - a) / np;
  cplx s{0.0, 0.0};
  for (int p = np - 1; p >= 0; --p) {
    const double mid = a + (2 * p + 1) * hl;
    for (std::size_t j = 0; j < x.size(); ++j) s += hl * w[j] * g(mid + hl * x[j]);
  }
  return s;
}

// For 0 < beta < 2 pi the full kernel (blade 0 included) decays exponentially, like
// e^{-min(beta, 2 pi - beta) cos(xi) |Delta| / s~}, so the wake integral can be done by brute
// force: this checks the E1 part, the quadrature of K_row and the exponential-series tail.
TEST(VlmKernel, WakeIntegralMatchesBruteForce) {
  for (double sc : {0.5, 2.0}) {
    for (double xi_deg : {0.0, 60.0}) {
      const double xi = xi_deg * kPi / 180.0;
      for (int r : {1, 4, 7}) {
        const double beta = 2.0 * kPi * r / 8.0;
        const vlm::CascadeKernel K(sc, xi, beta);
        const double rate = std::min(beta, 2.0 * kPi - beta) * std::cos(xi) / (2.0 * sc);
        const double far = 1.0 + 40.0 / rate;
        for (double k : {0.05, 3.0}) {
          const vlm::WakeIntegral W(K, k);
          for (double x : {-0.9, 0.0, 0.8}) {
            auto g = [&](double xp) { return K(x - xp) * std::exp(-kI * k * (xp - 1.0)); };
            const cplx ref = integrate(g, 1.0, 1.5, 0.05) + integrate(g, 1.5, far, 0.25);
            EXPECT_LT(std::abs(W(x) - ref), 1e-11 * std::max(1.0, std::abs(ref)))
                << "s/c " << sc << " xi " << xi_deg << " beta " << beta << " k " << k << " x " << x
                << ": " << W(x) << " vs " << ref;
          }
        }
      }
    }
  }
}

// beta = 0: the in-phase row's far field tends to the constant K_inf = (cos xi + i sin xi)/(2 s~)
// as Delta -> -inf (for the beta -> 0+ form of f), exponentially fast. So in the Abel sense
//   W(x) = int_1^X (K - K_inf) e^{-ik(x'-1)} dx' + K_inf / (ik) + (exponentially small).
TEST(VlmKernel, InPhaseWakeIsTheAbelIntegral) {
  for (double sc : {0.5, 2.0}) {
    for (double xi_deg : {0.0, 34.4, -60.0}) {
      const double xi = xi_deg * kPi / 180.0;
      const vlm::CascadeKernel K(sc, xi, 0.0);
      const cplx kinf = cplx{std::cos(xi), std::sin(xi)} / (4.0 * sc);
      EXPECT_LT(std::abs(K(-1e4 * sc) - kinf), 1e-14) << xi_deg;
      const double far = 1.0 + 40.0 * 2.0 * sc / (2.0 * kPi * std::cos(xi));
      for (double k : {0.05, 0.642, 3.0}) {
        const vlm::WakeIntegral W(K, k);
        for (double x : {-0.9, 0.8}) {
          auto g = [&](double xp) { return (K(x - xp) - kinf) * std::exp(-kI * k * (xp - 1.0)); };
          const cplx ref =
              integrate(g, 1.0, 1.5, 0.05) + integrate(g, 1.5, far, 0.25) + kinf / (kI * k);
          EXPECT_LT(std::abs(W(x) - ref), 1e-11 * std::max(1.0, std::abs(ref)))
              << "s/c " << sc << " xi " << xi_deg << " k " << k << " x " << x;
        }
      }
    }
  }
}

// The cut X between quadrature and series, and the start x0, are internal: moving x0 changes W
// by exactly the integral over the strip.
TEST(VlmKernel, WakeIntegralIsAdditiveInItsStart) {
  for (int r : {0, 3}) {
    const double beta = 2.0 * kPi * r / 8.0;
    const vlm::CascadeKernel K(0.75, 34.4 * kPi / 180.0, beta);
    const double k = 1.2;
    const vlm::WakeIntegral W1(K, k, 1.0), W2(K, k, 2.0);
    for (double x : {-0.5, 0.9}) {
      auto g = [&](double xp) { return K(x - xp) * std::exp(-kI * k * (xp - 1.0)); };
      const cplx strip = integrate(g, 1.0, 1.2, 0.02) + integrate(g, 1.2, 2.0, 0.1);
      EXPECT_LT(std::abs(W1(x) - W2(x) - strip), 1e-12) << "beta " << beta << " x " << x;
    }
  }
}

// beta -> 0 from above is beta = 0; from below (beta -> 2 pi) K gains the constant -i sin(xi)/s~,
// so W gains -sin(xi)/(s~ k) (Abel): the constant drops out of the coefficients because the
// total circulation, bound + wake, is zero.
TEST(VlmKernel, WakeIntegralAtZeroPhaseFromBothSides) {
  const double sc = 1.0, xi = 34.4 * kPi / 180.0, k = 0.3, eps = 1e-9;
  const vlm::CascadeKernel K0(sc, xi, 0.0), Kp(sc, xi, eps), Km(sc, xi, -eps);
  const vlm::WakeIntegral W0(K0, k), Wp(Kp, k), Wm(Km, k);
  for (double x : {-0.7, 0.6}) {
    EXPECT_LT(std::abs(Wp(x) - W0(x)), 1e-7);
    EXPECT_LT(std::abs(Wm(x) - W0(x) + std::sin(xi) / (2.0 * sc * k)), 1e-7);
  }
}

}  // namespace
