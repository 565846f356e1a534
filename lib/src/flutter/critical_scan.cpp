#include "flutter/critical_scan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "fast/least_stable_bound.hpp"
#include "flutter/crossing_refinement.hpp"
#include "flutter/cusp_sides.hpp"
#include "flutter/tail_certificate.hpp"
#include "flutter/tracker.hpp"

namespace bladerow::detail {

namespace {

using cd = std::complex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The eigenvalues of the row at one grid point.
struct ScanPoint {
  double k = 0.0;
  std::vector<cd> gamma;
  std::vector<ComplexFrequency> f;
  int unstable = 0;
  double nu_min = kInf;
};

ScanPoint point_of(double k, const std::vector<cd>& gamma) {
  ScanPoint p;
  p.k = k;
  p.gamma = gamma;
  for (const cd g : p.gamma) {
    p.f.push_back(frequency_from_gamma(g));
    p.unstable += p.f.back().mu_bar > 0.0 ? 1 : 0;
    p.nu_min = std::min(p.nu_min, p.f.back().nu_bar);
  }
  return p;
}

ScanPoint scan_point(const SpectralModel& model, AeroCache& aero, double k,
                     SolveCounters& counters) {
  const AeroTable& table = aero.table(k);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<cd> gamma = model.eigenvalues(0, k, table);
  counters.eigen_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++counters.eigen_solves;
  ++counters.value_solves;
  return point_of(k, gamma);
}

/// Eigenvalue j of `from` may change class over the step: some eigenvalue of `to` within twice
/// its nearest distance has the other class. Then *nu_low is the bound of the header.
bool may_change_class(const ScanPoint& from, std::size_t j, const ScanPoint& to, double* nu_low) {
  // Squared distances (std::norm): std::abs's hypot was ~9 % of the N = 56 search.
  double nearest = kInf;
  for (const cd g : to.gamma) nearest = std::min(nearest, std::norm(g - from.gamma[j]));
  const double reach = 2.0 * std::sqrt(nearest) + 1e-12 * std::max(1.0, std::abs(from.gamma[j]));
  const bool unstable = from.f[j].mu_bar > 0.0;
  bool change = false;
  double lo = from.f[j].nu_bar, hi = lo;
  for (std::size_t c = 0; c < to.gamma.size(); ++c) {
    if (std::norm(to.gamma[c] - from.gamma[j]) > reach * reach) continue;
    change = change || (to.f[c].mu_bar > 0.0) != unstable;
    lo = std::min(lo, to.f[c].nu_bar);
    hi = std::max(hi, to.f[c].nu_bar);
  }
  *nu_low = lo - (hi - lo);
  return change;
}

/// The step (hi, lo) may hold an onset slower than `best` (the header's rule).
bool step_matters(const ScanPoint& hi, const ScanPoint& lo, double best) {
  bool any_change = false;
  for (const auto* pair : {&hi, &lo}) {
    const ScanPoint& from = *pair;
    const ScanPoint& to = pair == &hi ? lo : hi;
    for (std::size_t j = 0; j < from.gamma.size(); ++j) {
      double nu_low = 0.0;
      if (!may_change_class(from, j, to, &nu_low)) continue;
      any_change = true;
      if (nu_low < best * hi.k) return true;
    }
  }
  return hi.unstable != lo.unstable && !any_change;
}

struct ScanState {
  double best = kInf;
  std::vector<FlutterCrossing> crossings;
  int locus_points = 1;
};

/// Traces [k_lo, k_hi] with every branch and refines the onset brackets that may be slower
/// than the best crossing so far. Returns the trace's solve at k_lo (with vectors), which the
/// tail certificate can start from.
ModeSet resolve_step(const SpectralModel& model, AeroCache& aero, const FlutterOptions& options,
                     double k_lo, double k_hi, ScanState& state, SolveCounters& counters) {
  RootLocusOptions step = options.locus;
  step.k_min = k_lo;
  step.k_max = k_hi;
  step.k_points = 2;
  step.keep_modes = false;
  struct Bracket {
    int branch, group_size;
    BranchSample lo, hi;
    double bound;
  };
  std::vector<Bracket> brackets;
  ModeSet lowest;
  auto on_step = [&](const ModeSet& higher, const ModeSet& lower, const std::vector<int>& ids) {
    lowest = lower;  // the steps come from k_hi down: the last one ends at k_lo
    for (int b = 0; b < higher.size(); ++b) {
      const auto ub = static_cast<std::size_t>(b);
      if (higher.frequency[ub].mu_bar > 0.0 || !(lower.frequency[ub].mu_bar > 0.0)) continue;
      const double nu_a = higher.frequency[ub].nu_bar, nu_b = lower.frequency[ub].nu_bar;
      const double nu_low = std::min(nu_a, nu_b) - std::abs(nu_a - nu_b);
      brackets.push_back(Bracket{ids[ub], higher.size(), sample_of(lower, b), sample_of(higher, b),
                                 nu_low / higher.k});
    }
  };
  const LocusTrace trace = trace_locus(model, aero, step, on_step, counters, true);
  state.locus_points += static_cast<int>(trace.locus.k.size()) - 1;
  std::stable_sort(brackets.begin(), brackets.end(),
                   [](const Bracket& x, const Bracket& y) { return x.bound < y.bound; });
  for (const Bracket& br : brackets) {
    if (!(br.bound < state.best)) continue;
    FlutterCrossing c = refine_crossing(model, aero, step, br.lo, br.hi, br.group_size,
                                        options.mu_tolerance, options.max_iterations, counters);
    c.branch = br.branch;
    c.direction = CrossingDirection::Onset;
    state.best = std::min(state.best, c.speed);
    state.crossings.push_back(std::move(c));
  }
  return lowest;
}

/// The tail certificate (tail_certificate.hpp) from grid[at], then from the lowest grid point
/// each piece covers, while a piece covers at least one grid step. The first piece starts from
/// `start` (a solve with vectors at grid[at]) when there is one. Returns true when it reached
/// grid[0]; otherwise `at` and `previous` are the last piece's point.
bool certify_tail(const BladeRow& row, const SpectralModel& model, AeroCache& aero,
                  const std::vector<double>& grid, const std::vector<double>& breakpoints,
                  double best, std::size_t& at, ScanPoint& previous, std::optional<ModeSet> start,
                  FlutterSummary& out, SolveCounters& counters) {
  for (;;) {
    const double k = grid[at];
    if (!start || start->k != k) {
      start = solve_group(model, aero.table(k), 0, k, model.group_size(0), counters);
      ++out.certificate_solves;
      previous = point_of(k, start->gamma);
    }
    const double reach = certified_down_to(row, start->gamma, start->vectors, k, grid.front(), best,
                                           aero, breakpoints);
    start.reset();
    if (reach <= grid.front()) return true;
    std::size_t j = at;
    while (j > 0 && grid[j - 1] >= reach) --j;
    if (j == at) return false;
    at = j;
  }
}

}  // namespace

FrequencyFloorStop::FrequencyFloorStop(const BladeRow& row, AeroCache& aero,
                                       std::vector<double> grid)
    : row_(row), aero_(aero), grid_(std::move(grid)) {}

double FrequencyFloorStop::floor_at(double k) {
  const auto [it, inserted] = floors_.try_emplace(k, 0.0);
  if (inserted) {
    it->second = least_stable_nu_bar_floor(row_, aero_.evaluate(k));
    ++evaluations_;
  }
  return it->second;
}

bool FrequencyFloorStop::covers(double k, double speed) {
  const auto at = std::find(grid_.begin(), grid_.end(), k);
  if (at == grid_.end() || !(speed < kInf)) return false;
  for (auto j = static_cast<std::size_t>(at - grid_.begin()); j-- > 0;) {
    // kSubsteps sub-intervals per grid step, equal in ln k (k > 0), from the top down.
    const double ratio = grid_[j + 1] / grid_[j];
    double k_hi = grid_[j + 1], hi = floor_at(k_hi);
    for (int i = kSubsteps - 1; i >= 0; --i) {
      const double k_lo = i == 0 ? grid_[j] : grid_[j] * std::pow(ratio, double(i) / kSubsteps);
      const double lo = floor_at(k_lo);
      const double nu_low = std::min(lo, hi) - std::abs(lo - hi);
      if (!(nu_low > speed * k_hi)) return false;
      k_hi = k_lo;
      hi = lo;
    }
  }
  return true;
}

std::optional<FlutterSummary> critical_scan(const BladeRow& row, const SpectralModel& model,
                                            AeroCache& aero, const FlutterOptions& options,
                                            SolveCounters& counters) {
  const RootLocusOptions& lo = options.locus;
  const std::vector<double> grid =
      make_k_grid(lo.k_min, lo.k_max, lo.k_points, lo.spacing, lo.breakpoints);
  ScanPoint previous = scan_point(model, aero, grid.back(), counters);
  if (previous.unstable > 0) return std::nullopt;

  // The certificate needs H's own eigenvectors (dense physical) and a common axis. It is tried
  // as soon as a crossing is known (from the resolved step's own solve at its lower end), and
  // after a piece that covers less than a step again after 1, 2, 4, ... more points, the
  // point it is tried at solved with vectors instead of eigenvalues only.
  const bool can_certify = model.path() == "dense-physical" && has_common_elastic_axis(row);
  FlutterSummary out;
  out.search = "critical";
  out.scan_stop_k = grid.front();
  ScanState state;
  CuspSides sides(row, aero, lo.breakpoints);
  std::size_t wait = 0, backoff = 1;
  std::size_t at = grid.size() - 1;     // the index of `previous`
  std::optional<ModeSet> with_vectors;  // a solve with vectors at grid[at], if the scan has one
  while (at > 0) {
    if (can_certify && wait == 0 && state.best < kInf) {
      if (certify_tail(row, model, aero, grid, lo.breakpoints, state.best, at, previous,
                       std::move(with_vectors), out, counters)) {
        out.scan_stop_k = grid[at];
        out.tail_certificate = true;
        break;
      }
      wait = backoff;
      backoff *= 2;
    }
    with_vectors.reset();
    const double k = grid[at - 1];
    ScanPoint current;
    if (can_certify && state.best < kInf && wait == 1) {
      with_vectors = solve_group(model, aero.table(k), 0, k, model.group_size(0), counters);
      ++out.certificate_solves;
      current = point_of(k, with_vectors->gamma);
    } else {
      current = scan_point(model, aero, k, counters);
    }
    ++state.locus_points;
    // A flagged side of a breakpoint (cusp_sides.hpp) is stepped through its extra points.
    for (const double x : sides.points_inside(current.k, previous.k, state.best)) {
      ScanPoint inside = scan_point(model, aero, x, counters);
      ++state.locus_points;
      ++out.side_points;
      if (step_matters(previous, inside, state.best)) {
        resolve_step(model, aero, options, inside.k, previous.k, state, counters);
      }
      previous = std::move(inside);
    }
    if (step_matters(previous, current, state.best)) {
      ModeSet lowest = resolve_step(model, aero, options, current.k, previous.k, state, counters);
      if (!with_vectors && lowest.k == k) with_vectors = std::move(lowest);
    }
    previous = std::move(current);
    --at;
    if (wait > 0) --wait;
  }

  std::stable_sort(
      state.crossings.begin(), state.crossings.end(),
      [](const FlutterCrossing& x, const FlutterCrossing& y) { return x.speed < y.speed; });
  out.crossings = std::move(state.crossings);
  out.locus_points = state.locus_points;
  out.side_probes = sides.probes();
  out.flagged_sides = sides.flagged_sides();
  if (out.crossings.empty()) {
    out.status = FlutterStatus::StableOverRange;
  } else {
    out.critical_index = 0;
    out.status =
        out.crossings.front().converged ? FlutterStatus::Flutter : FlutterStatus::NotConverged;
  }
  return out;
}

}  // namespace bladerow::detail
