#pragma once
// Internal: the critical flutter search (FlutterSearchMode::Critical, flutter_search.hpp,
// docs/flutter.md section 3b): the lowest-speed onset crossing without the whole root locus.
//
//  1. The k grid of the options is scanned from k_max (low speed) down with eigenvalue-only
//     solves (SpectralModel::eigenvalues: no vectors, no branch matching).
//  2. A step [k_lo, k_hi] is *resolved* (traced with the all-branch tracker on that step alone,
//     halved where ambiguous, its onset brackets refined by Brent, tracker.hpp and
//     crossing_refinement.hpp) only when it may hold an onset slower than the best crossing so
//     far: an eigenvalue whose candidates at the other end (every eigenvalue within twice its
//     nearest distance) include one of the other class (mu_bar <= 0 / > 0), with
//       nu_low / k_hi < best,  nu_low = min nu_bar - (max nu_bar - min nu_bar) over them,
//     since a crossing inside the step has V = nu_bar / k >= nu_bar / k_hi (eq. 13); or a step
//     whose count of unstable eigenvalues changes without such an eigenvalue. A resolved
//     step's onset brackets are refined when the same bound allows a speed below the best.
//     With breakpoints (subsonic tables), a step beside one is first screened for a hump of
//     mu_bar on the cusp's side (cusp_sides.hpp: the tuned row of the mean blade at a probe);
//     a flagged side is stepped through its extra points with the same rule.
//  3. As soon as a crossing is known, the tail certificate (tail_certificate.hpp) is tried
//     from the resolved step's lower end (its solve with vectors, no new solve): where it
//     covers a whole grid step or more, the scan jumps to the lowest grid point it covers and
//     tries again from there (one solve with vectors); the scan stops when it covers k_min.
//     Where it covers less than a step the scan goes on point by point and retries after 1, 2,
//     4, ... points, solving the retry point with vectors instead of eigenvalues only.
// Like the all-branch search, a branch that goes unstable and back between two grid points
// (a "bubble") is seen by neither; the certificate excludes it in the certified tail.
#include <map>
#include <optional>
#include <vector>

#include "bladerow/flutter/flutter_search.hpp"
#include "flutter/mode_set.hpp"

namespace bladerow::detail {

/// The critical search on the least-stable subset (FlutterSearchMode::Critical on a row that
/// takes the least-stable path; docs/flutter.md section 3b): the all-branch locus from k_max
/// down, stopped at the first grid point k below which no eigenvalue of the row can cross
/// slower than the best onset so far. A crossing inside a step [k_j, k_j+1] has
/// V = nu_bar / k >= nu_bar / k_j+1 (eq. 13), and every eigenvalue's nu_bar at a grid point is
/// at least the Bauer-Fike floor f (fast/least_stable_bound.hpp). The floor is sampled at
/// kSubsteps + 1 points per grid step (equal in ln k) and taken to stay above
/// nu_low = min(f_a, f_b) - |f_a - f_b| between two neighbouring samples k_a < k_b (it moves
/// smoothly in k, as the critical scan's step rule assumes); covers() tests nu_low / k_b > V
/// on every sub-interval below k. The floors are evaluated once per sample, from the top down
/// and only as far as needed (a tuned symbol each: O(N d^3), no eigen-solve of the row).
class FrequencyFloorStop {
 public:
  FrequencyFloorStop(const BladeRow& row, AeroCache& aero, std::vector<double> grid);
  /// No eigenvalue of a step below the grid point k can cross at a speed <= `speed`. False
  /// where some floor is unavailable (mistuned axes: the search then traces down to k_min).
  bool covers(double k, double speed);
  int evaluations() const { return evaluations_; }

 private:
  static constexpr int kSubsteps = 2;
  double floor_at(double k);
  const BladeRow& row_;
  AeroCache& aero_;
  std::vector<double> grid_;         // ascending
  std::map<double, double> floors_;  // k -> floor, evaluated
  int evaluations_ = 0;
};

/// The critical search on the one-group model (model.groups() == 1, every eigenvalue): a summary
/// with status, crossings (the refined onsets, by speed), critical_index, locus_points, search,
/// scan_stop_k, tail_certificate and certificate_solves set (the caller fills in the rest).
/// Empty when a branch is unstable at k_max (the caller then runs the all-branch search, which
/// reports UnstableAtKMax with every crossing).
std::optional<FlutterSummary> critical_scan(const BladeRow& row, const SpectralModel& model,
                                            AeroCache& aero, const FlutterOptions& options,
                                            SolveCounters& counters);

}  // namespace bladerow::detail
