#pragma once
// The subsonic cascade as a per-k table source for every blade-row solver: pass it to the
// façade's AeroSource::tables (bladerow/aero_source.hpp) or to an AeroCache
// (flutter/aero_cache.hpp), as interpolated_whitehead_aero (aero_interpolant.hpp) is passed.
//  * subsonic_aero: each k computed directly (subsonic_cascade.hpp; docs/compressible.md).
//  * SubsonicInterpolant / interpolated_subsonic_aero: a piecewise Chebyshev interpolant in k
//    split at the acoustic resonances (docs/compressible.md §7), for flutter searches.
//
// Interpolant. For each beta_r = 2 pi r / N on its own, the resonant reduced frequencies are
// explicit (subsonic_cascade.hpp: beta_pm(k) = k c_pm, c_pm = beta_pm at k = 1): beta_r meets
// a resonance where beta_r + 2 pi m = k c_pm, i.e. at
//   k = (beta_r + 2 pi m) / c_plus   (m with beta_r + 2 pi m > 0; c_plus > 0),
//   k = (beta_r + 2 pi m) / c_minus  (m with beta_r + 2 pi m < 0; c_minus < 0).
// Between two consecutive such k (or a range end), k1 < k2, the coefficients are analytic in
// k except for square-root branch points at the resonant ends: l = A(k) + Gamma(k) B(k) with
// A, B analytic and Gamma ~ sqrt(k - k1) (the mode's transformed wavenumber; the pressure
// answers through a rank-one term 1/(Gamma + c), docs/compressible.md §3). In u = ln k on
// [u1, u2] (w = u2 - u1; ln k keeps the ln k terms of the coefficients at k -> 0 away) and
// x in [-1, 1]:
//   both ends resonant  u = u1 + w sin^2(theta), theta = pi (x + 1) / 4,
//   left end only       u = u1 + w ((1 + x) / 2)^2,   right end only  u = u2 - w ((1 - x) / 2)^2,
//   neither             u = u1 + w (1 + x) / 2,
// so sqrt(k - k1) ~ sin(theta) or (1 + x) and sqrt(k2 - k) ~ cos(theta) or (1 - x): g = k^2 l is
// analytic in x on [-1, 1] and its Chebyshev series converges geometrically (measured:
// docs/compressible.md §7; slowest on the pieces beside a resonance, where the pole of
// 1/(Gamma + c) lies near the branch point). Each piece takes 12, 36, 108 first-kind nodes
// x_i = cos(pi (i + 1/2) / n) (nested under tripling; never on a resonance) until the tail
// estimate (sum of the last max(3, n/8) coefficient magnitudes, largest of the 12 real
// functions, over the smallest k^2 max|l| on the nodes) is below the tolerance; a piece that
// needs more than 108 (or whose decay at 36 projects beyond 108) is halved in ln k. Each node
// is one direct subsonic_cascade_coefficients(k, beta_r) on the discretisation of the piece's
// upper k (fixed over the piece, so the interpolated function is one smooth function). Within
// the resonance tolerance of a resonance table() throws AcousticResonanceError, as the direct
// source does; a piece narrower than 1e-6 rad in beta (c |k2 - k1|) is not interpolated: its
// k are computed directly (counted in direct_pieces()). The estimate is an estimate, not a
// bound; the tests check the interpolant against direct tables at random and near-resonant k.
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "bladerow/aero/subsonic_cascade.hpp"
#include "bladerow/solvers/aero_table.hpp"

namespace bladerow {

/// k -> the N-entry table (beta_r = 2 pi r / N) about elastic_axis at Mach number `mach`.
/// Validates geometry, N and M when made (std::invalid_argument naming the field); the
/// returned function throws what subsonic_cascade_coefficients_all throws (a k outside the
/// domain of the physical or the transformed lattice, a beta_r on an acoustic resonance:
/// AcousticResonanceError).
std::function<AeroTable(double)> subsonic_aero(const CascadeGeometry& geometry, int blades,
                                               double elastic_axis, double mach,
                                               const SubsonicOptions& options = {});

/// The k in the open interval (k_min, k_max) where the phase angle beta meets an acoustic
/// resonance (formula in the header comment), ascending. Empty at M = 0.
std::vector<double> resonant_frequencies(const CascadeGeometry& geometry, double beta, double mach,
                                         double k_min, double k_max);

/// resonant_frequencies of every beta_r = 2 pi r / N, r = 0 .. blades - 1, merged ascending
/// with duplicates removed: the k in (k_min, k_max) where a travelling wave of an N-blade row
/// meets an acoustic resonance (AeroSource::breakpoints of a subsonic source). Empty at M = 0.
std::vector<double> row_resonant_frequencies(const CascadeGeometry& geometry, int blades,
                                             double mach, double k_min, double k_max);

struct SubsonicInterpolantOptions {
  /// Target of the tail estimate (relative, header comment), in [1e-13, 1e-2].
  double tolerance = 1e-10;
  /// Budget of direct single-(k, beta) evaluations over the whole row, >= 12.
  int max_evaluations = 40000;
  /// Throws std::invalid_argument naming the field if out of range.
  void validate() const;
};

class SubsonicInterpolant {
 public:
  /// Builds the interpolant (the direct evaluations happen here). 0 < M < 1 or M = 0 (then one
  /// piece per r), 0 < k_min < k_max, N >= 1; std::invalid_argument naming the field otherwise.
  /// Not reaching the tolerance within the budget is a result: converged().
  SubsonicInterpolant(const CascadeGeometry& geometry, int blades, double elastic_axis, double mach,
                      double k_min, double k_max, const SubsonicOptions& subsonic = {},
                      const SubsonicInterpolantOptions& options = {});

  /// The N-entry table at k in [k_min, k_max] (std::invalid_argument outside;
  /// AcousticResonanceError on a resonance).
  AeroTable table(double k) const;

  /// Every beta_r's resonant k in (k_min, k_max), ascending, duplicates removed.
  std::vector<double> resonant_frequencies() const;
  int evaluations() const { return evaluations_; }  ///< direct (k, beta_r) evaluations
  double error_estimate() const { return error_estimate_; }
  bool converged() const { return converged_; }
  int pieces() const;         ///< over all r
  int direct_pieces() const;  ///< pieces too narrow to interpolate (computed directly)
  int max_nodes() const;      ///< largest node count of one piece
  double k_min() const { return k_min_; }
  double k_max() const { return k_max_; }

 private:
  struct Piece {
    double k1 = 0.0, k2 = 0.0;
    bool left = false, right = false;  // the ends that are resonances (square-root points)
    bool direct = false;               // too narrow: table() computes it directly
    Eigen::MatrixXd coefficients;      // n x 12: Chebyshev coefficients of g = k^2 l in x
  };
  void build_phase(int r, const std::vector<double>& breaks, const SubsonicInterpolantOptions& o);
  AeroCoefficients direct(double k, double beta) const;

  CascadeGeometry geometry_;
  int blades_ = 0;
  double axis_ = 0.0, mach_ = 0.0, k_min_ = 0.0, k_max_ = 0.0;
  SubsonicOptions subsonic_;
  std::vector<std::vector<Piece>> phases_;  // per r, ascending in k
  int evaluations_ = 0;
  double error_estimate_ = 0.0;
  bool converged_ = true;
};

/// An AeroTableFn backed by a SubsonicInterpolant built here, once (copies share it).
std::function<AeroTable(double)> interpolated_subsonic_aero(
    const CascadeGeometry& geometry, int blades, double elastic_axis, double mach, double k_min,
    double k_max, const SubsonicOptions& subsonic = {},
    const SubsonicInterpolantOptions& options = {});

}  // namespace bladerow
