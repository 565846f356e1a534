#include "bladerow/flutter/flutter_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/flutter/k_grid.hpp"
#include "flutter/critical_scan.hpp"
#include "flutter/crossing_refinement.hpp"
#include "flutter/tracker.hpp"
#include "structure/validation.hpp"

namespace bladerow {

bool FlutterOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = "FlutterOptions: " + message;
    return false;
  };
  std::string locus_error;
  if (!locus.IsValid(&locus_error)) return fail("locus: " + locus_error);
  if (!std::isfinite(mu_tolerance) || !(mu_tolerance > 0.0)) {
    return fail("mu_tolerance must be finite and > 0 (got " + detail::format_value(mu_tolerance) +
                ")");
  }
  if (max_iterations < 1) {
    return fail("max_iterations must be >= 1 (got " + std::to_string(max_iterations) + ")");
  }
  if (dominant_phases < 1) {
    return fail("dominant_phases must be >= 1 (got " + std::to_string(dominant_phases) + ")");
  }
  return true;
}

void FlutterOptions::validate() const {
  std::string error;
  if (!IsValid(&error)) throw std::invalid_argument(error);
}

std::string ToString(FlutterSearchMode mode) {
  switch (mode) {
    case FlutterSearchMode::Automatic:
      return "automatic";
    case FlutterSearchMode::AllBranches:
      return "all-branches";
    case FlutterSearchMode::Critical:
      return "critical";
  }
  throw std::invalid_argument("ToString(FlutterSearchMode): unknown value");
}

FlutterSearchMode FlutterSearchModeFromString(const std::string& name) {
  for (FlutterSearchMode m : {FlutterSearchMode::Automatic, FlutterSearchMode::AllBranches,
                              FlutterSearchMode::Critical}) {
    if (ToString(m) == name) return m;
  }
  throw std::invalid_argument("FlutterSearchMode: '" + name +
                              "' is not one of automatic, all-branches, critical");
}

double FlutterSummary::flutter_speed() const {
  const FlutterCrossing* c = critical();
  if (!c) {
    throw std::logic_error("FlutterSummary::flutter_speed: no flutter crossing (status " +
                           ToString(status) + ")");
  }
  return c->speed;
}

namespace {

// Unrefined crossings of larger rows carry no mode shapes: a 4096-blade alternating row has
// thousands of crossings, 256 KiB of shapes each (flutter_crossing.hpp).
constexpr int kShapedEstimatesUpTo = 256;

struct Bracket {
  int branch;
  int group_size;
  detail::BranchSample lo, hi;  // lower and higher k
};

std::vector<PhaseContent> dominant_phases(const Eigenmode& mode, int count) {
  const int n = static_cast<int>(mode.wave_content.size());
  std::vector<PhaseContent> all;
  all.reserve(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    all.push_back(PhaseContent{r, 360.0 * r / n, mode.wave_content(r)});
  }
  std::stable_sort(all.begin(), all.end(), [](const PhaseContent& x, const PhaseContent& y) {
    return x.content > y.content;
  });
  // Waves at rounding level (e.g. every r but one of a tuned mode) are not reported.
  const double floor = all.empty() ? 0.0 : 1e-8 * all.front().content;
  std::size_t keep = 0;
  while (keep < all.size() && keep < static_cast<std::size_t>(count) && all[keep].content > floor) {
    ++keep;
  }
  all.resize(keep);
  return all;
}

/// FlutterSearchMode's rule: the critical scan needs one group holding every eigenvalue.
bool use_critical_scan(const detail::SpectralModel& model, const FlutterOptions& options) {
  if (model.groups() != 1 || !model.all_branches()) return false;
  switch (options.search) {
    case FlutterSearchMode::AllBranches:
      return false;
    case FlutterSearchMode::Critical:
      return true;
    case FlutterSearchMode::Automatic:
      return false;  // flutter_search.hpp: callers of refine_all = false read the estimates
  }
  return false;
}

/// The least-stable subset under FlutterSearchMode::Critical: the locus with the frequency
/// floor's stop (critical_scan.hpp, FrequencyFloorStop).
bool subset_critical(const detail::SpectralModel& model, const FlutterOptions& options) {
  return options.search == FlutterSearchMode::Critical && !model.all_branches() &&
         model.path() == "least-stable";
}
/// The stop uses the best onset estimate times this (the refined speed is checked after).
constexpr double kFloorStopMargin = 1.05;

/// Sorts the crossings by speed and sets critical_index (the first onset) and the status
/// (flutter_status.hpp).
void set_critical_and_status(FlutterSummary& summary) {
  std::stable_sort(
      summary.crossings.begin(), summary.crossings.end(),
      [](const FlutterCrossing& x, const FlutterCrossing& y) { return x.speed < y.speed; });
  for (std::size_t i = 0; i < summary.crossings.size(); ++i) {
    if (summary.crossings[i].direction == CrossingDirection::Onset) {
      summary.critical_index = static_cast<int>(i);
      break;
    }
  }
  if (summary.crossings.empty()) {
    summary.status = summary.unstable_at_k_max.empty() ? FlutterStatus::StableOverRange
                                                       : FlutterStatus::UnstableOverRange;
  } else if (!summary.unstable_at_k_max.empty() || !summary.critical_index) {
    summary.status = FlutterStatus::UnstableAtKMax;
  } else {
    summary.status =
        summary.critical()->converged ? FlutterStatus::Flutter : FlutterStatus::NotConverged;
  }
}

/// The fields every search sets the same way.
void finish(FlutterSummary& summary, const BladeRow& row, const detail::SpectralModel& model,
            const FlutterOptions& options, AeroCache& aero, const detail::SolveCounters& counters,
            int aero_evaluations, double aero_seconds,
            std::chrono::steady_clock::time_point start) {
  summary.k_min = options.locus.k_min;
  summary.k_max = options.locus.k_max;
  summary.blades = row.size();
  summary.groups = model.groups();
  summary.eigen_solver = options.locus.eigen.name;
  summary.path = model.path();
  summary.all_branches = model.all_branches();
  summary.uncertified_solves = model.uncertified_solves();
  summary.continued_solves = model.continued_solves();
  summary.certified = summary.all_branches || summary.uncertified_solves == 0;
  summary.eigen_solves = counters.eigen_solves;
  summary.value_solves = counters.value_solves;
  summary.local_solves = counters.local_solves;
  summary.eigen_seconds = counters.eigen_seconds;
  summary.aero_evaluations = aero.evaluations() - aero_evaluations;
  summary.aero_seconds = aero.seconds() - aero_seconds;
  summary.total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

FlutterSummary find_flutter(const BladeRow& row, AeroCache& aero, const FlutterOptions& options) {
  options.validate();
  row.validate();
  const auto start = std::chrono::steady_clock::now();
  const int aero_evaluations = aero.evaluations();
  const double aero_seconds = aero.seconds();
  detail::SolveCounters counters;
  const std::unique_ptr<detail::SpectralModel> model =
      detail::make_spectral_model(row, options.locus.eigen);
  if (use_critical_scan(*model, options)) {
    std::optional<FlutterSummary> scan =
        detail::critical_scan(row, *model, aero, options, counters);
    if (scan) {
      for (FlutterCrossing& c : scan->crossings) {
        c.dominant_phases = dominant_phases(c.mode, options.dominant_phases);
      }
      scan->branches = model->group_size(0);
      finish(*scan, row, *model, options, aero, counters, aero_evaluations, aero_seconds, start);
      return *scan;
    }
    // A branch unstable at k_max: the all-branch search reports it with every crossing.
  }

  // 1-2. Locus and brackets: a branch whose mu_bar changes class (<= 0 / > 0) over a step.
  std::vector<Bracket> brackets;
  bool unstable_at_top = false, first_step = true;
  double best_onset_estimate = std::numeric_limits<double>::infinity();
  double lowest_nu = 0.0;  // min nu_bar of the last step's lower set
  auto on_step = [&](const detail::ModeSet& higher, const detail::ModeSet& lower,
                     const std::vector<int>& ids) {
    for (int b = 0; b < higher.size(); ++b) {
      const bool up = higher.frequency[static_cast<std::size_t>(b)].mu_bar > 0.0;
      const bool down = lower.frequency[static_cast<std::size_t>(b)].mu_bar > 0.0;
      unstable_at_top = unstable_at_top || (first_step && up);
      if (up != down) {
        brackets.push_back(Bracket{ids[static_cast<std::size_t>(b)], higher.size(),
                                   detail::sample_of(lower, b), detail::sample_of(higher, b)});
        if (down) {
          best_onset_estimate = std::min(
              best_onset_estimate, detail::estimate_speed(brackets.back().lo, brackets.back().hi));
        }
      }
    }
    first_step = false;
    lowest_nu = std::numeric_limits<double>::infinity();
    for (const ComplexFrequency& f : lower.frequency) lowest_nu = std::min(lowest_nu, f.nu_bar);
  };
  // The least-stable subset's critical search (critical_scan.hpp, FrequencyFloorStop): this
  // locus, stopped where no eigenvalue can cross slower than the best onset estimate (with a
  // margin; checked again against the refined speed below).
  const std::vector<double> grid =
      make_k_grid(options.locus.k_min, options.locus.k_max, options.locus.k_points,
                  options.locus.spacing, options.locus.breakpoints);
  std::optional<detail::FrequencyFloorStop> floor_stop;
  detail::StopRule stop;
  if (subset_critical(*model, options)) {
    floor_stop.emplace(row, aero, grid);
    // The floor at k is at most the lowest nu_bar found there: where even that is below the
    // speed's nu_bar, the step below cannot be covered (no floor is evaluated).
    stop = [&](double k) {
      const double speed = kFloorStopMargin * best_onset_estimate;
      return !unstable_at_top && lowest_nu > speed * k && floor_stop->covers(k, speed);
    };
  }
  // Steps are halved only where an ambiguity could change a bracket (tracker.hpp), except on
  // the dense E-matrix reference path, which keeps every branch continuous as in issue 5.
  const bool stability_only = model->path() != ToString(EigenBackend::DenseEMatrix);
  detail::LocusTrace trace =
      detail::trace_locus(*model, aero, options.locus, on_step, counters, stability_only, stop);
  RootLocus& locus = trace.locus;

  FlutterSummary summary;
  summary.branches = locus.branches;
  summary.locus_points = static_cast<int>(locus.k.size());
  summary.ambiguous_steps = locus.ambiguous_steps;
  for (int b = 0; b < locus.branches; ++b) {
    if (locus.points.back()[static_cast<std::size_t>(b)].frequency.mu_bar > 0.0) {
      summary.unstable_at_k_max.push_back(b);
    }
  }

  // 3. Refinement. Onset: unstable at the lower k (the higher speed).
  auto direction_of = [](const Bracket& br) {
    return br.lo.mu_bar() > 0.0 ? CrossingDirection::Onset : CrossingDirection::Recovery;
  };
  const double lowest_onset_estimate = best_onset_estimate;  // over the onset brackets
  for (const Bracket& br : brackets) {
    const CrossingDirection direction = direction_of(br);
    // Without refine_all: only onset brackets whose estimate is within 10 % of the lowest.
    const bool refine =
        options.refine_all || (direction == CrossingDirection::Onset &&
                               detail::estimate_speed(br.lo, br.hi) <= 1.1 * lowest_onset_estimate);
    FlutterCrossing crossing =
        refine ? detail::refine_crossing(*model, aero, options.locus, br.lo, br.hi, br.group_size,
                                         options.mu_tolerance, options.max_iterations, counters)
               : detail::estimate_crossing(*model, aero, br.lo, br.hi,
                                           row.size() <= kShapedEstimatesUpTo);
    crossing.branch = br.branch;
    crossing.direction = direction;
    crossing.dominant_phases = dominant_phases(crossing.mode, options.dominant_phases);
    summary.crossings.push_back(std::move(crossing));
  }
  set_critical_and_status(summary);  // 4.

  if (floor_stop) {
    summary.search = "critical";
    summary.scan_stop_k = locus.k.front();
    // The stop was taken on the estimate: a refined critical speed it does not cover (an
    // estimate off by more than the margin) runs the all-branch search instead.
    if (trace.stopped && summary.critical() &&
        !floor_stop->covers(summary.scan_stop_k, summary.critical()->speed)) {
      FlutterOptions all = options;
      all.search = FlutterSearchMode::AllBranches;
      return find_flutter(row, aero, all);
    }
  }
  finish(summary, row, *model, options, aero, counters, aero_evaluations, aero_seconds, start);
  if (options.keep_locus) summary.locus = std::move(locus);
  return summary;
}

FlutterSummary find_flutter(const BladeRow& row, const CascadeGeometry& geometry,
                            const FlutterOptions& options, const AeroOptions& aero_options) {
  row.validate();
  options.validate();
  AeroCache aero(interpolated_whitehead_aero(geometry, row.size(), row.blades.front().a,
                                             options.locus.k_min, options.locus.k_max,
                                             aero_options));
  return find_flutter(row, aero, options);
}

}  // namespace bladerow
