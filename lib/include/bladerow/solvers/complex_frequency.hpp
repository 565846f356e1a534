#pragma once
// The eigenvalue gamma and the complex frequency (Kaza & Kielb 1981, eq. (10)-(12)).
//
// gamma = (omega0/omega)^2. With motion e^{i omega t} and
//   i omega / omega0 = i / sqrt(gamma) = mu_bar + i nu_bar                       (12)
// this library takes the PRINCIPAL square root (Re sqrt(gamma) > 0, or sqrt(gamma) on the
// positive imaginary axis for real negative gamma), i.e.
//   1/sqrt(gamma) = nu_bar - i mu_bar,  nu_bar = Re(1/sqrt(gamma)) >= 0,
//   mu_bar = -Im(1/sqrt(gamma)):
// the root with nu_bar > 0 (the other root of eq. (12)'s "+-" is the same motion with
// omega -> -omega). e^{i omega t} = e^{(mu_bar + i nu_bar) omega0 t}: the mode grows (flutter)
// when mu_bar > 0, and decays when mu_bar < 0.
// For forced response at a real frequency, gamma = 1 / (omega/omega0)^2.
#include <complex>

namespace bladerow {

struct ComplexFrequency {
  double mu_bar = 0.0;  ///< growth rate / omega0: flutter when > 0
  double nu_bar = 0.0;  ///< frequency / omega0, >= 0
};

/// mu_bar, nu_bar of eq. (12). gamma must be finite and non-zero (std::invalid_argument).
ComplexFrequency frequency_from_gamma(std::complex<double> gamma);

/// gamma = (omega0/omega)^2 for a real frequency ratio omega/omega0 > 0.
std::complex<double> gamma_from_omega_ratio(double omega_ratio);

}  // namespace bladerow
