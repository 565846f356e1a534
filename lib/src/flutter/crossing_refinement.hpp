#pragma once
// Internal: refining one bracketed crossing of mu_bar = 0 on a tracked branch.
#include <Eigen/Core>
#include <complex>

#include "bladerow/flutter/flutter_crossing.hpp"
#include "bladerow/flutter/root_locus.hpp"
#include "flutter/mode_set.hpp"

namespace bladerow::detail {

/// One end of a bracket: the branch's eigenpair at a locus point.
struct BranchSample {
  double k = 0.0;
  int group = 0;
  std::complex<double> gamma;
  ComplexFrequency frequency;
  int dominant_r = 0;
  Eigen::VectorXcd vector;  ///< group-local unit mode vector (spectral_model.hpp)
  /// Distance to the nearest other eigenvalue of the group at this k (+inf when alone); set
  /// for locus points, what the local continuation is checked against.
  double separation = 0.0;

  double mu_bar() const { return frequency.mu_bar; }
};

/// The branch's sample `b` of `set`.
BranchSample sample_of(const ModeSet& set, int b);

/// Brent's method on f(k) = mu_bar of the branch, from the bracket (lo, hi) (mu_bar of
/// opposite classes, <= 0 and > 0); every trial solve must return expected_modes modes. Fills k,
/// nu_bar, speed, mu_bar, gamma, mode, iterations, ambiguous_matches, converged and the bracket of
/// the returned crossing; branch and direction are the caller's.
/// The crossing's mode is built (model.mode) at the returned point.
///
/// Trial points. Where the model has a group matrix H_g(k) (tuned, periodic, dense physical),
/// the branch is continued to the trial k by inverse iteration from the prediction (linear
/// interpolation of gamma between the bracket ends, the nearer end's vector): shift sigma_0 =
/// the prediction, then Rayleigh-quotient shifts sigma = v^H H v, until the residual
/// ||H v - sigma v|| <= 1e-14 ||H||_F (one LU of the group matrix per step, instead of its full
/// eigen-solve). The point is accepted only when it converged and |gamma - prediction| is below
/// a quarter of the smaller bracket end's separation (the distance to that end's nearest other
/// eigenvalue), so that it cannot be another branch; otherwise the group is solved in full and
/// matched as before (branch_tracking.hpp's rules).
///
/// Breakpoints (options.breakpoints, a subsonic source's acoustic resonances): no trial point
/// lies within 1e-7 (relative) of one — a trial there moves to that distance on the side of the
/// best point — and when both bracket ends sit at the gap of the same breakpoint the iteration
/// stops (the crossing is on the cusp: converged false unless |mu_bar| met the tolerance there,
/// k_uncertainty ~ 2e-7 k).
FlutterCrossing refine_crossing(const SpectralModel& model, AeroCache& aero,
                                const RootLocusOptions& options, BranchSample lo, BranchSample hi,
                                int expected_modes, double mu_tolerance, int max_iterations,
                                SolveCounters& counters);

/// The linear estimate of the crossing from the bracket alone (not refined; converged = false),
/// with the nearer end's mode.
/// with_shape false: the mode's gamma, frequency and dominant_r only (no N x 2 shapes).
FlutterCrossing estimate_crossing(const SpectralModel& model, AeroCache& aero,
                                  const BranchSample& lo, const BranchSample& hi, bool with_shape);

/// The linear estimate of the crossing's speed alone (no mode).
double estimate_speed(const BranchSample& lo, const BranchSample& hi);

}  // namespace bladerow::detail
