#include "bladerow/solvers/complex_frequency.hpp"

#include <cmath>
#include <stdexcept>

#include "structure/validation.hpp"

namespace bladerow {

ComplexFrequency frequency_from_gamma(std::complex<double> gamma) {
  if (!std::isfinite(gamma.real()) || !std::isfinite(gamma.imag()) ||
      gamma == std::complex<double>(0.0)) {
    throw std::invalid_argument("frequency_from_gamma: gamma must be finite and non-zero");
  }
  // Eq. (12): i omega/omega0 = i/sqrt(gamma) = mu_bar + i nu_bar, principal sqrt.
  const std::complex<double> inv_root = 1.0 / std::sqrt(gamma);  // = nu_bar - i mu_bar
  return ComplexFrequency{-inv_root.imag(), inv_root.real()};
}

std::complex<double> gamma_from_omega_ratio(double omega_ratio) {
  detail::require_positive("gamma_from_omega_ratio: ", "omega_ratio", omega_ratio);
  return {1.0 / (omega_ratio * omega_ratio), 0.0};
}

}  // namespace bladerow
