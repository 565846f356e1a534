#pragma once
// The least stable mode of one decomposed row (row_spectrum.hpp) at its k, and its
// localisation, for the mu_bar quantity of a Monte Carlo study.
//
//  * The mode: the eigenvalue gamma with the largest mu_bar (i/sqrt(gamma) = mu_bar + i nu_bar,
//    solvers/complex_frequency.hpp; ties by the larger nu_bar, then the lower index).
//  * Its right eigenvector: the spectrum's (when it holds vectors), otherwise two steps of
//    inverse iteration with the shift at gamma (one LU of H - gamma (1 + 4 eps) I).
//  * Localisation: 1/IPR (solvers/eigenmode.hpp: inverse_participation_ratio over the blades,
//    a_s^2 = |h_s/b|^2 + |alpha_s|^2), the effective number of blades in motion: N for an
//    extended mode with equal amplitudes, 1 for a single blade.
#include <complex>

#include <Eigen/Core>

#include "bladerow/solvers/complex_frequency.hpp"
#include "bladerow/statistics/row_spectrum.hpp"

namespace bladerow {

struct LeastStableMode {
  double k = 0.0;
  std::complex<double> gamma;
  ComplexFrequency frequency;  ///< mu_bar > 0: unstable at this k
  Eigen::MatrixXcd blades;     ///< N x 2 (h_s/b, alpha_s), unit 2-norm, not otherwise normalised
  double inverse_ipr = 0.0;    ///< 1 / IPR
  double residual = 0.0;       ///< ||H x - gamma x|| / (||H||_F ||x||)
};

/// Throws std::invalid_argument for an empty spectrum.
LeastStableMode least_stable_mode(const RowSpectrum& spectrum);

}  // namespace bladerow
