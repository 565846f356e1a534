#include "flutter/cusp_sides.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "bladerow/fast/tuned_symbol.hpp"
#include "flutter/breakpoint_rules.hpp"
#include "structure/mean_blade.hpp"

namespace bladerow::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The breakpoint whose grid point b (1 - kBreakpointOffset) is k (make_k_grid's rule), or 0.
double breakpoint_beside(const std::vector<double>& breakpoints, double k) {
  for (const double b : breakpoints) {
    if (std::abs(point_beside(b) - k) <= 1e-12 * k) return b;
  }
  return 0.0;
}

/// k moved to twice the gap (breakpoint_rules.hpp) from a breakpoint whose gap it lies in, on
/// its own side: a probe or side point is one table evaluation.
double off_breakpoints(double k, const std::vector<double>& breakpoints) {
  const double b = breakpoint_near(k, breakpoints);
  if (std::isnan(b)) return k;
  return k < b ? b * (1.0 - 2.0 * kBreakpointGap) : b * (1.0 + 2.0 * kBreakpointGap);
}

/// The quadratic through (u[i], f[i]), i = 0, 1, 2 (distinct u), at x (Lagrange form).
double quadratic(const double (&u)[3], const double (&f)[3], double x) {
  double q = 0.0;
  for (int i = 0; i < 3; ++i) {
    double w = f[i];
    for (int j = 0; j < 3; ++j) {
      if (j != i) w *= (x - u[j]) / (u[i] - u[j]);
    }
    q += w;
  }
  return q;
}

/// BladeRow of N mean blades with the row's reference frequency (the tuned symbol's input).
BladeRow mean_row_of(const BladeRow& row) {
  BladeRow mean = make_tuned_row(row.size(), mean_blade(row), row.dof);
  mean.omega0 = reference_frequency(row);
  return mean;
}

}  // namespace

CuspSides::CuspSides(const BladeRow& row, AeroCache& aero, const std::vector<double>& breakpoints)
    : aero_(aero), breakpoints_(breakpoints) {
  std::sort(breakpoints_.begin(), breakpoints_.end());
  if (breakpoints_.empty()) return;
  mean_ = mean_row_of(row);
  const BladeProperties mean = mean_blade(row);
  for (const BladeProperties& b : row.blades) {
    stiffness_spread_ = std::max({stiffness_spread_, std::abs(b.omega_h / mean.omega_h - 1.0),
                                  std::abs(b.omega_alpha / mean.omega_alpha - 1.0)});
  }
}

const CuspSides::TunedPoint& CuspSides::tuned_at(double k) {
  const auto found = tuned_.find(k);
  if (found != tuned_.end()) return found->second;
  const TunedSymbol tuned(mean_, aero_.table(k));
  std::vector<std::tuple<int, double, double>> modes;  // (r, nu_bar, mu_bar)
  for (const TunedMode& m : tuned.eigen()) {
    modes.emplace_back(m.r, m.frequency.nu_bar, m.frequency.mu_bar);
  }
  std::sort(modes.begin(), modes.end());
  TunedPoint p;
  for (const auto& [r, nu, mu] : modes) {
    p.nu.push_back(nu);
    p.mu.push_back(mu);
  }
  return tuned_.emplace(k, std::move(p)).first->second;
}

std::pair<double, double> CuspSides::screen(double b, double k_tip, double k_far, double k_probe,
                                            double k_hi, double best) {
  constexpr std::pair<double, double> kNone{kInf, -kInf};
  const TunedPoint& tip = tuned_at(k_tip);
  const TunedPoint& far = tuned_at(k_far);
  // The modes that could cross slower than `best` (V >= nu_bar / k_hi, eq. 13; the mistuned
  // nu_bar lower by at most the stiffness spread), from the ends alone: no probe otherwise.
  std::vector<std::size_t> modes;
  for (std::size_t i = 0; i < tip.mu.size() && i < far.mu.size(); ++i) {
    const double nu_low = (std::min(tip.nu[i], far.nu[i]) - std::abs(tip.nu[i] - far.nu[i])) *
                          (1.0 - stiffness_spread_);
    if (nu_low / k_hi < best) modes.push_back(i);
  }
  if (modes.empty()) return kNone;
  // u = sqrt(|k - b|) on the side of k_far.
  const double u_s = std::sqrt(std::abs(k_far - b));
  const double u_tip = std::sqrt(std::abs(k_tip - b));
  const int evaluations = aero_.evaluations();
  const TunedPoint& mid = tuned_at(k_probe);
  probes_ += aero_.evaluations() - evaluations;
  const double u[3] = {u_tip, std::sqrt(std::abs(k_probe - b)), u_s};
  const double t = (k_probe - k_tip) / (k_far - k_tip);  // the probe's place in k
  constexpr int kSamples = 64;                           // q is read on this many points in u
  double w_lo = kInf, w_hi = -kInf;
  for (const std::size_t i : modes) {
    if (i >= mid.mu.size()) break;
    const double f[3] = {tip.mu[i], mid.mu[i], far.mu[i]};
    // The cusp's signature: the probe above the chord in k (a mode smooth in k lies on it to
    // O(h^2)); then an interior maximum of q within the margin of 0.
    if (!(f[1] - (f[0] + t * (f[2] - f[0])) > kRise)) continue;
    double q_max = -kInf;
    for (int j = 1; j < kSamples; ++j) {
      q_max = std::max(q_max, quadratic(u, f, u_tip + (u_s - u_tip) * j / kSamples));
    }
    if (!(q_max > -kMargin && q_max > std::max(f[0], f[2]))) continue;
    for (int j = 0; j <= kSamples; ++j) {
      const double x = u_tip + (u_s - u_tip) * j / kSamples;
      if (quadratic(u, f, x) > -kMargin) {
        w_lo = std::min(w_lo, x);
        w_hi = std::max(w_hi, x);
      }
    }
  }
  return {w_lo, w_hi};
}

std::vector<double> CuspSides::points_inside(double k_lo, double k_hi, double best) {
  std::vector<double> out;
  if (breakpoints_.empty()) return out;
  // The lower side of the breakpoint beside k_hi, the upper side of the one beside k_lo. One
  // probe per step: the side's u-midpoint, or the k-midpoint (u = u_s / sqrt 2 on both sides)
  // when the step is a side of two breakpoints.
  const double b_hi = breakpoint_beside(breakpoints_, k_hi);
  const double b_lo = breakpoint_beside(breakpoints_, k_lo);
  if (!(b_hi > 0.0) && !(b_lo > 0.0)) return out;
  const double k_probe = off_breakpoints(b_hi > 0.0 && b_lo > 0.0 ? 0.5 * (k_lo + k_hi)
                                         : b_hi > 0.0             ? b_hi - 0.25 * (b_hi - k_lo)
                                                                  : b_lo + 0.25 * (k_hi - b_lo),
                                         breakpoints_);
  for (const auto& [tip, far, b] : {std::tuple{k_hi, k_lo, b_hi}, std::tuple{k_lo, k_hi, b_lo}}) {
    if (!(b > 0.0)) continue;
    const auto [w_lo, w_hi] = screen(b, tip, far, k_probe, k_hi, best);
    if (!(w_lo <= w_hi)) continue;
    ++flagged_;
    const double side = far < b ? -1.0 : 1.0;
    for (int j = 0; j < kPointsPerSide; ++j) {
      const double x = w_lo + (w_hi - w_lo) * (j + 0.5) / kPointsPerSide;
      const double k = off_breakpoints(b + side * x * x, breakpoints_);
      if (k > k_lo * (1.0 + 1e-9) && k < k_hi * (1.0 - 1e-9)) out.push_back(k);
    }
  }
  std::sort(out.begin(), out.end(), std::greater<double>());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace bladerow::detail
