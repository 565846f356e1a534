#pragma once
// Matrices of the linalg tests: seeded random complex matrices (the library's fixed generator,
// structure/random_normal.hpp, so every platform sees the same entries) and aeroelastic
// matrices H = K^{-1}(M + A_phys) of Rotor-12-like rows (Whitehead's theory, every blade
// randomly mistuned), plus the checks shared by the eigen and Schur tests.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/aeroelastic_system.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "bladerow/structure/random_normal.hpp"
#include "support/rotor12.hpp"

namespace bladerow::linalgtest {

using cd = std::complex<double>;
constexpr double kEps = std::numeric_limits<double>::epsilon();

enum class Source { Random, Aeroelastic, AeroelasticAxes };

struct MatrixCase {
  Source source = Source::Random;
  int size = 1;  ///< n for Random; the blade count N for the aeroelastic rows (n = N d)
  DofModel dof = DofModel::Coupled;

  std::string name() const {
    const std::string s = source == Source::Random        ? "Random"
                          : source == Source::Aeroelastic ? "Aeroelastic"
                                                          : "AeroelasticAxes";
    const std::string d = source == Source::Random       ? ""
                          : dof == DofModel::Coupled     ? "_Coupled"
                          : dof == DofModel::TorsionOnly ? "_Torsion"
                                                         : "_Bending";
    return s + "_" + std::to_string(size) + d;
  }
  friend std::ostream& operator<<(std::ostream& os, const MatrixCase& c) { return os << c.name(); }
};

struct CaseName {
  template <class Info>
  std::string operator()(const Info& info) const {
    return info.param.name();
  }
};

/// "1.23e-15": for RecordProperty.
inline std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}

/// Entries with real and imaginary parts uniform in [-1, 1).
inline Eigen::MatrixXcd random_matrix(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  Xoshiro256StarStar g(seed);
  Eigen::MatrixXcd a(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) {
      const double re = 2.0 * g.uniform() - 1.0, im = 2.0 * g.uniform() - 1.0;
      a(i, j) = cd(re, im);
    }
  }
  return a;
}

/// H of a Rotor-12-like row (k = 0.8, zeta = 0.002), every blade mistuned at random (sigma =
/// 2 % on omega_alpha; with AeroelasticAxes also the elastic axis, sigma = 0.02 semichords).
inline Eigen::MatrixXcd aeroelastic_matrix(int blades, DofModel dof, bool axes) {
  namespace r12 = test::rotor12;
  BladeRow row = make_tuned_row(blades, r12::blade(0.0, r12::kOmegaHRatio, 0.002), dof);
  MistuningSpec spec;
  spec.kind = MistuningKind::RandomNormal;
  spec.field = BladeField::OmegaAlpha;
  spec.level = 0.02;
  spec.seed = 31 + static_cast<std::uint64_t>(blades);
  row = apply_mistuning(row, spec);
  if (axes) {
    spec.field = BladeField::ElasticAxis;
    spec.scale = MistuningScale::Absolute;
    spec.seed += 1000;
    row = apply_mistuning(row, spec);
  }
  AeroTable table;
  table.elastic_axis = 0.0;
  table.per_r = cascade_coefficients_all(r12::geometry(), 0.8, blades, 0.0);
  return assemble_system(row, table, Formulation::Physical).op.dense();
}

inline Eigen::MatrixXcd make_matrix(const MatrixCase& c) {
  if (c.source == Source::Random) return random_matrix(c.size, c.size, 1000 + c.size);
  return aeroelastic_matrix(c.size, c.dof, c.source == Source::AeroelasticAxes);
}

inline std::vector<MatrixCase> matrix_cases() {
  std::vector<MatrixCase> out;
  for (int n : {1, 2, 3, 7, 16, 56, 112}) out.push_back({Source::Random, n, DofModel::Coupled});
  out.push_back({Source::Aeroelastic, 3, DofModel::Coupled});
  out.push_back({Source::Aeroelastic, 8, DofModel::TorsionOnly});
  out.push_back({Source::Aeroelastic, 13, DofModel::BendingOnly});
  out.push_back({Source::Aeroelastic, 56, DofModel::Coupled});
  out.push_back({Source::AeroelasticAxes, 7, DofModel::Coupled});
  out.push_back({Source::AeroelasticAxes, 29, DofModel::Coupled});
  return out;
}

/// Pairs (i, j) matching a[i] to b[j], one to one, greedily by increasing distance |a_i - b_j|
/// over all pairs (exact for separated values; for a cluster any assignment inside it is as
/// good for the tolerance checks).
inline std::vector<std::pair<Eigen::Index, Eigen::Index>> match(const Eigen::VectorXcd& a,
                                                                const Eigen::VectorXcd& b) {
  struct Candidate {
    double distance;
    Eigen::Index i, j;
  };
  std::vector<Candidate> all;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    for (Eigen::Index j = 0; j < b.size(); ++j) all.push_back({std::abs(a(i) - b(j)), i, j});
  }
  std::sort(all.begin(), all.end(),
            [](const Candidate& x, const Candidate& y) { return x.distance < y.distance; });
  std::vector<bool> used_a(static_cast<std::size_t>(a.size())),
      used_b(static_cast<std::size_t>(b.size()));
  std::vector<std::pair<Eigen::Index, Eigen::Index>> out;
  for (const Candidate& c : all) {
    if (used_a[static_cast<std::size_t>(c.i)] || used_b[static_cast<std::size_t>(c.j)]) continue;
    used_a[static_cast<std::size_t>(c.i)] = used_b[static_cast<std::size_t>(c.j)] = true;
    out.emplace_back(c.i, c.j);
  }
  return out;
}

}  // namespace bladerow::linalgtest
