#pragma once
// detail: the exponential integral of a purely imaginary argument.
#include <complex>

namespace bladerow::detail {

/// E1(i y) = int_{iy}^{i inf} e^{-t}/t dt = -Ci(y) + i (Si(y) - pi/2), for y > 0
/// (Abramowitz & Stegun 5.2.23), the Abel-summed value of int_1^inf e^{-i y u}/u du.
/// Power series (A&S 5.2.14/5.2.16) for y <= 4, continued fraction of E1 (A&S 5.1.22,
/// evaluated by the modified Lentz method) above. Relative accuracy ~1e-15.
std::complex<double> exp_integral_e1_imag(double y);

}  // namespace bladerow::detail
