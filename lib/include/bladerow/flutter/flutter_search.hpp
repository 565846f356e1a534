#pragma once
// Flutter search (Kaza & Kielb 1981, sec. III): the reduced frequencies k_F in [k_min, k_max]
// where a tracked eigenvalue branch crosses mu_bar = 0 (eq. 12), each refined to
// |mu_bar| <= mu_tolerance, and the critical one: the onset crossing (stable -> unstable as
// the speed rises, crossing_direction in flutter_status.hpp) with the lowest flutter speed
//   V_F / (b omega0) = nu_bar_F / k_F                                            (13)
//
// Method.
//  1. Root locus over the k range (root_locus.hpp): one aerodynamic table and one
//     eigen-solve per k, every branch tracked by continuity, adaptive step halving where the
//     branch matching is ambiguous.
//  2. Every interval of the locus where a branch's mu_bar changes sign (mu_bar <= 0 at one end,
//     > 0 at the other) is a bracket.
//  3. Each bracket is refined by Brent's method (inverse quadratic interpolation / secant,
//     safeguarded by bisection, the bracket kept at every step) on f(k) = mu_bar of the
//     tracked branch. At a trial k the eigenproblem is solved again and the branch is followed
//     by continuity from the current bracket: the eigenvalue nearest the linear interpolation
//     of the branch between the bracket ends, tie-broken by the overlap with the nearer end's
//     mode (branch_tracking.hpp's cost and ambiguity rule).
//  4. No crossing is a result ("stable over k in [..]", FlutterStatus), not an error.
// Note the k-method's meaning of the result: the aerodynamics is exact only at mu_bar = 0, so
// only the crossings are physical; mu_bar elsewhere is the usual k-method damping indicator.
#include <optional>
#include <string>
#include <vector>

#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/flutter_crossing.hpp"
#include "bladerow/flutter/flutter_search_options.hpp"
#include "bladerow/flutter/flutter_status.hpp"
#include "bladerow/flutter/root_locus.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// The search's knobs (flutter_search_options.hpp: which search, mu_tolerance, max_iterations,
/// dominant_phases, refine_all, keep_locus; the façade's AnalysisOptions::flutter) and the
/// root locus: the k range, its grid, tracking and the eigen-solver.
struct FlutterOptions : FlutterSearchOptions {
  RootLocusOptions locus;  ///< k range, grid, tracking, eigen-solver

  /// False (and a message naming the field and its range) when a field is out of range.
  bool IsValid(std::string* error) const;
  /// Throws std::invalid_argument with IsValid's message.
  void validate() const;
};

struct FlutterSummary {
  FlutterStatus status = FlutterStatus::StableOverRange;
  double k_min = 0.0, k_max = 0.0;  ///< the searched range
  int blades = 0;
  int branches = 0;
  /// The eigen-solver path that ran: "tuned" (N blocks of d), "periodic" (N/P exact blocks of
  /// P d, blades repeating with period P), "dense-physical", "dense-e-matrix", or a user
  /// strategy's name (eigen_strategy.hpp).
  std::string path;
  int groups = 1;  ///< independent blocks the branches were tracked in
  /// Every branch of the row was tracked (all eigenvalues at every k): true for every path but
  /// "least-stable" (and a user strategy, which is taken to return every mode).
  bool all_branches = true;
  /// least-stable path: k values (locus points, trial points) where the tracked subset was not
  /// certified to hold every eigenvalue with mu_bar > 0 (eigen_strategy.hpp).
  int uncertified_solves = 0;
  /// least-stable path: of the subset solves, those continued from the previous k's pairs
  /// instead of a new Arnoldi search (uncertified too; spectral_model.hpp).
  int continued_solves = 0;
  /// No branch can have been missed: all_branches, or every subset solve certified. When false
  /// the result holds for the tracked branches only: a branch that crosses mu_bar = 0 outside
  /// the tracked set at an uncertified k would not be seen (and the status says so).
  bool certified = true;
  /// The search that ran: "all-branches" or "critical" (FlutterSearchMode).
  std::string search = "all-branches";
  /// critical: the k where the scan stopped (k_min when it scanned the whole grid), and whether
  /// it stopped on the tail certificate (true) or at the end of the grid (false).
  double scan_stop_k = 0.0;
  bool tail_certificate = false;
  int certificate_solves = 0;  ///< critical: eigen-solves (with vectors) of the tail certificate
  /// critical, tables with breakpoints: the cusp-side screen (docs/compressible.md §9): its
  /// probe tables (at most one per scan step beside a breakpoint: the tuned row of the mean
  /// blade at the side's u-midpoint, u = sqrt(|k - b|)), the sides it flagged (a tuned mode's
  /// 3-point quadratic in u has an interior maximum above -1e-4 at a speed that could beat the
  /// best), and the extra eigenvalue-only scan points on them (4 per flagged side, equally
  /// spaced in u). A screen, not a proof: see flutter/cusp_sides.hpp.
  int side_probes = 0;
  int flagged_sides = 0;
  int side_points = 0;

  /// Every crossing found (critical search: the refined onset crossings only), by flutter speed
  /// ascending.
  std::vector<FlutterCrossing> crossings;
  /// Index into crossings of the critical (lowest-speed onset) crossing; empty if none.
  std::optional<int> critical_index;
  /// Branches with mu_bar > 0 at k_max (the low-speed end).
  std::vector<int> unstable_at_k_max;

  int locus_points = 0;  ///< k values in the traced locus
  int eigen_solves = 0;  ///< full eigen-solves (of the row or of one block): locus + refinement
  /// Of eigen_solves: the critical search's eigenvalue-only solves (no vectors).
  int value_solves = 0;
  /// Refinement trial points reached by continuing one branch (inverse iteration with
  /// Rayleigh-quotient shifts on its block, one LU per step) instead of a full eigen-solve.
  int local_solves = 0;
  int aero_evaluations = 0;  ///< tables computed during this call (cache misses)
  int ambiguous_steps = 0;   ///< locus steps accepted while ambiguous
  double eigen_seconds = 0.0, aero_seconds = 0.0, total_seconds = 0.0;
  std::string eigen_solver;  ///< EigenStrategy::name

  std::optional<RootLocus> locus;  ///< with FlutterOptions::keep_locus

  /// The critical crossing, or nullptr.
  const FlutterCrossing* critical() const {
    return critical_index ? &crossings[static_cast<std::size_t>(*critical_index)] : nullptr;
  }
  /// V_F/(b omega0) of the critical crossing; throws std::logic_error when there is none.
  double flutter_speed() const;

  /// One line: the status and, with flutter, k_F, nu_F, V_F/(b omega0) and the mode.
  std::string BriefReport() const;
  /// Several lines: the brief report, every crossing, the cost.
  std::string FullReport() const;
};

/// The search described above, with tables from `aero` (computed once per k, kept for later
/// calls). Throws std::invalid_argument for invalid options or row, std::runtime_error when
/// the eigen-solver fails.
FlutterSummary find_flutter(const BladeRow& row, AeroCache& aero,
                            const FlutterOptions& options = {});

/// The same with Whitehead's theory for `geometry`, tables about blade 0's elastic axis, read
/// from a Chebyshev interpolant in ln k over the search range (aero/aero_interpolant.hpp,
/// relative error <= 1e-10): the search costs a few dozen direct tables, not hundreds.
FlutterSummary find_flutter(const BladeRow& row, const CascadeGeometry& geometry,
                            const FlutterOptions& options = {},
                            const AeroOptions& aero_options = {});

}  // namespace bladerow
