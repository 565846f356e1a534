// Without interblade coupling (every A_r the isolated airfoil's) the blades decouple, so the
// row's eigenvalues are the union of N typical-section problems. The reference is the
// classical k-method determinant of each section, written out as a quadratic in gamma with the
// Theodorsen coefficients evaluated directly at the blade's own elastic axis, while the row is
// given one table about mid-chord: this checks the axis transfer, the assembly and both
// formulations against an independent calculation.
#include <gtest/gtest.h>

#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "support/test_names.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

using test::cd;

/// Roots of det([[mu + l_hh, mu x + l_ha], [mu x + l_ah, mu r^2 + l_aa]] - gamma diag(G_Kh, G_Ka)).
std::vector<cd> section_roots(const BladeProperties& b, double omega0, double k, DofModel dof) {
  const AeroCoefficients c = test::isolated_airfoil(k, b.a);
  const cd gkh = b.mu * std::pow(b.omega_h / omega0, 2) * cd(1.0, 2.0 * b.zeta_h);
  const cd gka = b.mu * b.r_alpha * b.r_alpha * std::pow(b.omega_alpha / omega0, 2) *
                 cd(1.0, 2.0 * b.zeta_alpha);
  const cd k11 = b.mu + c.l_hh(), k12 = b.mu * b.x_alpha + c.l_ha();
  const cd k21 = b.mu * b.x_alpha + c.l_ah(), k22 = b.mu * b.r_alpha * b.r_alpha + c.l_aa();
  if (dof == DofModel::TorsionOnly) return {k22 / gka};
  if (dof == DofModel::BendingOnly) return {k11 / gkh};
  // gkh gka gamma^2 - (k11 gka + k22 gkh) gamma + (k11 k22 - k12 k21) = 0
  const cd qa = gkh * gka, qb = -(k11 * gka + k22 * gkh), qc = k11 * k22 - k12 * k21;
  const cd disc = std::sqrt(qb * qb - 4.0 * qa * qc);
  const cd g1 = (-qb + disc) / (2.0 * qa);
  return {g1, qc / (qa * g1)};  // product of roots = qc/qa (avoids cancellation)
}

class IsolatedSection : public ::testing::TestWithParam<DofModel> {};

TEST_P(IsolatedSection, RowIsUnionOfSections) {
  const DofModel dof = GetParam();
  const int n = 6;
  const double k = 0.4;
  const BladeRow row = test::random_mistuned_row(n, dof, 17, /*mistune_axis=*/true);
  const AeroTable table = test::isolated_table(n, k, 0.0);
  const double omega0 = reference_frequency(row);
  std::vector<cd> reference;
  for (const auto& b : row.blades) {
    for (cd g : section_roots(b, omega0, k, dof)) reference.push_back(g);
  }
  for (Formulation f : {Formulation::EMatrix, Formulation::Physical}) {
    const EigenResult result = solve_eigen(assemble_system(row, table, f));
    double err = 0.0;
    test::match_sets(reference, test::eigenvalues(result), &err);
    EXPECT_LE(err, 1e-12) << ToString(f);
    // Each mode lives on one blade.
    for (const Eigenmode& m : result.modes) {
      EXPECT_NEAR(inverse_participation_ratio(m.blades), 1.0, 1e-10);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllDofs, IsolatedSection,
                         ::testing::Values(DofModel::Coupled, DofModel::TorsionOnly,
                                           DofModel::BendingOnly),
                         test::DofParamName());

TEST(IsolatedSection, TunedRowIsTheTypicalSectionNTimes) {
  BladeProperties b = test::nominal_blade();
  b.a = 0.3;
  const BladeRow row = make_tuned_row(4, b, DofModel::Coupled);
  const auto roots = section_roots(b, 1.0, 0.8, DofModel::Coupled);
  const EigenResult result = eigen_tuned(row, test::isolated_table(4, 0.8, -0.5));
  for (const Eigenmode& m : result.modes) {
    EXPECT_LE(std::min(std::abs(m.gamma - roots[0]), std::abs(m.gamma - roots[1])), 1e-13);
  }
  // IPR of a tuned travelling wave: 1/N.
  EXPECT_NEAR(inverse_participation_ratio(result.modes[0].blades), 0.25, 1e-14);
}

}  // namespace
}  // namespace bladerow
