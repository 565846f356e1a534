#include "vlm_special.hpp"

#include <cmath>
#include <stdexcept>

namespace vlm {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kEulerGamma = 0.57721566490153286061;
const cplx kI{0.0, 1.0};
}  // namespace

cplx exp_integral_e1(cplx z) {
  if (z == cplx{0.0, 0.0} || z.real() < 0.0)
    throw std::domain_error("vlm::exp_integral_e1: need Re z >= 0, z != 0");
  if (std::abs(z) <= 2.0) {
    // E1(z) = -gamma - log z - sum_{n>=1} (-z)^n / (n n!)
    cplx term{1.0, 0.0};  // (-z)^n / n!
    cplx sum{0.0, 0.0};
    for (int n = 1; n < 200; ++n) {
      term *= -z / static_cast<double>(n);
      const cplx add = term / static_cast<double>(n);
      sum += add;
      if (std::abs(add) < 1e-18 * std::abs(sum)) break;
    }
    return -kEulerGamma - std::log(z) - sum;
  }
  // E1(z) = e^{-z} / (z + 1 - 1^2/(z + 3 - 2^2/(z + 5 - ...))), modified Lentz.
  const double tiny = 1e-300;
  cplx b = z + 1.0;
  cplx c = 1.0 / tiny;
  cplx d = 1.0 / b;
  cplx h = d;
  for (int i = 1; i < 100000; ++i) {
    const double an = -static_cast<double>(i) * static_cast<double>(i);
    b += 2.0;
    d = 1.0 / (an * d + b);
    c = b + an / c;
    const cplx del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) return h * std::exp(-z);
  }
  throw std::runtime_error("vlm::exp_integral_e1: continued fraction did not converge");
}

cplx expm1(cplx w) {
  if (std::abs(w) >= 0.5) return std::exp(w) - 1.0;
  cplx term = w;
  cplx sum = w;
  for (int n = 2; n < 60; ++n) {
    term *= w / static_cast<double>(n);
    sum += term;
    if (std::abs(term) < 1e-18 * std::abs(sum)) break;
  }
  return sum;
}

double reduce_phase(double beta) {
  double r = std::fmod(beta, 2.0 * kPi);
  if (r < 0.0) r += 2.0 * kPi;
  if (r >= 2.0 * kPi) r = 0.0;
  return r;
}

cplx row_sum(cplx z, double beta) {
  beta = reduce_phase(beta);
  // 2 pi i e^{i beta z} / (e^{2 pi i z} - 1), written so that no exponential overflows:
  // for Im z < 0 multiply through by e^{-2 pi i z}.
  if (z.imag() >= 0.0) return 2.0 * kPi * kI * std::exp(kI * beta * z) / expm1(2.0 * kPi * kI * z);
  return -2.0 * kPi * kI * std::exp(kI * (beta - 2.0 * kPi) * z) / expm1(-2.0 * kPi * kI * z);
}

cplx row_sum_regular(cplx z, double beta) {
  if (std::abs(z) >= 0.25) return row_sum(z, beta) - 1.0 / z;
  beta = reduce_phase(beta);
  // f - 1/z = N(z) / (z (e^{2 pi i z} - 1)),  N = 2 pi i z e^{i beta z} - (e^{2 pi i z} - 1)
  //         = sum_{j>=2} z^j [2 pi i (i beta)^{j-1}/(j-1)! - (2 pi i)^j / j!]  (j = 1 cancels).
  // Sum N/z = sum_{j>=2} z^{j-1} [...] term by term.
  const cplx tpi = 2.0 * kPi * kI;
  cplx a = tpi;       // 2 pi i (i beta)^{j-1}/(j-1)!  at j = 1
  cplx b = tpi;       // (2 pi i)^j / j!               at j = 1
  cplx zp{1.0, 0.0};  // z^{j-1} at j = 1
  cplx sum{0.0, 0.0};
  for (int j = 2; j < 80; ++j) {
    a *= kI * beta / static_cast<double>(j - 1);
    b *= tpi / static_cast<double>(j);
    zp *= z;
    const cplx add = zp * (a - b);
    sum += add;
    if (std::abs(zp) * (std::abs(a) + std::abs(b)) < 1e-18 * std::abs(z)) break;
  }
  return sum / expm1(tpi * z);
}

cplx theodorsen(double k) {
  const cplx h0{std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k)};
  const cplx h1{std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k)};
  return h1 / (h1 + kI * h0);
}

cplx sears(double k) {
  const double j0 = std::cyl_bessel_j(0.0, k);
  const double j1 = std::cyl_bessel_j(1.0, k);
  return (j0 - kI * j1) * theodorsen(k) + kI * j1;
}

}  // namespace vlm
