#pragma once
// Inputs of the fast-solver tests: coefficient tables (synthetic with interblade coupling that
// decays with blade distance, or Whitehead's cascade theory), blade rows with each mistuning
// kind, and comparison helpers. Every random number comes from the library's fixed generator
// (structure/random_normal.hpp), so each case is the same on every platform.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/operators/block_circulant_dense.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "bladerow/structure/random_normal.hpp"
#include "support/uniform.hpp"

namespace bladerow::fasttest {

using cd = std::complex<double>;

using test::Uniform;

/// A synthetic table whose influence blocks c_m decay like 0.5^|m| (circular distance), so
/// the aerodynamic coupling is dense but dominated by near neighbours, as for a real cascade;
/// the self block has positive aerodynamic damping. A_r is obtained by the DFT of the c_m.
/// n values, real and imaginary parts uniform in [-1, 1].
inline Eigen::VectorXcd random_vector(Eigen::Index n, std::uint64_t seed) {
  Uniform u(seed);
  Eigen::VectorXcd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x(i) = u.complex(1.0);
  return x;
}

inline AeroTable decaying_table(int n, std::uint64_t seed, double axis = 0.0) {
  Uniform u(seed);
  std::vector<Eigen::Matrix2cd> c(static_cast<std::size_t>(n), Eigen::Matrix2cd::Zero());
  for (int m = 0; m < n; ++m) {
    const int dist = std::min(m, n - m);
    const double w = std::pow(0.5, dist);
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) c[m](i, j) = w * u.complex(0.4);
    }
  }
  c[0](0, 0) += cd(1.0, -0.8);
  c[0](1, 1) += cd(0.2, -0.3);
  c[0](0, 1) += cd(-0.4, -0.2);
  c[0](1, 0) += cd(0.1, 0.3);
  AeroTable t;
  t.elastic_axis = axis;
  for (int r = 0; r < n; ++r) {
    AeroCoefficients a;
    for (int m = 0; m < n; ++m) {
      const double phase =
          -2.0 * M_PI * static_cast<double>((static_cast<long long>(r) * m) % n) / n;
      a.motion += c[m] * std::polar(1.0, phase);
    }
    a.wake = Eigen::Vector2cd(u.complex(1.0), u.complex(1.0));
    t.per_r.push_back(a);
  }
  return t;
}

/// Whitehead's cascade (Rotor-12-like geometry: s/c = 0.534, stagger 55.6 deg), k given.
inline AeroTable cascade_table(int n, double k, double axis) {
  CascadeGeometry g;
  g.gap_chord = 0.534;
  g.stagger = 55.6 * M_PI / 180.0;
  AeroTable t;
  t.elastic_axis = axis;
  t.per_r = cascade_coefficients_all(g, k, n, axis);
  return t;
}

/// A light blade (mu = 20) so the aerodynamic coupling matters.
inline BladeProperties light_blade(bool damped) {
  // mu, r_alpha, x_alpha, a, omega_h, omega_alpha, zeta_h, zeta_alpha (blade_properties.hpp)
  return {20.0, 0.5, 0.1, -0.2, 0.55, 1.0, damped ? 0.004 : 0.0, damped ? 0.006 : 0.0};
}

enum class Kind { Tuned, Alternating, Random, Rogue, ExplicitList, AllFields, Axes };

inline std::string kind_name(Kind k) {
  switch (k) {
    case Kind::Tuned:
      return "Tuned";
    case Kind::Alternating:
      return "Alternating";
    case Kind::Random:
      return "Random";
    case Kind::Rogue:
      return "Rogue";
    case Kind::ExplicitList:
      return "ExplicitList";
    case Kind::AllFields:
      return "AllFields";
    case Kind::Axes:
      return "Axes";
  }
  return "?";
}

/// A row of N blades with one mistuning kind:
///   Alternating   2 % on omega_alpha (1.01 / 0.99);
///   Random        sigma = 1 % on omega_alpha (seeded), every blade;
///   Rogue         blade N/3 with omega_alpha +3 %;
///   ExplicitList  explicit per-blade omega_alpha list with three blades changed;
///   (BendingOnly rows: omega_h in place of omega_alpha throughout)
///   AllFields     every field of every blade randomly mistuned except the elastic axis;
///   Axes          AllFields plus the elastic axis.
inline BladeRow make_row(int n, DofModel dof, Kind kind, bool damped, std::uint64_t seed = 7) {
  const BladeRow tuned = make_tuned_row(n, light_blade(damped), dof);
  MistuningSpec spec;
  // The frequency that the DOF model keeps (a BendingOnly row ignores omega_alpha).
  const BladeField field =
      dof == DofModel::BendingOnly ? BladeField::OmegaH : BladeField::OmegaAlpha;
  spec.field = field;
  switch (kind) {
    case Kind::Tuned:
      return tuned;
    case Kind::Alternating:
      spec.kind = MistuningKind::Alternating;
      spec.level = 0.02;
      return apply_mistuning(tuned, spec);
    case Kind::Random:
      spec.kind = MistuningKind::RandomNormal;
      spec.level = 0.01;
      spec.seed = seed;
      return apply_mistuning(tuned, spec);
    case Kind::Rogue:
      spec.kind = MistuningKind::RogueBlade;
      spec.level = 0.03;
      spec.blade = n / 3;
      return apply_mistuning(tuned, spec);
    case Kind::ExplicitList: {
      spec.kind = MistuningKind::Explicit;
      const double nominal = get_field(tuned.blades[0], field);
      spec.values.assign(static_cast<std::size_t>(n), nominal);
      spec.values[0] = 1.02 * nominal;
      spec.values[static_cast<std::size_t>(n / 2)] = 0.985 * nominal;
      spec.values[static_cast<std::size_t>(n - 1)] = 1.01 * nominal;
      return apply_mistuning(tuned, spec);
    }
    case Kind::AllFields:
    case Kind::Axes: {
      Uniform u(seed);
      BladeRow row = tuned;
      for (auto& b : row.blades) {
        b.mu *= 1.0 + u(-0.05, 0.05);
        b.r_alpha *= 1.0 + u(-0.05, 0.05);
        b.x_alpha += u(-0.02, 0.02);
        if (kind == Kind::Axes) b.a += u(-0.1, 0.1);
        b.omega_h *= 1.0 + u(-0.03, 0.03);
        b.omega_alpha *= 1.0 + u(-0.03, 0.03);
        if (damped) {
          b.zeta_h = std::abs(b.zeta_h + u(-0.002, 0.002));
          b.zeta_alpha = std::abs(b.zeta_alpha + u(-0.002, 0.002));
        }
      }
      row.validate();
      return row;
    }
  }
  return tuned;
}

inline std::vector<cd> eigenvalues(const EigenResult& r) {
  std::vector<cd> out;
  for (const auto& m : r.modes) out.push_back(m.gamma);
  return out;
}

/// Largest distance of an optimal-ish greedy matching (closest pairs first) of two sets.
inline double set_distance(const std::vector<cd>& a, const std::vector<cd>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  struct Pair {
    double dist;
    std::size_t i, j;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) pairs.push_back({std::abs(a[i] - b[j]), i, j});
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& x, const Pair& y) { return x.dist < y.dist; });
  std::vector<bool> ua(a.size(), false), ub(b.size(), false);
  double worst = 0.0;
  std::size_t matched = 0;
  for (const Pair& p : pairs) {
    if (ua[p.i] || ub[p.j]) continue;
    ua[p.i] = ub[p.j] = true;
    worst = std::max(worst, p.dist);
    if (++matched == a.size()) break;
  }
  return worst;
}

inline double max_abs(const std::vector<cd>& v) {
  double m = 0.0;
  for (cd z : v) m = std::max(m, std::abs(z));
  return m;
}

/// "1.234e-15": for RecordProperty.
inline std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

inline double rel_diff(const Eigen::MatrixXcd& x, const Eigen::MatrixXcd& ref) {
  return (x - ref).norm() / ref.norm();
}

/// Blade amplitudes (N x 2) stacked back into the kept-DOF vector (N d).
inline Eigen::VectorXcd stack(const Eigen::MatrixXcd& blades, DofModel dof) {
  const int d = dofs_per_blade(dof);
  Eigen::VectorXcd x(blades.rows() * d);
  for (Eigen::Index s = 0; s < blades.rows(); ++s) {
    for (int j = 0; j < d; ++j) x(s * d + j) = blades(s, full_dof_index(dof, j));
  }
  return x;
}

}  // namespace bladerow::fasttest
