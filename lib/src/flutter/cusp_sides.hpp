#pragma once
// Internal: extra scan points on the sides of the tables' breakpoints (critical_scan.hpp,
// docs/compressible.md §9, docs/flutter.md §3b).
//
// Beside a breakpoint b (a subsonic source's acoustic resonance of one travelling wave) a
// coefficient has a square-root cusp, l = l_res + C u + D u^2 + ... with u = sqrt(|k - b|)
// on each side, and the wave's tuned eigenvalue is smooth in u, not in k: its mu_bar can rise
// to an interior extreme u* = -C/(2D) between the grid's point b (1 - 1e-6) and the next grid
// point, which the scan's step rule (class changes seen at sample points only) cannot see. In a
// mistuned row the hump survives narrower and lower (the wave's content spreads over the
// cluster it sweeps through): Rotor 12, N = 56, sigma = 0.5 %, undamped, M = 0.7, the side
// below beta_19's resonance k = 0.97207: the tuned wave peaks at mu_bar = +1.5e-3 at u = 0.07,
// the mistuned row at +4.7e-5 on u in [0.075, 0.096] only, invisible at u = 0, 0.11, 0.22.
//
// The screen. For a scan step [k_lo, k_hi] that is a side of a breakpoint b (one end the grid's
// point beside b, the other the neighbouring grid point; a step between two such points is a
// side of both), the tuned row of the mean blade (fast/tuned_symbol.hpp, O(N d^3) per k, no
// eigen-solve of the row) is evaluated at both ends and, only when some tuned mode could cross
// there slower than the best crossing so far (V >= nu_low / k_hi, eq. 13, nu_low the lower
// end value minus the ends' difference, lowered by the row's largest relative frequency
// deviation), at one probe (one table): the side's u-midpoint k = b -/+ (u_s / 2)^2
// (u_s = sqrt(|k_far - b|)), or the step's k-midpoint when the step is a side of two
// breakpoints. Each tuned mode (wave r, its modes ordered by nu_bar) gets the quadratic q(u)
// through its three mu_bar values; the side is *flagged* for that mode when
//   the probe lies above the chord in k by more than kRise (the cusp's signature: a mode smooth
//   in k lies on it to O(h^2)), and q has an interior maximum above both ends and above
//   -kMargin.
// A flagged side gets kPointsPerSide eigenvalue-only scan points of the row, equally spaced in u
// over the window where q > -kMargin (the union over its flagged modes), through which the scan
// steps with its usual rule (a class change between neighbouring points resolves the sub-step).
//
// What it guarantees: nothing beyond the step rule — it is a screen, deterministic. It sees a
// mistuned hump whose tuned parent (the mean blade's wave) reaches within kMargin of mu_bar = 0
// as a 3-point quadratic in u, and whose part above 0 is at least the point spacing in u wide
// (window / kPointsPerSide). It misses humps with a stable tuned parent (mistuning that
// destabilises), humps narrower than the spacing, and cusps a 3-point quadratic in u
// misrepresents. kMargin and kRise are absolute in mu_bar, set on Rotor 12 (mass ratio 258.5,
// torsion mu_bar ~ 1e-4 - 1e-3): a row whose aerodynamic damping is much smaller (a heavier
// blade) is screened less sharply. The all-branch search (FlutterSearchMode::AllBranches, the
// default's) has no screen yet. Incompressible tables (no breakpoints): nothing is evaluated,
// the scan is unchanged.
#include <map>
#include <vector>

#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow::detail {

class CuspSides {
 public:
  static constexpr double kMargin = 1e-4;  ///< mu_bar below 0 that still flags a side
  static constexpr double kRise = 5e-5;    ///< the probe above the chord in k: a cusp
  static constexpr int kPointsPerSide = 4;

  /// breakpoints as RootLocusOptions::breakpoints (any order; those outside the grid ignored).
  CuspSides(const BladeRow& row, AeroCache& aero, const std::vector<double>& breakpoints);
  bool empty() const { return breakpoints_.empty(); }
  /// Extra scan points strictly inside (k_lo, k_hi), descending; empty unless the step is a side
  /// of a breakpoint that the screen flags for a speed below `best`.
  std::vector<double> points_inside(double k_lo, double k_hi, double best);
  int probes() const { return probes_; }          ///< tables taken for the screen's probes
  int flagged_sides() const { return flagged_; }  ///< sides given extra points

 private:
  struct TunedPoint {
    std::vector<double> mu, nu;  // per tuned mode, in (r, nu_bar) order
  };
  const TunedPoint& tuned_at(double k);
  /// The window [u_lo, u_hi] (in the side's u) where some flagged mode's q > -margin; empty
  /// (u_lo > u_hi) when the side is not flagged.
  std::pair<double, double> screen(double b, double k_tip, double k_far, double k_probe,
                                   double k_hi, double best);

  AeroCache& aero_;
  BladeRow mean_;                    // N mean blades, the row's omega0 (the tuned screen)
  std::vector<double> breakpoints_;  // ascending, inside no particular range
  double stiffness_spread_ = 0.0;    // max relative deviation of a blade's omega from the mean
  std::map<double, TunedPoint> tuned_;
  int probes_ = 0, flagged_ = 0;
};

}  // namespace bladerow::detail
