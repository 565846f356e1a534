#pragma once
// Shared inputs of the flutter tests: the classical isolated-airfoil (Theodorsen) loads written
// out independently of the library, in the coefficient form of Bisplinghoff, Ashley & Halfman
// (Aeroelasticity, 1955), and a cheap AeroTableFn built from them (no interblade coupling), so that
// tracking and status tests need no cascade computations.
#include <cmath>
#include <complex>

#include "bladerow/flutter/aero_cache.hpp"

namespace bladerow::flutter_test {

using cd = std::complex<double>;

/// Theodorsen's C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n (Hankel, second kind).
inline cd theodorsen(double k) {
  const cd h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  const cd h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  return h1 / (h1 + cd(0.0, 1.0) * h0);
}

/// Bisplinghoff-Ashley-Halfman's L_h, L_alpha, M_h, M_alpha (tabulated for the mid-chord),
/// transferred to the elastic axis a (semichords aft of mid-chord):
///   L = -pi rho b^3 w^2 [L_h h/b + (L_a - L_h (1/2 + a)) alpha]
///   M =  pi rho b^4 w^2 [(M_h - L_h (1/2 + a)) h/b
///                        + (M_a - (L_a + M_h)(1/2 + a) + L_h (1/2 + a)^2) alpha]
/// with h positive down, alpha nose up, lift up, moment nose up about the axis.
struct ClassicalLoads {
  cd lift_h, lift_alpha, moment_h, moment_alpha;
};

inline ClassicalLoads classical_loads(double k, double a) {
  const cd i(0.0, 1.0);
  const cd c = theodorsen(k);
  const cd L_h = 1.0 - 2.0 * i * c / k;
  const cd L_a = 0.5 - i * (1.0 + 2.0 * c) / k - 2.0 * c / (k * k);
  const cd M_h = 0.5;
  const cd M_a = 3.0 / 8.0 - i / k;
  const double e = 0.5 + a;
  return {L_h, L_a - L_h * e, M_h - L_h * e, M_a - (L_a + M_h) * e + L_h * e * e};
}

/// A table source with the isolated airfoil for every r (wake coefficients zero; they play no
/// part in flutter), about `axis`.
inline AeroTableFn isolated_aero(int blades, double axis) {
  return [blades, axis](double k) {
    const ClassicalLoads l = classical_loads(k, axis);
    AeroCoefficients c;
    c.motion << l.lift_h, l.lift_alpha, l.moment_h, l.moment_alpha;
    AeroTable t;
    t.elastic_axis = axis;
    t.per_r.assign(static_cast<std::size_t>(blades), c);
    return t;
  };
}

}  // namespace bladerow::flutter_test
