#include "flutter/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "flutter/branch_matching.hpp"

namespace bladerow::detail {

namespace {

using cd = std::complex<double>;

/// The step length in the grid's own measure (ln k or k).
double step_measure(double k0, double k1, KSpacing spacing) {
  return spacing == KSpacing::Logarithmic ? std::abs(std::log(k1 / k0)) : std::abs(k1 - k0);
}

void record(RootLocus& locus, const ModeSet& set, const std::vector<char>& ambiguous,
            bool keep_modes) {
  locus.k.push_back(set.k);
  std::vector<BranchPoint> points;
  points.reserve(set.modes.size());
  for (std::size_t b = 0; b < set.modes.size(); ++b) {
    const Eigenmode& m = set.modes[b];
    points.push_back(
        BranchPoint{m.gamma, m.frequency, m.dominant_r, !ambiguous.empty() && ambiguous[b] != 0});
  }
  locus.points.push_back(std::move(points));
  if (keep_modes) locus.modes.push_back(set.modes);
}

}  // namespace

RootLocus trace_locus(const BladeRow& row, AeroCache& aero, const RootLocusOptions& options,
                      const StepCallback& on_step, SolveCounters& counters) {
  const double aero_start = aero.seconds();
  const SolveCounters start_counters = counters;
  const std::vector<double> grid =
      make_k_grid(options.k_min, options.k_max, options.k_points, options.spacing);

  RootLocus locus;
  // Traced from k_max (low speed) down to k_min; branch b = the solver's b-th mode at k_max.
  ModeSet current = solve_modes(row, aero, options.eigen, grid.back(), 0, counters);
  const int n = current.size();
  locus.branches = n;
  record(locus, current, {}, options.keep_modes);

  std::optional<std::pair<double, std::vector<cd>>> previous;  // (k, gamma) one step back
  struct Pending {
    double k;
    std::optional<ModeSet> solved;
  };
  for (std::size_t g = grid.size() - 1; g-- > 0;) {
    const double min_step = step_measure(grid[g + 1], grid[g], options.spacing) /
                            std::ldexp(1.0, options.tracking.max_bisections);
    std::vector<Pending> pending{{grid[g], std::nullopt}};
    while (!pending.empty()) {
      Pending& target = pending.back();
      if (!target.solved) {
        target.solved = solve_modes(row, aero, options.eigen, target.k, n, counters);
      }
      // Linear extrapolation of every branch to the target k (branch_tracking.hpp).
      std::vector<cd> predicted = current.gamma;
      if (previous) {
        const double t = (target.k - current.k) / (current.k - previous->first);
        for (int b = 0; b < n; ++b) {
          predicted[b] += t * (current.gamma[b] - previous->second[b]);
        }
      }
      const BranchMatch match =
          match_branches(predicted, current.vectors, *target.solved, options.tracking);
      const double step = step_measure(current.k, target.k, options.spacing);
      if (match.ambiguous_count > 0 && step > min_step * (1.0 + 1e-9)) {
        const double mid = k_midpoint(target.k, current.k, options.spacing);
        pending.push_back({mid, std::nullopt});
        ++locus.inserted_points;
        continue;
      }
      if (match.ambiguous_count > 0) ++locus.ambiguous_steps;
      ModeSet next = reorder(std::move(*target.solved), match.index);
      pending.pop_back();
      if (on_step) on_step(current, next);
      record(locus, next, match.ambiguous, options.keep_modes);
      previous.emplace(current.k, current.gamma);
      current = std::move(next);
    }
  }

  // Ascending k for the user.
  std::reverse(locus.k.begin(), locus.k.end());
  std::reverse(locus.points.begin(), locus.points.end());
  std::reverse(locus.modes.begin(), locus.modes.end());
  locus.eigen_solves = counters.eigen_solves - start_counters.eigen_solves;
  locus.eigen_seconds = counters.eigen_seconds - start_counters.eigen_seconds;
  locus.aero_seconds = aero.seconds() - aero_start;
  return locus;
}

}  // namespace bladerow::detail
