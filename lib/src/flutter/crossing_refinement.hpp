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

  double mu_bar() const { return frequency.mu_bar; }
};

/// The branch's sample `b` of `set`.
BranchSample sample_of(const ModeSet& set, int b);

/// Brent's method on f(k) = mu_bar of the branch, from the bracket (lo, hi) (mu_bar of
/// opposite classes, <= 0 and > 0); every trial solve must return expected_modes modes. Fills k,
/// nu_bar, speed, mu_bar, gamma, mode, iterations, ambiguous_matches, converged and the bracket of
/// the returned crossing; branch and direction are the caller's.
/// The crossing's mode is built (model.mode) at the returned point.
FlutterCrossing refine_crossing(const SpectralModel& model, AeroCache& aero,
                                const RootLocusOptions& options, BranchSample lo, BranchSample hi,
                                int expected_modes, double mu_tolerance, int max_iterations,
                                SolveCounters& counters);

/// The linear estimate of the crossing from the bracket alone (not refined; converged = false),
/// with the nearer end's mode.
FlutterCrossing estimate_crossing(const SpectralModel& model, AeroCache& aero,
                                  const BranchSample& lo, const BranchSample& hi);

/// The linear estimate of the crossing's speed alone (no mode).
double estimate_speed(const BranchSample& lo, const BranchSample& hi);

}  // namespace bladerow::detail
