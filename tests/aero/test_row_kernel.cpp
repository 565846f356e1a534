// The vortex-row kernel against direct sums over blades.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/gauss_legendre.hpp"
#include "aero/row_kernel.hpp"

namespace bladerow::detail {
namespace {

// dK/dDelta by direct, absolutely convergent summation over blades n = -N..N of the derivative
// of a single clockwise vortex's upwash -Re_s[1/(2 pi (Delta - n d))], phase e^{i n beta}:
//   d/dDelta (-Re_s[1/(2pi w)]) = Re_s[1/(2 pi w^2)],  w = Delta - n d.
cdouble kernel_derivative_by_sum(double delta, double s, double xi, double beta, int N) {
  const cdouble d = s * cdouble(std::sin(xi), std::cos(xi));
  cdouble sum = 0.0;
  for (int n = -N; n <= N; ++n) {
    const cdouble w = delta - static_cast<double>(n) * d;
    const double re = (1.0 / (w * w)).real() / (2.0 * M_PI);  // spatial real part
    sum += std::exp(cdouble(0.0, n * beta)) * re;
  }
  return sum;
}

TEST(RowKernel, DerivativeMatchesDirectSum) {
  for (double s : {1.0, 1.068, 4.0}) {
    for (double xi : {0.0, 0.6, -0.97}) {
      for (double beta : {0.0, 0.4, 3.0, 6.2}) {
        const RowKernel K(s, xi, beta);
        for (double delta : {-1.7, -0.3, 0.45, 1.9}) {
          const double h = 1e-4;
          const cdouble fd = (K.full(delta + h) - K.full(delta - h)) / (2 * h);
          const cdouble ref = kernel_derivative_by_sum(delta, s, xi, beta, 200000);
          // Truncation of the sum at |n| = N leaves ~1/(pi N s^2); the difference step ~1e-8.
          EXPECT_LT(std::abs(fd - ref), 1e-5 * std::max(1.0, std::abs(ref)))
              << "s=" << s << " xi=" << xi << " beta=" << beta << " delta=" << delta;
        }
      }
    }
  }
}

// K + 1/(2 pi Delta) from the closed form of f in long double (as in the header).
cdouble regular_long_double(double delta_d, double s, double xi, double beta) {
  using cl = std::complex<long double>;
  const long double pi = 3.141592653589793238462643383279502884L, delta = delta_d;
  const cl I(0.0L, 1.0L);
  auto f = [&](cl z) {
    if (z.imag() >= 0)
      return -2.0L * pi * I * std::exp(I * (long double)beta * z) /
             (1.0L - std::exp(2.0L * pi * I * z));
    return 2.0L * pi * I * std::exp(I * ((long double)beta - 2.0L * pi) * z) /
           (1.0L - std::exp(-2.0L * pi * I * z));
  };
  const cl d = (long double)s * cl(std::sin((long double)xi), std::cos((long double)xi));
  const cl k = -(f(delta / d) / d + f(delta / std::conj(d)) / std::conj(d)) / (4.0L * pi) +
               1.0L / (2.0L * pi * delta);
  return {static_cast<double>(k.real()), static_cast<double>(k.imag())};
}

TEST(RowKernel, RegularPartIsKernelMinusIsolatedVortexAndSmoothAtZero) {
  const RowKernel K(1.068, 0.97, 0.8);
  for (double delta : {-1.5, -0.6, 0.3, 1.2}) {
    EXPECT_LT(std::abs(K.regular(delta) - (K.full(delta) + 1.0 / (2 * M_PI * delta))), 1e-13);
  }
  // Inside the Taylor-series region (|Delta|/s < 0.1) against the closed form minus the pole
  // evaluated in long double.
  for (double delta : {-0.11, -0.1, -0.05, 0.02, 0.09, 0.107, 0.11, 0.26}) {
    EXPECT_LT(std::abs(K.regular(delta) - regular_long_double(delta, 1.068, 0.97, 0.8)), 3e-15)
        << delta;
  }
  const cdouble k0 = K.regular(0.0);
  EXPECT_LT(std::abs(K.regular(1e-7) - k0), 1e-6);
  EXPECT_LT(std::abs(K.regular(-1e-7) - k0), 1e-6);
}

TEST(RowKernel, PeriodicInBeta) {
  const RowKernel a(1.0, 0.3, 0.9), b(1.0, 0.3, 0.9 + 2 * M_PI), c(1.0, 0.3, 0.9 - 4 * M_PI);
  for (double delta : {-1.0, 0.5}) {
    EXPECT_LT(std::abs(a.full(delta) - b.full(delta)), 1e-13);
    EXPECT_LT(std::abs(a.full(delta) - c.full(delta)), 1e-13);
  }
}

// The far-field integral (series + E1 tail, to -infinity) must be consistent with direct
// quadrature of the closed-form regular kernel between two cut points.
TEST(RowKernel, FarUpstreamIntegralConsistentWithQuadrature) {
  for (double beta : {0.0, 0.2, 2.5}) {
    for (double k : {0.05, 0.642, 3.0}) {
      const RowKernel K(1.068, 0.97, beta);
      const double xs = 0.3;
      const double X1 = -3.0, X2 = -9.0;
      const QuadratureRule& gl = gauss_legendre(40);
      cdouble direct = 0.0;
      const int panels = 24;
      const double h = (X1 - X2) / panels;
      for (int p = 0; p < panels; ++p) {
        for (int i = 0; i < 40; ++i) {
          const double x = X2 + h * (p + 0.5 * (gl.nodes[i] + 1.0));
          direct += 0.5 * h * gl.weights[i] * std::exp(cdouble(0.0, k * x)) * K.regular(x - xs);
        }
      }
      const cdouble diff = K.far_upstream_integral(X1, xs, k) - K.far_upstream_integral(X2, xs, k);
      EXPECT_LT(std::abs(diff - direct), 1e-12) << "beta=" << beta << " k=" << k;
    }
  }
}

}  // namespace
}  // namespace bladerow::detail
