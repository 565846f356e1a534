#pragma once
// Shared test inputs: synthetic coefficient tables, the isolated-airfoil table (the Theodorsen /
// Sears closed form of support/aero_reference.hpp), randomly mistuned rows, and the
// comparison helpers (eigenvalue sets, vectors up to scale).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "bladerow/aero/coefficients.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "bladerow/structure/random_normal.hpp"
#include "support/aero_reference.hpp"
#include "support/uniform.hpp"

namespace bladerow::test {

using cd = std::complex<double>;

/// A double in scientific notation with 6 significant digits (for RecordProperty).
inline std::string sci(double v) {
  std::ostringstream os;
  os.precision(6);
  os << std::scientific << v;
  return os.str();
}

/// A random table with positive aerodynamic damping on the diagonal (Im l_hh, Im l_aa < 0),
/// different for every r, about axis `axis`.
inline AeroTable random_table(int n, std::uint64_t seed, double axis = 0.0) {
  Uniform u(seed);
  AeroTable t;
  t.elastic_axis = axis;
  for (int r = 0; r < n; ++r) {
    AeroCoefficients c;
    c.motion(0, 0) = cd(u(0.5, 1.5), -u(0.3, 1.0));
    c.motion(0, 1) = u.complex(0.6);
    c.motion(1, 0) = u.complex(0.6);
    c.motion(1, 1) = cd(u(-0.3, 0.3), -u(0.1, 0.5));
    c.wake = Eigen::Vector2cd(u.complex(1.0), u.complex(1.0));
    t.per_r.push_back(c);
  }
  return t;
}

/// No interblade coupling: every r has the isolated airfoil's coefficients.
inline AeroTable isolated_table(int n, double k, double a) {
  AeroTable t;
  t.elastic_axis = a;
  t.per_r.assign(static_cast<std::size_t>(n), isolated_airfoil(k, a));
  return t;
}

inline BladeProperties nominal_blade() {
  // mu, r_alpha, x_alpha, a, omega_h, omega_alpha, zeta_h, zeta_alpha (blade_properties.hpp)
  return {30.0, 0.5, 0.05, -0.1, 0.6, 1.0, 0.005, 0.01};
}

/// Every property of every blade randomly mistuned (including the elastic axis when
/// `mistune_axis`), reproducibly from `seed`.
inline BladeRow random_mistuned_row(int n, DofModel dof, std::uint64_t seed,
                                    bool mistune_axis = true) {
  Uniform u(seed);
  BladeRow row = make_tuned_row(n, nominal_blade(), dof);
  for (auto& b : row.blades) {
    b.mu *= 1.0 + u(-0.1, 0.1);
    b.r_alpha *= 1.0 + u(-0.1, 0.1);
    b.x_alpha += u(-0.03, 0.03);
    if (mistune_axis) b.a += u(-0.1, 0.1);
    b.omega_h *= 1.0 + u(-0.1, 0.1);
    b.omega_alpha *= 1.0 + u(-0.1, 0.1);
    b.zeta_h = std::abs(b.zeta_h + u(-0.003, 0.003));
    b.zeta_alpha = std::abs(b.zeta_alpha + u(-0.003, 0.003));
  }
  row.validate();
  return row;
}

inline std::vector<cd> eigenvalues(const EigenResult& r) {
  std::vector<cd> out;
  for (const auto& m : r.modes) out.push_back(m.gamma);
  return out;
}

/// Greedy matching of two eigenvalue sets; returns for each a[i] the index into b. The
/// maximum mismatch is returned in *max_error.
inline std::vector<int> match_sets(const std::vector<cd>& a, const std::vector<cd>& b,
                                   double* max_error) {
  std::vector<int> match(a.size(), -1);
  std::vector<bool> used(b.size(), false);
  *max_error = a.size() == b.size() ? 0.0 : std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (!used[j] && std::abs(a[i] - b[j]) < best) {
        best = std::abs(a[i] - b[j]);
        match[i] = static_cast<int>(j);
      }
    }
    if (match[i] >= 0) used[match[i]] = true;
    *max_error = std::max(*max_error, best);
  }
  return match;
}

/// min_c ||x - c y|| / ||x||: zero when x and y are the same vector up to a complex scale.
inline double distance_up_to_scale(const Eigen::MatrixXcd& x, const Eigen::MatrixXcd& y) {
  const Eigen::Map<const Eigen::VectorXcd> xv(x.data(), x.size());
  const Eigen::Map<const Eigen::VectorXcd> yv(y.data(), y.size());
  const cd c = yv.dot(xv) / yv.squaredNorm();
  return (xv - c * yv).norm() / xv.norm();
}

/// Distance from gamma to the nearest other eigenvalue of the set.
inline double isolation(const std::vector<cd>& set, std::size_t i) {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < set.size(); ++j) {
    if (j != i) gap = std::min(gap, std::abs(set[i] - set[j]));
  }
  return gap;
}

}  // namespace bladerow::test
