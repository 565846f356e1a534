#pragma once
// Whitehead's coefficients of a whole blade row as smooth functions of the reduced frequency:
// a piecewise Chebyshev interpolant in log k, built once, evaluated (with its k-derivative) for
// the cost of a small matrix-vector product. For flutter searches that visit many k.
//
// What is interpolated. For one geometry, N blades (beta_r = 2 pi r / N, r = 0 .. N-1, as in
// cascade_coefficients_all), one elastic axis a and one AeroOptions, the 6 complex coefficients
// l(k) of each r (coefficients.hpp, Kaza & Kielb eq. (8)-(9)), i.e. 12 N real functions. The
// coefficients grow like 1/k^2 as k -> 0 (the force per unit motion stays finite while the
// eq. (8) normalisation pi rho b^2 omega^2 vanishes), so the interpolated functions are
// g(t) = k^2 l(k), t = ln k; l = g / k^2 and dl/dk = (dg/dt / k - 2 g) / k^2 are recovered
// exactly from them.
//
// Nodes. [ln k_min, ln k_max] is cut into panels; on each, Chebyshev-Lobatto nodes
// tau_i = cos(pi i / n), n = 16, 32, 64, each set reusing the previous one's values, until the
// error estimate below is under the tolerance; a panel that needs more than 64 + 1 nodes is
// halved. Each node costs one direct evaluation of the N-entry table on a fixed discretisation
// (the pressure modes M of the largest k, so at least as fine as cascade_coefficients' default
// everywhere in the range, and one near-upstream quadrature valid over the range), which agrees
// with cascade_coefficients to its own discretisation error (~1e-12, docs/aero.md).
//
// Error norm. For each r and k: e_r(k) = max over the 12 real numbers of |interpolant - direct|,
// divided by the magnitude of that r's table at k, max over the 6 coefficients of |l|. The
// estimate, per panel and r, is the sum of the magnitudes of the last max(3, n/8) Chebyshev
// coefficients (largest of the 12 functions) divided by the smallest table magnitude on the
// panel's nodes; error_estimate() is the largest over panels and r. It is an estimate, not a
// bound (it assumes the coefficients have started to fall geometrically); the tests check it
// against direct evaluations at random k.
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/aero_table.hpp"

namespace bladerow {

struct AeroInterpolantOptions {
  /// Target of error_estimate() (relative, see the header comment), in [1e-13, 1e-2].
  double tolerance = 1e-10;
  /// Budget of node evaluations (each one N-entry table), >= 17.
  int max_nodes = 1025;

  /// Throws std::invalid_argument naming the field if out of range.
  void validate() const;
};

class AeroInterpolant {
 public:
  /// Builds the interpolant (this is where the direct evaluations happen).
  ///   blades        N >= 1
  ///   elastic_axis  a, semichords aft of mid-chord (finite)
  ///   k_min, k_max  0 < k_min < k_max, finite
  /// Throws std::invalid_argument naming the parameter on bad input. Not reaching the
  /// tolerance within max_nodes is a result, not an error: see converged().
  AeroInterpolant(const CascadeGeometry& geometry, int blades, double elastic_axis, double k_min,
                  double k_max, const AeroOptions& aero = {},
                  const AeroInterpolantOptions& options = {});

  /// The N-entry table at k in [k_min, k_max] (std::invalid_argument outside).
  AeroTable table(double k) const;
  /// d/dk of every coefficient at k, same layout (elastic_axis as table()).
  AeroTable derivative(double k) const;

  /// Direct evaluations (N-entry tables at one k) the build cost.
  int nodes() const { return nodes_; }
  /// Largest per-panel, per-r error estimate (relative, see the header comment).
  double error_estimate() const { return error_estimate_; }
  /// error_estimate() <= options.tolerance.
  bool converged() const { return converged_; }
  /// Panels in ln k and the largest Chebyshev degree used on one.
  int panels() const { return static_cast<int>(panels_.size()); }
  int max_degree() const;

  int blades() const { return blades_; }
  double elastic_axis() const { return elastic_axis_; }
  double k_min() const { return k_min_; }
  double k_max() const { return k_max_; }

 private:
  struct Panel {
    double t0 = 0.0, t1 = 0.0;     // ln k range
    Eigen::MatrixXd coefficients;  // (degree + 1) x 12 N: Chebyshev coefficients of g
  };
  const Panel& panel_at(double k, const char* caller) const;
  AeroTable make_table(const Eigen::RowVectorXd& values) const;

  int blades_ = 0;
  double elastic_axis_ = 0.0, k_min_ = 0.0, k_max_ = 0.0;
  std::vector<Panel> panels_;
  int nodes_ = 0;
  double error_estimate_ = 0.0;
  bool converged_ = false;
};

/// An AeroTableFn (flutter/aero_cache.hpp: std::function<AeroTable(double k)>) backed by an
/// AeroInterpolant built here, once; the returned function shares it (copies are cheap) and
/// throws std::invalid_argument for k outside [k_min, k_max].
std::function<AeroTable(double)> interpolated_whitehead_aero(
    const CascadeGeometry& geometry, int blades, double elastic_axis, double k_min, double k_max,
    const AeroOptions& aero = {}, const AeroInterpolantOptions& options = {});

}  // namespace bladerow
