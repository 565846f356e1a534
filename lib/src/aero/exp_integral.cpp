#include "aero/exp_integral.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace bladerow::detail {

namespace {

constexpr double kEulerGamma = 0.57721566490153286060651209;

// Si(y) and Ci(y) by their power series, A&S 5.2.14 and 5.2.16:
//   Si(y) = sum_n (-1)^n y^{2n+1} / ((2n+1) (2n+1)!)
//   Ci(y) = gamma + ln y + sum_{n>=1} (-1)^n y^{2n} / (2n (2n)!)
std::complex<double> e1_series(double y) {
  // t = y^m / m!, alternating in sign every two powers: odd m feed Si, even m feed Ci.
  double si = 0.0, cin = 0.0, t = 1.0;
  for (int m = 1; m < 80; ++m) {
    t *= y / m;
    const double sign = ((m - 1) / 2) % 2 == 0 ? 1.0 : -1.0;  // m=1,2:+  m=3,4:-  ...
    if (m % 2 == 1) {
      si += sign * t / m;
    } else {
      cin -= sign * t / m;  // (-1)^{m/2} t / m
    }
    if (t < 1e-18) break;
  }
  const double ci = kEulerGamma + std::log(y) + cin;
  return {-ci, si - 0.5 * M_PI};
}

// E1(z) = e^{-z} / (z + 1/(1 + 1/(z + 2/(1 + 2/(z + ...))))) (A&S 5.1.22), written as the
// even contraction  e^{-z} * 1/(z+1- 1^2/(z+3- 2^2/(z+5- ...))) and evaluated by modified Lentz.
std::complex<double> e1_continued_fraction(double y) {
  const std::complex<double> z(0.0, y);
  const double tiny = 1e-300;
  std::complex<double> b = z + 1.0;
  std::complex<double> c = 1.0 / tiny;
  std::complex<double> d = 1.0 / b;
  std::complex<double> h = d;
  for (int n = 1; n < 1000; ++n) {
    const double a = -static_cast<double>(n) * n;
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const std::complex<double> del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) return h * std::exp(-z);
  }
  throw std::runtime_error("exp_integral_e1_imag: continued fraction did not converge");
}

}  // namespace

std::complex<double> exp_integral_e1_imag(double y) {
  if (!(y > 0.0) || !std::isfinite(y)) {
    throw std::invalid_argument("exp_integral_e1_imag: argument must be finite and > 0");
  }
  return y <= 4.0 ? e1_series(y) : e1_continued_fraction(y);
}

}  // namespace bladerow::detail
