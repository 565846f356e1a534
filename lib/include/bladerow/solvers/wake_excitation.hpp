#pragma once
// Wake excitation in one engine order (Kaza & Kielb 1981, sec. IV.C): R upstream obstructions
// shed a sinusoidal wake of upwash amplitude w at the reference blade's mid-chord; blade s sees
// e^{i beta_R s} times blade 0's upwash, beta_R = 2 pi R / N (aero/coefficients.hpp). Only
// {AD_R} of eq. (11) is non-zero, multiplied by `amplitude` = w/V. Other engine orders alias:
// the coefficients depend on beta_R only, so R is given modulo N.
#include <complex>

namespace bladerow {

struct WakeExcitation {
  int engine_order = 0;                 ///< R, 0 <= R < N
  std::complex<double> amplitude{1.0};  ///< w/V (complex: a phase is allowed)
};

}  // namespace bladerow
