// solve_flutter: find_flutter on the problem's tables with the method's EigenBackend;
// solve_matched_flutter: the iteration on M of analysis.hpp around it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bladerow/analysis.hpp"
#include "bladerow/flutter/eigen_strategy.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "facade/checks.hpp"
#include "facade/layer_options.hpp"
#include "flutter/spectral_model.hpp"

namespace bladerow {
namespace {

/// Why EigenBackend::Automatic took `path` for `row` (its rule, eigen_strategy.hpp).
std::string automatic_reason(const BladeRow& row, const std::string& path) {
  const int unknowns = row.size() * dofs_per_blade(row.dof);
  if (path == "tuned") return "automatic: tuned row (N blocks of d)";
  if (path == "periodic") {
    return "automatic: blades repeat with period P = " +
           std::to_string(detail::mistuning_period(row)) + " < N";
  }
  const std::string size = "N d = " + std::to_string(unknowns);
  if (path == "dense-physical") return "automatic: no period below N, " + size + " <= 512";
  if (path == "secular") {
    return "automatic: no period below N, " + size + " > 512, " +
           std::to_string(detail::mistuned_blade_count(row)) +
           " mistuned blade(s) (every eigenvalue by the secular equation)";
  }
  return "automatic: no period below N, " + size + " > 512 (a least-stable subset)";
}

}  // namespace

std::optional<FlutterStatus> FlutterResult::outcome() const {
  if (!search) return std::nullopt;
  return search->status;
}

const std::vector<FlutterCrossing>& FlutterResult::crossings() const {
  static const std::vector<FlutterCrossing> none;
  return search ? search->crossings : none;
}

const FlutterCrossing* FlutterResult::critical() const {
  return search ? search->critical() : nullptr;
}

std::optional<double> FlutterResult::flutter_speed() const {
  if (!IsSolutionUsable() || critical() == nullptr) return std::nullopt;
  return critical()->speed;
}

std::string FlutterResult::FullReport() const {
  return search ? search->FullReport() : std::string();
}

FlutterResult solve_flutter(Problem& problem, const AnalysisOptions& options) {
  FlutterResult out;
  out.requested = out.method = options.method;
  detail::guarded(out, [&] {
    detail::require(detail::row_and_source_error(problem));
    detail::require(detail::k_range_error(problem.k_range));
    detail::require_serves(options.method, AnalysisKind::Flutter);
    const BladeRow& row = problem.row;
    FlutterOptions o = detail::layer_options(options.flutter);
    o.locus.k_min = problem.k_range.k_min;
    o.locus.k_max = problem.k_range.k_max;
    o.locus.k_points = problem.k_range.points;
    o.locus.spacing = problem.k_range.spacing;
    o.locus.eigen = make_eigen_strategy(*eigen_backend(options.method));
    // Grid points beside every k where the tables are not smooth (subsonic: the acoustic
    // resonances' square-root cusps, where a branch's mu_bar has its extreme; k_grid.hpp).
    o.locus.breakpoints = problem.aero.breakpoints(row.size(), o.locus.k_min, o.locus.k_max);
    AeroCache& aero =
        problem.aero.flutter_tables(row.size(), row.blades.front().a, o.locus.k_min, o.locus.k_max);
    const auto search = std::make_shared<const FlutterSummary>(find_flutter(row, aero, o));
    out.search = search;
    out.path = search->path;
    out.method = method_of(EigenBackendFromString(search->path));
    out.reason = options.method == Method::Automatic ? automatic_reason(row, out.path) : "forced";
    out.message = search->BriefReport();
    if (search->status == FlutterStatus::NotConverged) {
      out.status = Status::NotConverged;
    } else if (!search->certified) {
      out.status = Status::Uncertified;
    } else {
      out.status = Status::Converged;
    }
  });
  return out;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// State of the matched-point iteration: the problem, every search run, the best result.
struct MatchedRun {
  Problem& base;
  CascadeGeometry geometry;
  double a_inf;
  const AnalysisOptions& options;
  MatchedFlutterResult& out;

  /// g(M) = V_F(M) - M a_inf of one search (appended to out.searches); false when the search
  /// failed (out's status and message are then the search's).
  bool search(double mach, double& g) {
    Problem p = base;
    const AeroOptions o = base.aero.options();
    p.aero =
        mach == 0.0 ? AeroSource::whitehead(geometry, o) : AeroSource::subsonic(geometry, mach, o);
    FlutterResult f = solve_flutter(p, options);
    MatchedSearch s;
    s.mach = mach;
    if (!f.IsSolutionUsable()) {
      out.status = f.status;
      out.message = "the flutter search at M = " + detail::number(mach) + " failed: " + f.message;
      out.flutter = std::move(f);
      return false;
    }
    s.flutter_speed = f.flutter_speed();
    if (s.flutter_speed) s.k = f.critical()->k;
    s.residual = s.flutter_speed ? *s.flutter_speed - mach * a_inf : kInf;
    g = s.residual;
    out.searches.push_back(s);
    out.flutter = std::move(f);
    return true;
  }
  bool converged(double mach, double g) const {
    return std::isfinite(g) && std::abs(g) <= out_tolerance * mach * a_inf;
  }
  /// search(mach, g), then, when |g| is within tolerance, the matched point recorded. True
  /// when the iteration is over (the search failed or M is the matched point).
  bool finished_at(double mach, double& g) {
    if (!search(mach, g)) return true;
    if (!converged(mach, g)) return false;
    out.status = Status::Converged;
    out.matched = true;
    out.mach = mach;
    return true;
  }
  double out_tolerance = 0.0;
};

/// The bracket's end points: M, g(M) (its g halved by the Illinois rule), V_F(M).
struct End {
  double m, g, v;
};

/// Records the jump of V_F(M) between lo and hi (analysis.hpp MatchedFlutterResult::jump).
void record_jump(MatchedRun& run, const End& lo, const End& hi) {
  run.out.status = Status::Converged;
  run.out.jump = true;
  run.out.mach = hi.m;
  run.out.flutter_speed = hi.v;
  run.out.speed_below = lo.v;
  run.out.message = "no matched point: V_F(M) jumps from " + detail::number(lo.v) + " to " +
                    detail::number(hi.v) + " between M = " + detail::number(lo.m) + " and " +
                    detail::number(hi.m) +
                    " (the critical crossing changes branch); the row is stable at its own "
                    "speed below that M and flutters above it";
}

/// The matched point inside the bracket, g(lo) > 0 >= g(hi): the Illinois variant of regula
/// falsi (the retained end's g halved when the same end is kept twice), a bisection after two
/// steps that did not halve the bracket, and a jump of V_F declared when the bracket's secant slope
/// |g_hi - g_lo| / (hi - lo) exceeds kJumpSlope a_inf over a bracket below kJumpWidth.
void refine_matched(MatchedRun& run, End lo, End hi, int budget) {
  constexpr double kJumpWidth = 1e-4, kJumpSlope = 1e4;
  int kept = 0;  // +1: lo kept repeatedly, -1: hi kept repeatedly
  double width = hi.m - lo.m;
  double g_lo = lo.g, g_hi = hi.g;  // the Illinois-weighted values
  bool bisect = false;
  int slow = 0;  // steps since the bracket last halved
  for (int i = 0; i < budget; ++i) {
    if (hi.m - lo.m <= kJumpWidth && std::isfinite(lo.g) &&
        std::abs(hi.g - lo.g) > kJumpSlope * run.a_inf * (hi.m - lo.m)) {
      record_jump(run, lo, hi);
      return;
    }
    // A search without flutter (g = inf) at lo: bisect until g is finite.
    const double m = (bisect || !std::isfinite(g_lo)) ? 0.5 * (lo.m + hi.m)
                                                      : (lo.m * g_hi - hi.m * g_lo) / (g_hi - g_lo);
    double g = 0.0;
    if (run.finished_at(m, g)) return;
    const End e{m, g, g + m * run.a_inf};
    if (g > 0.0) {
      lo = e, g_lo = g;
      if (kept == -1) g_hi *= 0.5;
      kept = -1;
    } else {
      hi = e, g_hi = g;
      if (kept == 1 && std::isfinite(g_lo)) g_lo *= 0.5;
      kept = 1;
    }
    // Bisect after two steps that together did not halve the bracket.
    if (hi.m - lo.m <= 0.5 * width) {
      width = hi.m - lo.m;
      slow = 0;
    } else {
      ++slow;
    }
    bisect = slow >= 2;
    if (bisect) slow = 0, width = hi.m - lo.m;
  }
  run.out.status = Status::NotConverged;
  run.out.message = "no matched point to tolerance within max_searches";
}

/// g > 0 at M = 0 and at mach_max: V_F(M) need not be monotone (another crossing may become
/// critical in between), so the grid M_j = mach_max j / 8, j = 1 .. 7, is searched for a sign
/// change before concluding that there is no matched point below mach_max.
void scan_matched(MatchedRun& run, const MatchedFlutterOptions& o, int used) {
  constexpr int kScan = 8;
  const MatchedSearch& first = run.out.searches.front();
  End prev{first.mach, first.residual, first.residual + first.mach * run.a_inf};
  for (int j = 1; j < kScan; ++j, ++used) {
    if (used >= o.max_searches) {
      run.out.status = Status::NotConverged;
      run.out.message = "max_searches reached while scanning M for a sign change";
      return;
    }
    const double m = o.mach_max * j / kScan;
    double g = 0.0;
    if (run.finished_at(m, g)) return;
    if (g <= 0.0) {
      refine_matched(run, prev, {m, g, g + m * run.a_inf}, o.max_searches - used - 1);
      return;
    }
    prev = {m, g, g + m * run.a_inf};
  }
  run.out.status = Status::Converged;
  run.out.message = "no matched flutter point below mach_max = " + detail::number(o.mach_max) +
                    ": V_F(M) > M a_inf at M = 0, mach_max and mach_max j/8 (j = 1 .. 7); a "
                    "narrower window of flutter between these M is not excluded";
}

/// From M = 0 upwards until g changes sign (secant steps, expanded, capped at mach_max), then
/// refine_matched. Returns with out's status set.
void match(MatchedRun& run, const MatchedFlutterOptions& o) {
  double m0 = 0.0, g0 = 0.0;
  if (!run.search(m0, g0)) return;
  if (!std::isfinite(g0)) {
    run.out.status = Status::InvalidInput;
    run.out.message =
        "no flutter at M = 0 in problem.k_range: the matched iteration starts from "
        "the incompressible flutter speed";
    return;
  }
  double m1 = std::min(g0 / run.a_inf, o.mach_max), g1 = 0.0;
  for (int n = 1; n < o.max_searches; ++n) {
    if (run.finished_at(m1, g1)) return;
    if (g1 <= 0.0) {
      refine_matched(run, {m0, g0, g0 + m0 * run.a_inf}, {m1, g1, g1 + m1 * run.a_inf},
                     o.max_searches - n - 1);
      return;
    }
    if (m1 >= o.mach_max) {
      scan_matched(run, o, n + 1);
      return;
    }
    // Secant through the last two (both g > 0), expanded so that the next step overshoots.
    double next = o.mach_max;
    if (std::isfinite(g1) && std::isfinite(g0) && g1 < g0) {
      next = m1 + 1.5 * g1 * (m1 - m0) / (g0 - g1);
    }
    m0 = m1, g0 = g1;
    m1 = std::min(std::max(next, m1 + 0.01), o.mach_max);
  }
  run.out.status = Status::NotConverged;
  run.out.message = "no sign change of V_F(M) - M a_inf within max_searches";
}

}  // namespace

MatchedFlutterResult solve_matched_flutter(Problem& problem, double speed_of_sound,
                                           const MatchedFlutterOptions& matched,
                                           const AnalysisOptions& options) {
  MatchedFlutterResult out;
  out.requested = out.method = options.method;
  out.speed_of_sound = speed_of_sound;
  detail::guarded(out, [&] {
    const std::optional<CascadeGeometry> g = problem.aero.geometry();
    if (!g) {
      throw std::invalid_argument(
          "problem.aero: matched flutter needs a Whitehead or subsonic "
          "source (AeroSource::whitehead / subsonic), not '" +
          problem.aero.name() + "'");
    }
    if (!(speed_of_sound > 0.0) || !std::isfinite(speed_of_sound)) {
      throw std::invalid_argument("speed_of_sound must be > 0 and finite (is " +
                                  detail::number(speed_of_sound) + ")");
    }
    if (!(matched.mach_max > 0.0 && matched.mach_max < 1.0)) {
      throw std::invalid_argument("matched.mach_max must be in (0, 1) (is " +
                                  detail::number(matched.mach_max) + ")");
    }
    if (!(matched.tolerance > 0.0) || !std::isfinite(matched.tolerance)) {
      throw std::invalid_argument("matched.tolerance must be > 0 (is " +
                                  detail::number(matched.tolerance) + ")");
    }
    if (matched.max_searches < 3) {
      throw std::invalid_argument("matched.max_searches must be >= 3 (is " +
                                  std::to_string(matched.max_searches) + ")");
    }
    MatchedRun run{problem, *g, speed_of_sound, options, out};
    run.out_tolerance = matched.tolerance;
    match(run, matched);
  });
  if (out.matched) {
    out.flutter_speed = out.searches.back().flutter_speed.value_or(0.0);
    out.k = out.searches.back().k;
    out.message = "matched at M = " + detail::number(out.mach) +
                  ", V_F = " + detail::number(out.flutter_speed) + " after " +
                  std::to_string(out.searches.size()) + " flutter searches";
  }
  if (out.jump)
    for (const MatchedSearch& s : out.searches)
      if (s.mach == out.mach) out.k = s.k;
  out.path = out.flutter.path;
  out.method = out.flutter.method;
  return out;
}

}  // namespace bladerow
