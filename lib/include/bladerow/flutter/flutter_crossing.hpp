#pragma once
// One refined crossing of mu_bar = 0 by a tracked branch (flutter_search.hpp).
//
// At the crossing the eigenvalue gamma_F is real and positive to within the tolerance, the
// motion is neutrally stable, and (eq. 12-13)
//   omega_F / omega0 = nu_bar_F = 1/sqrt(gamma_F),   V_F / (b omega0) = nu_bar_F / k_F.
#include <complex>
#include <vector>

#include "bladerow/flutter/flutter_status.hpp"
#include "bladerow/solvers/eigenmode.hpp"

namespace bladerow {

/// The content |Y_r| of one travelling wave in a mode (eigenmode.hpp), beta_r = 360 r / N deg.
struct PhaseContent {
  int r = 0;
  double beta_deg = 0.0;
  double content = 0.0;  ///< |Y_r| of the normalised mode
};

struct FlutterCrossing {
  int branch = 0;  ///< index in the root locus
  CrossingDirection direction = CrossingDirection::Onset;
  double k = 0.0;       ///< k_F
  double nu_bar = 0.0;  ///< nu_bar_F = omega_F / omega0
  double speed = 0.0;   ///< V_F / (b omega0) = nu_bar_F / k_F   (eq. 13)
  double mu_bar = 0.0;  ///< residual mu_bar at k_F (|mu_bar| <= tolerance if converged)
  /// Estimated |k_F - k_true| = |mu_bar| / |d mu_bar/dk| (secant through the last two
  /// iterates); the half-width of the locus interval for an unrefined estimate. The speed is
  /// about as accurate relatively: |mu_bar| <= 1e-10 with d mu_bar/dk ~ 1e-3 (Rotor 12) pins
  /// V_F to ~1e-7; lower mu_tolerance for more.
  double k_uncertainty = 0.0;
  std::complex<double> gamma;  ///< eigenvalue at k_F
  /// The flutter mode: per-blade (h/b, alpha), waves, content. For an unrefined estimate
  /// (FlutterOptions::refine_all false) on a row of more than 256 blades only gamma, frequency
  /// and dominant_r are filled (no N x 2 shapes; dominant_phases is then empty).
  Eigenmode mode;
  /// The strongest travelling waves of the mode, largest |Y_r| first (at most
  /// FlutterOptions::dominant_phases; waves below 1e-8 of the largest are left out).
  std::vector<PhaseContent> dominant_phases;

  double bracket_lo = 0.0;  ///< the locus interval [lo, hi] the crossing was found in
  double bracket_hi = 0.0;
  int iterations = 0;         ///< root-finder iterations (eigen-solves) spent on it
  int ambiguous_matches = 0;  ///< trial points where the branch match was ambiguous
  bool converged = false;     ///< |mu_bar| <= tolerance reached

  /// omega_F / omega0 (the same number as nu_bar, eq. 12).
  double omega_ratio() const { return nu_bar; }
};

}  // namespace bladerow
