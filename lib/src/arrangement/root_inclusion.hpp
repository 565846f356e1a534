#pragma once
// detail: the root-inclusion certificate of AllRoots (arrangement/eigen_swap.hpp,
// docs/arrangement.md §2). p is a polynomial of exact degree n with roots zeta_1 .. zeta_n
// (with multiplicity), so p'/p(z) = sum_k 1/(z - zeta_k) for every z that is not a root.
//
// Theorem 1 (Newton disc). |p'/p(z)| <= n / min_k |z - zeta_k|: the disc
//   D(z) = { |gamma - z| <= n |p(z)/p'(z)| }
// contains at least one root. If n such discs (one per approximation) are pairwise disjoint,
// each contains exactly one root (n discs, n roots): every root is enclosed.
// Theorem 2 (refined disc). If the discs D_k = (c_k, rho_k) enclose the roots one each, then
// for disc i, with w = p'/p(c_i) - sum_{k != i} 1/(c_i - c_k) and
// eps = sum_{k != i} rho_k / (d_k (d_k - rho_k)), d_k = |c_i - c_k|:
//   1/(c_i - zeta_i) = p'/p(c_i) - sum_{k != i} 1/(c_i - zeta_k) lies in the disc (w, eps),
// so for |w| > eps, zeta_i lies in the disc of centre c_i - conj(w)/(|w|^2 - eps^2) (the
// Aberth step) and radius eps/(|w|^2 - eps^2) (second order in the steps).
// Theorem 3 (mu_bar bound). mu_bar(gamma) = Re(i/sqrt(gamma)) (eq. 12, principal root) is
// smooth off the cut gamma <= 0 and |grad mu_bar| = |d(i/sqrt gamma)/d gamma| =
// |gamma|^{-3/2}/2, so over a disc (c, rho) that avoids the cut
//   |mu_bar(zeta) - mu_bar(c)| <= L rho,   L = (|c| - rho)^{-3/2} / 2.
// With lo_i, up_i = mu_bar(c_i) -/+ L_i rho_i over enclosing discs, the true largest mu_bar lies
// in [max lo, max up] and so does mu_bar(c) of the disc of largest mu_bar(c): certified when
// max up - max lo <= tolerance.
// Exact for p'/p evaluated exactly. The rounding of its evaluation is covered only by a floor
// of kNoise max(1, |c|) added to every radius (the attainable accuracy of an eigenvalue of
// condition number up to ~1e3), not proven.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <vector>

#include "arrangement/secular_kernels.hpp"

namespace bladerow::detail {

/// The radius floor for the rounding of p'/p (header).
constexpr double kInclusionNoise = 1e-12;

/// |x| as sqrt(re^2 + im^2) (std::abs calls hypot: several times slower; the values here are
/// far from overflow).
inline double modulus(std::complex<double> x) {
  return std::sqrt(std::norm(x));
}

/// The Newton disc's radius n |1/lpp| at z (theorem 1) with the rounding floor; inf when
/// lpp = 0 or not finite.
inline double newton_radius(int n, std::complex<double> lpp, std::complex<double> z) {
  const double a = modulus(lpp);
  if (!(a > 0.0) || !std::isfinite(a)) return std::numeric_limits<double>::infinity();
  return n / a * (1.0 + 1e-6) + kInclusionNoise * std::max(1.0, modulus(z));
}

/// Distance from c to the cut gamma <= 0 of the principal square root.
inline double cut_distance(std::complex<double> c) {
  return c.real() >= 0.0 ? modulus(c) : std::abs(c.imag());
}

/// mu_bar(gamma) = Im(sqrt(gamma)) / |gamma| (eq. 12, principal root: i/sqrt(gamma) = mu_bar +
/// i nu_bar), equal to frequency_from_gamma's up to rounding.
inline double inclusion_mu(std::complex<double> gamma) {
  const double a = modulus(gamma);
  const double im_root = std::sqrt(std::max(0.0, 0.5 * (a - gamma.real())));
  return std::copysign(im_root, gamma.imag()) / a;
}

struct InclusionDisc {
  std::complex<double> center;
  double radius = 0.0;
};

/// Theorem 2 for disc i of an enclosing family (lpp[i] known to within lpp_error, which widens
/// eps by as much); the crude disc itself when the refined one is not smaller or crosses the cut.
inline InclusionDisc refined_disc(const std::vector<InclusionDisc>& discs,
                                  const std::vector<std::complex<double>>& lpp, std::size_t i,
                                  double lpp_error) {
  const std::complex<double> c = discs[i].center;
  std::complex<double> w = lpp[i];
  double eps = lpp_error;
  for (std::size_t k = 0; k < discs.size(); ++k) {
    if (k == i) continue;
    const std::complex<double> diff = c - discs[k].center;
    const double d2 = std::norm(diff);
    const double d = std::sqrt(d2);
    w -= std::conj(diff) / d2;
    eps += discs[k].radius / (d * (d - discs[k].radius));
  }
  const double den = std::norm(w) - eps * eps;
  if (!(den > 0.0) || !std::isfinite(den)) return discs[i];
  InclusionDisc r;
  r.center = c - std::conj(w) / den;
  r.radius = eps / den + kInclusionNoise * std::max(1.0, modulus(r.center));
  if (!(r.radius < discs[i].radius) || !(r.radius < cut_distance(r.center))) return discs[i];
  return r;
}

struct InclusionCheck {
  bool enclosed = false;   ///< the discs avoid the cut and are pairwise disjoint (theorem 1)
  bool certified = false;  ///< enclosed and max up - max lo <= tolerance (theorem 3)
  double mu_bar = 0.0;     ///< mu_bar at the centre of the disc of largest mu_bar(centre)
  std::complex<double> gamma;
  double error_bound = std::numeric_limits<double>::infinity();  ///< max up - max lo
};

/// Scratch of check_inclusion, kept between the calls of one evaluation: the crude bounds and
/// nearest-centre distances of the discs that did not change.
struct InclusionWork {
  std::vector<char> changed;
  std::vector<double> cr, ci;      // the centres as the distance kernel reads them (padded)
  std::vector<double> delta2;      // squared distance to the nearest other centre (or less)
  std::vector<std::size_t> moved;  // the discs changed since the last call
  std::vector<double> mu;          // mu_bar at the crude disc's centre
  std::vector<double> slope_r;     // L rho of the crude disc (inf across the cut)
  std::vector<double> mu_best;     // the same after theorem 2 where applied
  std::vector<double> slope_best;
  std::vector<std::complex<double>> center_best;
  /// A bound on |p'/p - lpp[i]| (hierarchical_sweep.hpp); empty: lpp exact.
  std::vector<double> lpp_error;
  /// For the first call: lower bounds of delta_i^2 at the given centres (hierarchical_sweep.hpp),
  /// used instead of the O(n^2) scan; empty: scanned.
  std::vector<double> preset_delta2;
};

/// Disjointness by a sufficient test: every disc's radius below half the distance from its
/// centre to the nearest other centre (rho_i < delta_i/2 and rho_k < delta_k/2 give
/// rho_i + rho_k < |c_i - c_k|); a disc failing it is marked in `need` and `ok` cleared. The
/// distances of the discs changed since the last call (`changed`; all when `fresh`) are
/// recomputed, the others only lowered by the changed centres (a lower delta only marks more).
inline void mark_crowded(const std::vector<InclusionDisc>& discs, const std::vector<char>& changed,
                         bool fresh, std::vector<char>& need, bool& ok, InclusionWork& work) {
  const std::size_t n = discs.size();
  const std::size_t m = padded(n);
  if (fresh) {
    work.cr.assign(m, kPad);
    work.ci.assign(m, 0.0);
    work.delta2.assign(n, 0.0);
  }
  std::vector<std::size_t>& moved = work.moved;
  moved.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!fresh && !changed[i]) continue;
    work.cr[i] = discs[i].center.real();
    work.ci[i] = discs[i].center.imag();
    moved.push_back(i);
  }
  const bool all = 4 * moved.size() > n;  // recompute every distance (4 pairs at a time)
  const bool preset = fresh && work.preset_delta2.size() == n;  // lower bounds: only mark more
  if (preset) work.delta2 = work.preset_delta2;
  for (std::size_t i = 0; i < n; ++i) {
    if (preset) {
      // delta2 as given
    } else if (all || changed[i]) {
      const double own = work.cr[i];
      work.cr[i] = kPad;
      work.delta2[i] = nearest2(work.cr.data(), work.ci.data(), m, own, work.ci[i]);
      work.cr[i] = own;
    } else {
      for (std::size_t k : moved) {
        work.delta2[i] = std::min(work.delta2[i], std::norm(discs[i].center - discs[k].center));
      }
    }
    const double r = discs[i].radius;
    if (!(4.0 * r * r < work.delta2[i])) {
      need[i] = 1;
      ok = false;
    }
  }
}

/// Theorems 1-3 on the last Newton discs (`discs`, p'/p at their centres `lpp`). `need`: on
/// input the discs changed since the last call with this `work` (all on the first); on output
/// the discs that must shrink: those touching the cut, those failing the disjointness test
/// (mark_crowded), and those whose upper bound exceeds max lo + tolerance. Theorem 2 is applied to
/// a disc whose crude bound is within kRefineBelow (O(n) each: only where a second-order disc can
/// reach the tolerance; a larger one is stepped again).
inline InclusionCheck check_inclusion(const std::vector<InclusionDisc>& discs,
                                      const std::vector<std::complex<double>>& lpp,
                                      double tolerance, std::vector<char>& need,
                                      InclusionWork& work) {
  constexpr double kRefineBelow = 1e-5;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n = discs.size();
  const bool fresh = work.mu.size() != n;
  work.mu.resize(n);
  work.slope_r.resize(n);
  work.changed = need;
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (fresh || need[i]) {
      const InclusionDisc& d = discs[i];
      work.mu[i] = inclusion_mu(d.center);
      const double a = modulus(d.center) - d.radius;
      work.slope_r[i] =
          d.radius < cut_distance(d.center) ? 0.5 * d.radius / (a * std::sqrt(a)) : kInf;
    }
    need[i] = work.slope_r[i] == kInf;  // across the cut (or not finite)
    ok = ok && !need[i];
  }
  mark_crowded(discs, work.changed, fresh, need, ok, work);
  InclusionCheck out;
  out.enclosed = ok;
  std::vector<double>& mu = work.mu_best;
  std::vector<double>& slope_r = work.slope_best;
  mu = work.mu;
  slope_r = work.slope_r;
  std::vector<std::complex<double>>& center = work.center_best;
  center.resize(n);
  for (std::size_t i = 0; i < n; ++i) center[i] = discs[i].center;
  double max_lo = -kInf;
  for (std::size_t i = 0; i < n; ++i) max_lo = std::max(max_lo, mu[i] - slope_r[i]);
  // Theorem 2 for the discs that could hold the largest mu_bar (enclosed families only).
  for (std::size_t i = 0; ok && i < n; ++i) {
    if (mu[i] + slope_r[i] <= max_lo + tolerance || slope_r[i] > kRefineBelow) continue;
    const InclusionDisc r =
        refined_disc(discs, lpp, i, work.lpp_error.empty() ? 0.0 : work.lpp_error[i]);
    mu[i] = inclusion_mu(r.center);
    const double a = modulus(r.center) - r.radius;
    slope_r[i] = 0.5 * r.radius / (a * std::sqrt(a));
    center[i] = r.center;
  }
  max_lo = -kInf;
  double max_up = max_lo;
  std::size_t top = 0;
  for (std::size_t i = 0; i < n; ++i) {
    max_lo = std::max(max_lo, mu[i] - slope_r[i]);
    max_up = std::max(max_up, mu[i] + slope_r[i]);
    if (mu[i] > mu[top]) top = i;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(mu[i] + slope_r[i] <= max_lo + tolerance)) need[i] = 1;
  }
  out.mu_bar = mu[top];
  out.gamma = center[top];
  if (ok) out.error_bound = max_up - max_lo;
  out.certified = ok && out.error_bound <= tolerance;
  return out;
}

}  // namespace bladerow::detail
