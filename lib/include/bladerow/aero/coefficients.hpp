#pragma once
// The unsteady aerodynamic coefficients of one interblade phase angle, in the form of
// Kaza & Kielb eq. (8)-(9), i.e. the paper's [A_r] and {AD_r} of eq. (11).
//
// With blade motion h (bending, positive DOWN, dimensional), alpha (torsion about the elastic
// axis, positive nose UP) and a convected sinusoidal wake of upwash amplitude w at the reference
// blade's mid-chord (w positive in +y, the direction of positive lift):
//
//   L (lift, positive up)          = -pi rho b^3 omega^2 [ l_hh h/b + l_ha alpha + l_wh w/V ] (8a)
//   M (about elastic axis, nose up) =  pi rho b^4 omega^2 [ l_ah h/b + l_aa alpha + l_wa w/V ] (8b)
//
// so that the isolated-airfoil limit is Theodorsen's typical section:
//   l_hh = 1 - 2iC/k,  l_ha = -a - i/k - 2C/k^2 - 2iC(1/2 - a)/k,
//   l_ah = -a + 2iC(1/2 + a)/k,
//   l_aa = 1/8 + a^2 - i(1/2 - a)/k + 2C(1/2 + a)/k^2 + 2iC(1/2 + a)(1/2 - a)/k,
// and, with Sears' function S(k) (gust phase referred to mid-chord),
//   l_wh = -2 S/k^2,   l_wa = 2 S (1/2 + a)/k^2.
// (k = omega b / V, a = elastic axis in semichords aft of mid-chord, C = Theodorsen's C(k).)
// The wake's upwash is w e^{i omega (t - x b / V)} on each blade, advancing by beta per blade
// exactly like the motion (blade n sees e^{i n beta} times blade 0's upwash).
#include <Eigen/Core>
#include <complex>

namespace bladerow {

struct AeroCoefficients {
  /// [[l_hh, l_ha], [l_ah, l_aa]]: the paper's A_r. Rows: lift, moment. Cols: h/b, alpha.
  Eigen::Matrix2cd motion = Eigen::Matrix2cd::Zero();
  /// [l_wh, l_wa]: the paper's AD_r (per unit w/V).
  Eigen::Vector2cd wake = Eigen::Vector2cd::Zero();

  std::complex<double> l_hh() const { return motion(0, 0); }
  std::complex<double> l_ha() const { return motion(0, 1); }
  std::complex<double> l_ah() const { return motion(1, 0); }
  std::complex<double> l_aa() const { return motion(1, 1); }
  std::complex<double> l_wh() const { return wake(0); }
  std::complex<double> l_wa() const { return wake(1); }
};

}  // namespace bladerow
