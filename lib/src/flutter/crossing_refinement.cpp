#include "flutter/crossing_refinement.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "flutter/branch_matching.hpp"
#include "flutter/breakpoint_rules.hpp"

namespace bladerow::detail {

namespace {

using cd = std::complex<double>;

/// Inverse iteration with Rayleigh-quotient shifts from (predicted, start) on H (see the
/// header); nullopt when it does not converge or lands too far from the prediction.
std::optional<BranchSample> continue_locally(const SpectralModel& model, const Eigen::MatrixXcd& h,
                                             double k, int group, cd predicted,
                                             const Eigen::VectorXcd& start, double separation) {
  constexpr int kMaxSteps = 8;
  constexpr double kResidual = 1e-14;
  const double h_norm = h.norm();
  const Eigen::Index n = h.rows();
  if (n == 0 || start.size() != n || !(h_norm > 0.0)) return std::nullopt;
  Eigen::VectorXcd v = start / start.norm();
  cd sigma = predicted;
  double residual = INFINITY;
  for (int step = 0; step < kMaxSteps && residual > kResidual; ++step) {
    Eigen::MatrixXcd shifted = h;
    shifted.diagonal().array() -= sigma;
    Eigen::VectorXcd x = shifted.partialPivLu().solve(v);
    const double norm = x.norm();
    if (!std::isfinite(norm) || !(norm > 0.0)) break;  // sigma on an eigenvalue: keep v
    v = x / norm;
    const Eigen::VectorXcd hv = h * v;
    sigma = v.dot(hv);  // Rayleigh quotient v^H H v (unit v)
    residual = (hv - sigma * v).norm() / h_norm;
  }
  if (!(residual <= 1e3 * kResidual)) return std::nullopt;
  if (!(std::abs(sigma - predicted) <= 0.25 * separation)) return std::nullopt;
  BranchSample s;
  s.k = k;
  s.group = group;
  s.gamma = sigma;
  s.frequency = frequency_from_gamma(sigma);
  s.vector = v;
  s.dominant_r = model.dominant_wave(group, v);
  s.separation = 0.0;  // unknown off the locus (never used as a bracket end's separation)
  return s;
}

/// The branch at trial k, followed by continuity from the bracket [p, q] (k between them):
/// predicted eigenvalue = linear interpolation of the ends, reference mode = the nearer end's.
/// `table` receives the trial k's table (kept by the caller for the crossing's mode).
BranchSample follow(const SpectralModel& model, AeroCache& aero, const RootLocusOptions& options,
                    double k, const BranchSample& p, const BranchSample& q, double separation,
                    int expected_modes, SolveCounters& counters, bool& ambiguous,
                    AeroTable& table) {
  const double t = (k - p.k) / (q.k - p.k);
  const cd predicted = p.gamma + t * (q.gamma - p.gamma);
  const BranchSample& nearer = std::abs(k - p.k) <= std::abs(k - q.k) ? p : q;
  // A trial k is visited once: its table is not kept in the cache (aero_cache.hpp).
  table = aero.evaluate(k);
  const Eigen::MatrixXcd h = model.group_matrix(p.group, table);
  if (h.size() > 0) {
    std::optional<BranchSample> local =
        continue_locally(model, h, k, p.group, predicted, nearer.vector, separation);
    if (local) {
      ++counters.local_solves;
      ambiguous = false;
      return std::move(*local);
    }
  } else if (std::optional<ModeSet> near = model.solve_near(
                 p.group, k, table, predicted + cd(0.0, 0.1 * separation), nearer.vector)) {
    // No group matrix (the least-stable subset): the few eigenpairs nearest the prediction,
    // accepted on the same terms as a continuation (an unambiguous match within a quarter of
    // the bracket's separation), else the whole subset is solved below. The shift is a tenth
    // of the separation off the prediction: a shift on the eigenvalue itself makes the
    // iterative shift solves stall, and the branch stays the eigenvalue nearest the shift.
    const SingleMatch m = match_one(predicted, nearer.vector, *near, options.tracking);
    const cd g = near->gamma[static_cast<std::size_t>(m.index)];
    if (!m.ambiguous && std::abs(g - predicted) <= 0.25 * separation) {
      ++counters.local_solves;
      ambiguous = false;
      return sample_of(*near, m.index);
    }
  }
  ModeSet set = solve_group(model, table, p.group, k, expected_modes, counters);
  const SingleMatch m = match_one(predicted, nearer.vector, set, options.tracking);
  ambiguous = m.ambiguous;
  return sample_of(set, m.index);
}

/// `table`: s.k's table when the caller has it (nullptr: from the cache or evaluated).
FlutterCrossing from_sample(const SpectralModel& model, AeroCache& aero, const BranchSample& s,
                            const AeroTable* table = nullptr) {
  FlutterCrossing c;
  c.k = s.k;
  c.gamma = s.gamma;
  c.mu_bar = s.frequency.mu_bar;
  c.nu_bar = s.frequency.nu_bar;
  c.speed = c.nu_bar / c.k;  // eq. (13)
  c.mode = model.mode(s.group, table ? *table : aero.evaluate(s.k), s.gamma, s.vector);
  return c;
}

// Brent's iterates approach a crossing on a cusp's tip without bound: its trial points keep
// the gap of breakpoint_rules.hpp.

/// A trial point k inside the bracket (lo, hi) off every breakpoint's gap: k itself, or the
/// edge of the gap it lies in that is strictly inside the bracket, on the side of `best` (the
/// best point so far) where both are; NaN when neither edge is (the bracket is the gap).
double off_breakpoints(double k, double best, double lo, double hi,
                       const std::vector<double>& breakpoints) {
  const double p = breakpoint_near(k, breakpoints);
  if (std::isnan(p)) return k;
  const double below = p * (1.0 - kBreakpointGap), above = p * (1.0 + kBreakpointGap);
  const double margin = 1e-12 * p;
  const bool below_ok = below > lo + margin && below < hi - margin;
  const bool above_ok = above > lo + margin && above < hi - margin;
  if (below_ok && above_ok) return best >= p ? above : below;
  if (below_ok) return below;
  if (above_ok) return above;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

BranchSample sample_of(const ModeSet& set, int b) {
  BranchSample s;
  s.k = set.k;
  s.group = set.group;
  s.gamma = set.gamma[static_cast<std::size_t>(b)];
  s.frequency = set.frequency[static_cast<std::size_t>(b)];
  s.dominant_r = set.dominant_r[static_cast<std::size_t>(b)];
  s.vector = set.vectors.col(b);
  s.separation = INFINITY;
  for (int j = 0; j < set.size(); ++j) {
    if (j != b) s.separation = std::min(s.separation, std::abs(set.gamma[j] - s.gamma));
  }
  return s;
}

FlutterCrossing refine_crossing(const SpectralModel& model, AeroCache& aero,
                                const RootLocusOptions& options, BranchSample lo, BranchSample hi,
                                int expected_modes, double mu_tolerance, int max_iterations,
                                SolveCounters& counters) {
  const double bracket_lo = lo.k, bracket_hi = hi.k;
  // The branch's isolation at the bracket ends bounds how far a continuation may land.
  const double separation = std::min(lo.separation, hi.separation);
  // Brent (1973), "zero": b is the best point, c the contrapoint (f(b) f(c) < 0 in the sense
  // of the classes <= 0 / > 0), a the previous b; d the last step and e the one before.
  BranchSample b = std::move(hi), c = std::move(lo);
  BranchSample a = c;
  auto positive = [](double f) { return f > 0.0; };
  double fa = a.mu_bar(), fb = b.mu_bar(), fc = c.mu_bar();
  double d = b.k - a.k, e = d;
  int iterations = 0, ambiguous = 0;
  AeroTable last_table;  // the latest trial point's table (not kept in the cache)
  double last_k = std::numeric_limits<double>::quiet_NaN();
  const double eps = std::numeric_limits<double>::epsilon();
  while (true) {
    if (positive(fb) == positive(fc)) {
      c = a;
      fc = fa;
      d = e = b.k - a.k;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      fa = fb;
      b = c;
      fb = fc;
      c = a;
      fc = fa;
    }
    const double tol = 2.0 * eps * std::abs(b.k);
    const double m = 0.5 * (c.k - b.k);
    if (std::abs(fb) <= mu_tolerance || std::abs(m) <= tol || iterations >= max_iterations) break;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // Secant (a == c) or inverse quadratic interpolation through a, b, c.
      double p, q;
      const double s = fb / fa;
      if (a.k == c.k) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qa * (qa - r) - (b.k - a.k) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) {
        q = -q;
      } else {
        p = -p;
      }
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;  // interpolation rejected: bisect
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    // No trial point on a breakpoint: none is left when the bracket is its gap (the crossing is
    // on the cusp; k_uncertainty says how close).
    const double k_next =
        off_breakpoints(b.k + (std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol)), b.k,
                        std::min(b.k, c.k), std::max(b.k, c.k), options.breakpoints);
    if (std::isnan(k_next)) break;
    bool was_ambiguous = false;
    BranchSample next = follow(model, aero, options, k_next, b, c, separation, expected_modes,
                               counters, was_ambiguous, last_table);
    last_k = k_next;
    ++iterations;
    if (was_ambiguous) ++ambiguous;
    a = std::move(b);
    fa = fb;
    b = std::move(next);
    fb = b.mu_bar();
  }
  // The crossing's mode with its k's table: the last trial's when b is that point (the usual
  // case), else a locus point's (cached) or an earlier trial's (evaluated again).
  FlutterCrossing crossing = from_sample(model, aero, b, b.k == last_k ? &last_table : nullptr);
  crossing.bracket_lo = bracket_lo;
  crossing.bracket_hi = bracket_hi;
  crossing.iterations = iterations;
  crossing.ambiguous_matches = ambiguous;
  crossing.converged = std::abs(fb) <= mu_tolerance;
  // Slope from the last two iterates (the closest pair), else from the bracket.
  const bool have_previous = a.k != b.k && std::isfinite(fa);
  const double slope = have_previous ? (fa - fb) / (a.k - b.k) : (fc - fb) / (c.k - b.k);
  crossing.k_uncertainty =
      slope != 0.0 && std::isfinite(slope) ? std::abs(fb / slope) : std::abs(c.k - b.k);
  return crossing;
}

double estimate_speed(const BranchSample& lo, const BranchSample& hi) {
  const double f0 = lo.mu_bar(), f1 = hi.mu_bar();
  const double t = f0 == f1 ? 0.5 : f0 / (f0 - f1);
  const double k = lo.k + t * (hi.k - lo.k);
  return (lo.frequency.nu_bar + t * (hi.frequency.nu_bar - lo.frequency.nu_bar)) / k;
}

FlutterCrossing estimate_crossing(const SpectralModel& model, AeroCache& aero,
                                  const BranchSample& lo, const BranchSample& hi, bool with_shape) {
  const double f0 = lo.mu_bar(), f1 = hi.mu_bar();
  const double t = f0 == f1 ? 0.5 : f0 / (f0 - f1);
  const BranchSample& nearer = t <= 0.5 ? lo : hi;
  FlutterCrossing c;
  if (with_shape) {
    c = from_sample(model, aero, nearer);
  } else {
    c.mode.gamma = nearer.gamma;
    c.mode.frequency = nearer.frequency;
    c.mode.dominant_r = nearer.dominant_r;
  }
  c.k = lo.k + t * (hi.k - lo.k);
  c.gamma = lo.gamma + t * (hi.gamma - lo.gamma);
  c.mu_bar = 0.0;
  c.nu_bar = lo.frequency.nu_bar + t * (hi.frequency.nu_bar - lo.frequency.nu_bar);
  c.speed = c.nu_bar / c.k;
  c.bracket_lo = lo.k;
  c.bracket_hi = hi.k;
  c.k_uncertainty = 0.5 * std::abs(hi.k - lo.k);
  c.converged = false;
  return c;
}

}  // namespace bladerow::detail
