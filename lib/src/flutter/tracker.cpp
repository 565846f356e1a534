#include "flutter/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <utility>

#include "flutter/branch_matching.hpp"

namespace bladerow::detail {

namespace {

using cd = std::complex<double>;
using Gammas = std::vector<std::vector<cd>>;  // per group, per branch

/// The step length in the grid's own measure (ln k or k).
double step_measure(double k0, double k1, KSpacing spacing) {
  return spacing == KSpacing::Logarithmic ? std::abs(std::log(k1 / k0)) : std::abs(k1 - k0);
}

/// Global ids at the first k: every mode of every group, least stable first.
std::vector<std::vector<int>> initial_ids(const std::vector<ModeSet>& sets) {
  struct Entry {
    int group, index;
    ComplexFrequency f;
  };
  std::vector<Entry> all;
  for (const ModeSet& s : sets) {
    for (int i = 0; i < s.size(); ++i) {
      all.push_back(Entry{s.group, i, s.frequency[static_cast<std::size_t>(i)]});
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const Entry& x, const Entry& y) {
    if (x.f.mu_bar != y.f.mu_bar) return x.f.mu_bar > y.f.mu_bar;
    return x.f.nu_bar > y.f.nu_bar;
  });
  std::vector<std::vector<int>> ids(sets.size());
  for (std::size_t g = 0; g < sets.size(); ++g) ids[g].resize(sets[g].gamma.size());
  for (std::size_t b = 0; b < all.size(); ++b) {
    ids[static_cast<std::size_t>(all[b].group)][static_cast<std::size_t>(all[b].index)] =
        static_cast<int>(b);
  }
  return ids;
}

void record(RootLocus& locus, const SpectralModel& model, AeroCache& aero,
            const std::vector<ModeSet>& sets, const std::vector<std::vector<int>>& ids,
            const std::vector<std::vector<char>>& ambiguous, bool keep_modes) {
  const double k = sets.front().k;
  locus.k.push_back(k);
  std::vector<BranchPoint> points(static_cast<std::size_t>(locus.branches));
  std::vector<Eigenmode> modes(keep_modes ? static_cast<std::size_t>(locus.branches) : 0);
  for (std::size_t g = 0; g < sets.size(); ++g) {
    const ModeSet& s = sets[g];
    for (int i = 0; i < s.size(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const auto b = static_cast<std::size_t>(ids[g][ui]);
      const bool amb = !ambiguous.empty() && ambiguous[g][ui] != 0;
      points[b] = BranchPoint{s.gamma[ui], s.frequency[ui], s.dominant_r[ui], amb};
      if (keep_modes) {
        modes[b] = model.mode(s.group, aero.table(k), s.gamma[ui], s.vectors.col(i));
      }
    }
  }
  locus.points.push_back(std::move(points));
  if (keep_modes) locus.modes.push_back(std::move(modes));
}

/// stability_only (tracker.hpp): an ambiguous match is forgiven when the branch's previous
/// mu_bar and every new eigenvalue within twice the matched distance of its prediction (the
/// candidates it could have been confused with) are on the same side of mu_bar = 0.
void forgive_same_class(BranchMatch& match, const std::vector<cd>& predicted,
                        const ModeSet& previous, const ModeSet& next) {
  for (std::size_t i = 0; i < match.ambiguous.size(); ++i) {
    if (!match.ambiguous[i]) continue;
    const bool unstable = previous.frequency[i].mu_bar > 0.0;
    const auto j = static_cast<std::size_t>(match.index[i]);
    const double reach = 2.0 * std::abs(next.gamma[j] - predicted[i]);
    bool same = true;
    for (std::size_t c = 0; c < next.gamma.size() && same; ++c) {
      if (std::abs(next.gamma[c] - predicted[i]) <= reach) {
        same = (next.frequency[c].mu_bar > 0.0) == unstable;
      }
    }
    if (same) {
      match.ambiguous[i] = 0;
      --match.ambiguous_count;
    }
  }
}

Gammas gammas_of(const std::vector<ModeSet>& sets) {
  Gammas out;
  out.reserve(sets.size());
  for (const ModeSet& s : sets) out.push_back(s.gamma);
  return out;
}

}  // namespace

LocusTrace trace_locus(const SpectralModel& model, AeroCache& aero, const RootLocusOptions& options,
                       const StepCallback& on_step, SolveCounters& counters, bool stability_only,
                       const StopRule& stop) {
  const double aero_start = aero.seconds();
  const SolveCounters start_counters = counters;
  const std::vector<double> grid = make_k_grid(options.k_min, options.k_max, options.k_points,
                                               options.spacing, options.breakpoints);

  LocusTrace trace;
  RootLocus& locus = trace.locus;
  // Traced from k_max (low speed) down to k_min.
  std::vector<ModeSet> current = solve_row(model, aero, grid.back(), {}, counters);
  for (const ModeSet& s : current) trace.group_sizes.push_back(s.size());
  trace.ids = initial_ids(current);
  locus.branches = std::accumulate(trace.group_sizes.begin(), trace.group_sizes.end(), 0);
  record(locus, model, aero, current, trace.ids, {}, options.keep_modes);

  std::optional<std::pair<double, Gammas>> previous;  // (k, gamma) one step back
  struct Pending {
    double k;
    std::optional<std::vector<ModeSet>> solved;
  };
  const std::size_t groups = current.size();
  for (std::size_t g = grid.size() - 1; g-- > 0;) {
    const double min_step = step_measure(grid[g + 1], grid[g], options.spacing) /
                            std::ldexp(1.0, options.tracking.max_bisections);
    std::vector<Pending> pending{{grid[g], std::nullopt}};
    while (!pending.empty()) {
      Pending& target = pending.back();
      if (!target.solved) {
        target.solved = solve_row(model, aero, target.k, trace.group_sizes, counters);
      }
      // Linear extrapolation of every branch to the target k (branch_tracking.hpp).
      const double t =
          previous ? (target.k - current.front().k) / (current.front().k - previous->first) : 0.0;
      std::vector<BranchMatch> matches(groups);
      int ambiguous = 0;
      for (std::size_t q = 0; q < groups; ++q) {
        std::vector<cd> predicted = current[q].gamma;
        if (previous) {
          for (std::size_t b = 0; b < predicted.size(); ++b) {
            predicted[b] += t * (current[q].gamma[b] - previous->second[q][b]);
          }
        }
        matches[q] =
            match_branches(predicted, current[q].vectors, (*target.solved)[q], options.tracking);
        if (stability_only) {
          forgive_same_class(matches[q], predicted, current[q], (*target.solved)[q]);
        }
        ambiguous += matches[q].ambiguous_count;
      }
      const double step = step_measure(current.front().k, target.k, options.spacing);
      if (ambiguous > 0 && step > min_step * (1.0 + 1e-9)) {
        const double mid = k_midpoint(target.k, current.front().k, options.spacing);
        pending.push_back({mid, std::nullopt});
        ++locus.inserted_points;
        continue;
      }
      if (ambiguous > 0) ++locus.ambiguous_steps;
      std::vector<ModeSet> next;
      next.reserve(groups);
      std::vector<std::vector<char>> flags(groups);
      for (std::size_t q = 0; q < groups; ++q) {
        next.push_back(reorder(std::move((*target.solved)[q]), matches[q].index));
        flags[q] = std::move(matches[q].ambiguous);
      }
      pending.pop_back();
      if (on_step) {
        for (std::size_t q = 0; q < groups; ++q) on_step(current[q], next[q], trace.ids[q]);
      }
      record(locus, model, aero, next, trace.ids, flags, options.keep_modes);
      previous.emplace(current.front().k, gammas_of(current));
      current = std::move(next);
    }
    if (g > 0 && stop && stop(grid[g])) {
      trace.stopped = true;
      break;
    }
  }

  // Ascending k for the user.
  std::reverse(locus.k.begin(), locus.k.end());
  std::reverse(locus.points.begin(), locus.points.end());
  std::reverse(locus.modes.begin(), locus.modes.end());
  locus.eigen_solves = counters.eigen_solves - start_counters.eigen_solves;
  locus.eigen_seconds = counters.eigen_seconds - start_counters.eigen_seconds;
  locus.aero_seconds = aero.seconds() - aero_start;
  return trace;
}

}  // namespace bladerow::detail
