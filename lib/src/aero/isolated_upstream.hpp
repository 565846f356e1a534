#pragma once
// detail: the upstream functional of the isolated flat plate in the Glauert pressure basis.
//
// Pressure basis (x = -cos theta, theta = 0 at the leading edge):
//   p_0 = cot(theta/2) = sqrt((1 - x)/(1 + x)),   p_j = sin(j theta), j >= 1.
// Their steady induced normal velocity on y = 0 upstream of the leading edge, x = -cosh(tau) < -1:
//   v_0 = (coth(tau/2) - 1)/2,   v_j = e^{-j tau}/2
// (and on the plate, v_0 = -1/2, v_j = cos(j theta)/2: Glauert's integrals).
// This returns U_j = int_{-inf}^{-1} e^{i k x} v_j(x) dx, Abel-summed (k > 0), evaluated on the
// deformed contour x: -1 -> 0 along the upper edge of the plate (tau = -i phi), then 0 -> +i inf
// (tau = t - i pi/2, where e^{ikx} = e^{-k sinh t} decays): U = -int_{-1}^{0} - int_{0}^{i inf}.
#include <complex>
#include <vector>

namespace bladerow::detail {

std::vector<std::complex<double>> isolated_upstream_functional(double k, int terms);

}  // namespace bladerow::detail
