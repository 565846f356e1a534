// Tuned rows: the per-r problems (eq. 1) against both dense formulations.
#include <gtest/gtest.h>

#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "support/test_names.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

using test::cd;

class Tuned : public ::testing::TestWithParam<std::tuple<int, DofModel>> {};

TEST_P(Tuned, PerWaveEqualsDense) {
  const auto [n, dof] = GetParam();
  BladeProperties b = test::nominal_blade();
  const BladeRow row = make_tuned_row(n, b, dof);
  const AeroTable table = test::random_table(n, 500 + n, 0.2);  // table about another axis
  const EigenResult tuned = eigen_tuned(row, table);
  for (Formulation f : {Formulation::EMatrix, Formulation::Physical}) {
    const AeroelasticSystem sys = assemble_system(row, table, f);
    const EigenResult dense = solve_eigen(sys);
    const auto gt = test::eigenvalues(tuned), gd = test::eigenvalues(dense);
    double err = 0.0;
    const auto match = test::match_sets(gt, gd, &err);
    EXPECT_LE(err, 1e-12) << ToString(f);
    for (std::size_t i = 0; i < gt.size(); ++i) {
      const Eigenmode& mt = tuned.modes[i];
      // A tuned mode is one travelling wave: all blades the same amplitude, one r.
      EXPECT_EQ((mt.wave_content.array() > 0.0).count(), 1);
      EXPECT_LE((mt.blades.rowwise().norm().array() - mt.blades.row(0).norm()).abs().maxCoeff(),
                1e-14);
      if (test::isolation(gt, i) > 1e-6) {
        EXPECT_LE(test::distance_up_to_scale(mt.blades, dense.modes[match[i]].blades), 1e-10);
        EXPECT_EQ(mt.dominant_r, dense.modes[match[i]].dominant_r);
      }
    }
    for (int r : {0, n - 1, n / 3}) {
      for (double w : {0.7, 1.0, 1.02}) {
        const ForcedResponse ft = response_tuned(row, table, WakeExcitation{r, 1.0}, w);
        const ForcedResponse fd = solve_response(sys, WakeExcitation{r, 1.0}, w);
        EXPECT_LE((ft.blades - fd.blades).norm(), 1e-11 * ft.blades.norm());
        EXPECT_LE((ft.waves - fd.waves).norm(), 1e-11 * ft.waves.norm());
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, Tuned,
                         ::testing::Combine(::testing::Values(2, 3, 5, 8, 12, 56),
                                            ::testing::Values(DofModel::Coupled,
                                                              DofModel::TorsionOnly,
                                                              DofModel::BendingOnly)),
                         test::SizeDofParamName());

TEST(Tuned, WaveMatricesAreDPlusGA) {
  const BladeRow row = make_tuned_row(4, test::nominal_blade(), DofModel::Coupled);
  const AeroTable table = test::random_table(4, 3, row.blades[0].a);
  const auto p = tuned_wave_matrices(row, table);
  // Written out: D_0 + G_0 A_r with G_Kh, G_Ka of eq. (11).
  const BladeProperties& b = row.blades[0];
  const cd gkh = b.mu * b.omega_h * b.omega_h * cd(1.0, 2.0 * b.zeta_h);
  const cd gka = b.mu * b.r_alpha * b.r_alpha * cd(1.0, 2.0 * b.zeta_alpha);
  for (int r = 0; r < 4; ++r) {
    const Eigen::Matrix2cd& a = table.per_r[r].motion;
    Eigen::Matrix2cd ref;
    ref << (b.mu + a(0, 0)) / gkh, (b.mu * b.x_alpha + a(0, 1)) / gkh,
        (b.mu * b.x_alpha + a(1, 0)) / gka, (b.mu * b.r_alpha * b.r_alpha + a(1, 1)) / gka;
    EXPECT_LE((p[r] - ref).norm(), 1e-15 * ref.norm());
  }
}

TEST(Tuned, RejectsMistunedRows) {
  BladeRow row = make_tuned_row(4, test::nominal_blade(), DofModel::Coupled);
  row.blades[2].zeta_alpha = 0.02;
  try {
    eigen_tuned(row, test::random_table(4, 1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("blade 2 differs from blade 0 in zeta_alpha"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bladerow
