#pragma once
// Kernel of the vortex-lattice check: the normal velocity induced on blade 0 by a row of
// phase-shifted unit point vortices, and by the shed wakes of all blades.
//
// Units: semichord b = 1, V = 1, time factor e^{ikt}. Blade 0 on x in [-1, 1], y = 0; blade n at
// the complex offset n d, d = s~ (sin xi + i cos xi), s~ = 2 s/c. Vorticity is clockwise
// positive; blade n carries e^{i n beta} times blade 0's vorticity.
//
// A unit clockwise vortex at x' on every blade induces at x on blade 0 (Delta = x - x')
//   K(Delta) = -(1/(4 pi)) [ f(Delta/d)/d + f(Delta/conj d)/conj d ],
//   f(z) = sum_n e^{i n beta}/(z - n) = 2 pi i e^{i beta z}/(e^{2 pi i z} - 1),  beta in [0, 2 pi).
// K = K_iso + K_row with K_iso = -1/(2 pi Delta) (blade 0 alone); K_row is analytic in a strip
// |Im Delta| < s~ cos xi. At beta = 0, f is the beta -> 0+ limit, which differs from the symmetric
// sum pi cot(pi z) by a constant; a constant in K multiplies the total (bound + wake)
// circulation, which is zero (Kelvin), so it drops out provided the wake integral is exact.
//
// Wake: every blade sheds gamma_w(x') = -i k Gamma_b e^{-ik(x'-1)} on x' > 1. Its normal velocity
// on blade 0 is -i k Gamma_b W(x) with
//   W(x) = int_1^inf K(x - x') e^{-ik(x'-1)} dx'   (Abel sense: int_1^inf e^{-ik(x'-1)} = 1/(ik)).
// Evaluated as
//   W = (1/2pi) e^{ik(1-x)} [E1(ik(1-x)) - E1(ik(X-x))]          (K_iso on [1, X], exact)
//     + int_1^X K_row(x - x') e^{-ik(x'-1)} dx'                   (composite Gauss-Legendre)
//     + int_X^inf K e^{-ik(x'-1)} dx'                              (exponential series, exact):
//   for x' > x, Im(Delta/d) > 0 > Im(Delta/conj d), so
//     f(Delta/d)      = -2 pi i sum_{m>=0} e^{i q_m Delta/d},       q_m = beta + 2 pi m,
//     f(Delta/conj d) =  2 pi i sum_{m>=1} e^{i p_m Delta/conj d},  p_m = beta - 2 pi m,
//   and term by term
//     int_X^inf K e^{-ik(x'-1)} dx' = (i/2) e^{-ik(X-1)} [ sum_{m>=0} e^{i q_m (x-X)/d}/(i q_m + i
//     k d)
//                                      - sum_{m>=1} e^{i p_m (x-X)/conj d}/(i p_m + i k conj d) ].
//   The m = 0 term at beta = 0 (the non-decaying far field of an in-phase row) is the Abel
//   integral 1/(ik d): nothing is truncated.
#include <vector>

#include "vlm_special.hpp"

namespace vlm {

/// Which blades induce velocity on blade 0.
enum class Blades {
  cascade,   ///< the whole row (K = K_iso + K_row)
  isolated,  ///< blade 0 and its own wake only (K_row dropped): the Theodorsen/Sears check
};

class CascadeKernel {
 public:
  /// gap_chord = s/c > 0, stagger xi [rad], |xi| < pi/2, beta [rad] any.
  CascadeKernel(double gap_chord, double stagger, double beta, Blades blades = Blades::cascade);

  /// K(Delta), Delta != 0 real.
  cplx operator()(double delta) const;
  /// K_row(Delta) = K(Delta) + 1/(2 pi Delta), regular at 0.
  cplx regular(double delta) const;

  cplx d() const { return d_; }
  double beta() const { return beta_; }
  double pitch() const { return s_; }
  double cos_stagger() const { return cos_xi_; }
  bool isolated() const { return isolated_; }

 private:
  double s_;  // s~ = 2 s/c
  double cos_xi_;
  double beta_;  // reduced to [0, 2 pi)
  cplx d_;
  bool isolated_;
};

/// W(x) of the header comment for one reduced frequency k > 0, x in [-1, 1).
class WakeIntegral {
 public:
  /// W(x; x0) = int_{x0}^inf K(x - x') e^{-ik(x'-1)} dx', x0 >= 1.
  WakeIntegral(const CascadeKernel& kernel, double k, double x0 = 1.0);
  cplx operator()(double x) const;
  double cut() const { return cut_; }   ///< X
  double start() const { return x0_; }  ///< x0

 private:
  const CascadeKernel& kernel_;
  double k_;
  double x0_;
  double cut_ = 1.0;
  int terms_ = 0;              // m range of the exponential series
  std::vector<double> nodes_;  // Gauss-Legendre on [x0, X]
  std::vector<cplx> weights_;  // w_j e^{-ik(x'_j - 1)}
};

/// n-point Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace vlm
