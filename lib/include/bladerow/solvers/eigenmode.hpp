#pragma once
// Results of the aeroelastic eigen-analysis (Kaza & Kielb 1981, sec. III, figs. 4, 5, 8, 9).
//
// Mode shape normalisation (every solver): the blade amplitudes X (eq. 3) are scaled so that
// the largest modulus over all blades and both DOFs is 1, and the first entry (blade-major,
// h/b before alpha) whose modulus is within 1e-9 of that maximum is real and positive.
// The travelling-wave amplitudes of the same normalised mode are Y = E^{-1} X (eq. 3-4), and
// the interblade-phase-angle content of wave r is |Y_r| = sqrt(|h_ar/b|^2 + |alpha_ar|^2),
// the quantity plotted against beta_r in the paper's figs. 5 and 9.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "bladerow/solvers/complex_frequency.hpp"

namespace bladerow {

struct Eigenmode {
  std::complex<double> gamma;    ///< eigenvalue (omega0/omega)^2 of P (eq. 10-11)
  ComplexFrequency frequency;    ///< mu_bar, nu_bar of eq. (12); flutter when mu_bar > 0
  Eigen::MatrixXcd blades;       ///< N x 2: (h_s/b, alpha_s) per blade, normalised as above
  Eigen::MatrixXcd waves;        ///< N x 2: (h_ar/b, alpha_ar) per r, Y = E^{-1} X
  Eigen::VectorXd wave_content;  ///< N: |Y_r|
  int dominant_r = 0;            ///< argmax_r |Y_r|
};

struct EigenResult {
  /// All N d modes, least stable first (mu_bar descending; ties by nu_bar descending).
  std::vector<Eigenmode> modes;

  /// The mode with the largest mu_bar.
  const Eigenmode& least_stable() const { return modes.front(); }
  /// Flutter: some mode has mu_bar > 0.
  bool flutter() const { return !modes.empty() && modes.front().frequency.mu_bar > 0.0; }
};

/// Inverse participation ratio of a mode shape over the blades:
///   IPR = sum_s a_s^4 / (sum_s a_s^2)^2,  a_s^2 = |h_s/b|^2 + |alpha_s|^2.
/// 1/N for a mode with equal amplitude on every blade (tuned), 1 for a single blade. N * IPR
/// is 1 for an extended mode; its inverse 1/IPR is the effective number of blades in motion.
double inverse_participation_ratio(const Eigen::MatrixXcd& blades);

}  // namespace bladerow
