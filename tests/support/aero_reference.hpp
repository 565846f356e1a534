#pragma once
// Independent closed forms for the tests: Theodorsen (motion) and Sears (gust) for an isolated
// flat plate, in the coefficient convention of bladerow/aero/coefficients.hpp.
#include <cmath>
#include <complex>

#include "bladerow/aero/coefficients.hpp"

namespace bladerow::test {

inline std::complex<double> theodorsen(double k) {
  // C(k) = H1^(2)(k) / (H1^(2)(k) + i H0^(2)(k)), H^(2) = J - iY.
  const std::complex<double> H1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  const std::complex<double> H0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  return H1 / (H1 + std::complex<double>(0.0, 1.0) * H0);
}

inline std::complex<double> sears(double k) {
  const std::complex<double> I(0.0, 1.0);
  const double J0 = std::cyl_bessel_j(0.0, k), J1 = std::cyl_bessel_j(1.0, k);
  return (J0 - I * J1) * theodorsen(k) + I * J1;
}

/// Typical-section coefficients (Theodorsen 1935 / Bisplinghoff-Ashley-Halfman) about axis a.
inline AeroCoefficients isolated_airfoil(double k, double a) {
  const std::complex<double> I(0.0, 1.0), C = theodorsen(k), S = sears(k);
  AeroCoefficients c;
  c.motion(0, 0) = 1.0 - 2.0 * I * C / k;
  c.motion(0, 1) = -a - I / k - 2.0 * C / (k * k) - 2.0 * I * C * (0.5 - a) / k;
  c.motion(1, 0) = -a + 2.0 * I * C * (0.5 + a) / k;
  c.motion(1, 1) = 0.125 + a * a - I * (0.5 - a) / k + 2.0 * C * (0.5 + a) / (k * k) +
                   2.0 * I * C * (0.5 + a) * (0.5 - a) / k;
  c.wake(0) = -2.0 * S / (k * k);
  c.wake(1) = 2.0 * S * (0.5 + a) / (k * k);
  return c;
}

/// Largest relative difference over the six coefficients, |x - ref| / max(|ref|, floor), the
/// floor 1e-3 times the largest |ref| (a coefficient can vanish: l_wa = 0 for a = -1/2).
inline double max_relative_difference(const AeroCoefficients& x, const AeroCoefficients& ref) {
  const double floor =
      1e-3 * std::max(ref.motion.cwiseAbs().maxCoeff(), ref.wake.cwiseAbs().maxCoeff());
  double e = 0.0;
  auto upd = [&](std::complex<double> a, std::complex<double> b) {
    e = std::max(e, std::abs(a - b) / std::max(std::abs(b), floor));
  };
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) upd(x.motion(i, j), ref.motion(i, j));
    upd(x.wake(i), ref.wake(i));
  }
  return e;
}

}  // namespace bladerow::test
