#pragma once
// The largest blade amplitude of a forced response over a frequency band, as a true peak
// (not a grid maximum), on one decomposed row (row_spectrum.hpp); the amplification of a
// Monte Carlo sample is its value over the tuned row's (study.hpp).
//
// Amplitude: max_s |alpha_s| for Coupled and TorsionOnly rows, max_s |h_s/b| for BendingOnly
// (per unit w/V of the wake, Kaza & Kielb eq. (14)-(15)), at forcing omega/omega0 = omega_ratio.
//
// Method (mirrors the app's [response], apps/response_grid.*):
//  1. Modal form: u(gamma) = sum_j v_j c_j / (gamma_j - gamma), V c = wake_rhs (exact at
//     fixed k; RowSpectrum::modal_wake, one LU of V for every engine order), so one frequency
//     costs N x (N d) complex products (grids: 64 frequencies per matrix product).
//  2. Grid: band.ratios() (uniform) plus, with refine_resonances, nu_j + t |mu_j| for
//     t in {0, +-1/2, +-2} around every eigenvalue whose resonance nu_j lies in the band (the
//     undamped peaks are only ~|mu_j| wide: ~1e-4 of omega0 for Rotor 12).
//  3. Refinement: the refined_candidates largest local maxima of the grid curve (ends
//     included; 0 = every local maximum) by golden section on [w_{i-1}, w_{i+1}] down to
//     tolerance * omega; the largest result (never below the grid maximum) is the peak. With a
//     grid point at every resonance the grid values are close to the local peak heights, so the
//     global peak is among the candidates unless more than refined_candidates peaks are within
//     a few per cent of each other. Near a peak of half-width w the amplitude falls by
//     ~delta^2 / (2 w^2) at a distance delta, so the default tolerance 1e-10 costs ~5e-13 of the
//     amplitude for Rotor 12's undamped peaks (w ~ 1e-4); set it lower for narrower ones.
//  4. Check at the peak: the backward residual of the modal solution,
//       residual = ||(H - gamma I) u - wake|| / (||H - gamma I||_F ||u|| + ||wake||)
//     (O((N d)^2); the guarantee of a backward-stable LU, measured a posteriori: a large one
//     flags ill-conditioned eigenvectors). With dense_check the amplitude is recomputed by a
//     dense LU of (H - gamma I) (solve_response, one O((N d)^3) factorisation per engine order)
//     and that value is returned, with its relative difference to the modal one.
#include <vector>

#include "bladerow/problem.hpp"
#include "bladerow/solvers/response_peak.hpp"
#include "bladerow/solvers/wake_excitation.hpp"
#include "bladerow/statistics/row_spectrum.hpp"

namespace bladerow {

struct BandPeakOptions {
  bool refine_resonances = true;  ///< step 2's points around the resonances
  int refined_candidates = 8;     ///< step 3; >= 0 (0: every local maximum)
  bool dense_check = false;       ///< step 4's dense LU at the peak
  double tolerance = 1e-10;       ///< golden-section bracket, relative to omega, > 0 (see 3.)

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct BandPeak {
  int engine_order = 0;
  ResponseDof dof = ResponseDof::Torsion;
  double omega_ratio = 0.0;       ///< where the peak is
  double amplitude = 0.0;         ///< max_s of the DOF's |amplitude| there
  int blade = 0;                  ///< the blade that attains it
  double residual = 0.0;          ///< step 4's backward residual of the modal solution
  double modal_difference = 0.0;  ///< |modal - dense| / dense (dense_check; else NaN)
  int evaluations = 0;            ///< modal evaluations (grid + refinement)
};

/// The DOF whose peak is the amplitude: Bending for BendingOnly rows, else Torsion.
ResponseDof amplitude_dof(DofModel dof);

/// The peak over `band` (ratios > 0) of the wake response in excitation.engine_order.
/// `spectrum` must hold eigenvectors. Throws std::invalid_argument for bad options / band /
/// engine order, SingularSystemError when the peak sits on an undamped exact resonance.
BandPeak band_peak(const RowSpectrum& spectrum, const WakeExcitation& excitation,
                   const FrequencyBand& band, const BandPeakOptions& options = {});

}  // namespace bladerow
