// Alternating mistuning couples only the waves r and r + N/2 (Kaza & Kielb 1981, sec. IV.B,
// fig. 5): every mode has exactly two non-zero r-components, all even blades have the same
// amplitude and all odd blades the same amplitude.
#include <gtest/gtest.h>

#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "support/test_names.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

class Alternating : public ::testing::TestWithParam<std::tuple<int, DofModel>> {};

TEST_P(Alternating, OnlyPairsRAndRPlusHalfNCouple) {
  const auto [n, dof] = GetParam();
  BladeRow row = make_tuned_row(n, test::nominal_blade(), dof);
  row = apply_deviations(row, BladeField::OmegaAlpha, alternating_deviations(n, 0.02));
  row = apply_deviations(row, BladeField::OmegaH, alternating_deviations(n, -0.03));
  const AeroTable table = test::random_table(n, 900 + n);
  for (Formulation f : {Formulation::EMatrix, Formulation::Physical}) {
    const EigenResult result = solve_eigen(assemble_system(row, table, f));
    for (const Eigenmode& m : result.modes) {
      const double peak = m.wave_content.maxCoeff();
      std::vector<int> nonzero;
      for (int r = 0; r < n; ++r) {
        if (m.wave_content(r) > 1e-10 * peak) nonzero.push_back(r);
      }
      ASSERT_EQ(nonzero.size(), 2u) << ToString(f) << " gamma = " << m.gamma;
      EXPECT_EQ(nonzero[1] - nonzero[0], n / 2);
      for (int j = 0; j < 2; ++j) {
        for (int s = 2; s < n; ++s) {
          EXPECT_NEAR(std::abs(m.blades(s, j)), std::abs(m.blades(s % 2, j)), 1e-10);
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EvenSizes, Alternating,
                         ::testing::Combine(::testing::Values(2, 4, 8, 12, 56),
                                            ::testing::Values(DofModel::Coupled,
                                                              DofModel::TorsionOnly)),
                         test::SizeDofParamName());

TEST(Alternating, RandomMistuningCouplesEverything) {
  // The same check must fail for a generic mistuning (the test above can discriminate).
  const int n = 8;
  BladeRow row = make_tuned_row(n, test::nominal_blade(), DofModel::TorsionOnly);
  row = apply_deviations(row, BladeField::OmegaAlpha, random_normal_deviations(n, 0.02, 5));
  const EigenResult result = eigen_e_matrix(row, test::random_table(n, 3));
  for (const Eigenmode& m : result.modes) {
    EXPECT_GT((m.wave_content.array() > 1e-10 * m.wave_content.maxCoeff()).count(), 2);
  }
}

}  // namespace
}  // namespace bladerow
