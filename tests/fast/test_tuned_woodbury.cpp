// The tuned (symbol-only) and Woodbury (m mistuned blades) solvers against the dense E-matrix
// path of solvers/ (Kaza & Kielb eq. 10-15 literally).
#include <gtest/gtest.h>

#include "bladerow/fast/mistuned_set.hpp"
#include "bladerow/fast/tuned_symbol.hpp"
#include "bladerow/fast/woodbury_solver.hpp"
#include "bladerow/operators/singular_system_error.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "fast_cases.hpp"

namespace bladerow {
namespace {

using fasttest::Case;
using fasttest::cd;
using fasttest::Kind;

const double kRatios[] = {0.6, 0.93, 0.99, 1.0, 1.02, 1.25};

class TunedFast : public ::testing::TestWithParam<Case> {};

TEST_P(TunedFast, EigenvaluesModesAndResponseMatchDense) {
  const Case c = GetParam();
  const BladeRow row = fasttest::make_row(c.n, c.dof, Kind::Tuned, c.damped);
  const AeroTable table = fasttest::decaying_table(c.n, 40 + c.n, 0.1);
  const TunedSymbol tuned(row, table);
  const EigenResult dense = eigen_e_matrix(row, table);
  const std::vector<TunedMode> modes = tuned.eigen();
  std::vector<cd> fast;
  for (const auto& m : modes) fast.push_back(m.gamma);
  const std::vector<cd> ref = fasttest::eigenvalues(dense);
  EXPECT_LE(fasttest::set_distance(fast, ref), 1e-10 * fasttest::max_abs(ref));

  // Modes: identical to solvers/tuned.hpp's per-r modes (same normalisation).
  const EigenResult per_r = eigen_tuned(row, table);
  ASSERT_EQ(per_r.modes.size(), modes.size());
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const Eigenmode e = tuned.expand(modes[i]);
    EXPECT_LE(std::abs(e.gamma - per_r.modes[i].gamma), 1e-12 * std::abs(e.gamma));
    EXPECT_LE(fasttest::rel_diff(e.blades, per_r.modes[i].blades), 1e-10) << "mode " << i;
  }

  for (int r : {0, c.n / 2, c.n - 1}) {
    for (double w : kRatios) {
      const WakeExcitation exc{r, cd(0.4, -0.1)};
      const ForcedResponse f = tuned.response(exc, w);
      const ForcedResponse e = response_e_matrix(row, table, exc, w);
      EXPECT_LE(fasttest::rel_diff(f.blades, e.blades), 1e-10) << "R " << r << " w " << w;
      EXPECT_LE(fasttest::rel_diff(f.waves, e.waves), 1e-10) << "R " << r << " w " << w;
    }
  }
}

std::vector<Case> tuned_cases() {
  std::vector<Case> out;
  for (Case c : fasttest::case_matrix({Kind::Tuned, Kind::Tuned})) out.push_back(c);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Rows, TunedFast, ::testing::ValuesIn(tuned_cases()), fasttest::CaseName());

class WoodburyFast : public ::testing::TestWithParam<Case> {};

TEST_P(WoodburyFast, ResponseMatchesDenseEMatrix) {
  const Case c = GetParam();
  const BladeRow row = fasttest::make_row(c.n, c.dof, c.kind, c.damped);
  const AeroTable table = fasttest::decaying_table(c.n, 90 + c.n, -0.05);
  const WoodburySolver solver(row, table);
  const AeroelasticSystem dense = assemble_system(row, table, Formulation::EMatrix);
  double worst = 0.0;
  for (int r : {0, c.n / 3, c.n - 1}) {
    for (double w : kRatios) {
      const WakeExcitation exc{r, cd(0.3, 0.2)};
      const ForcedResponse f = solver.response(exc, w);
      const ForcedResponse e = solve_response(dense, exc, w);
      worst = std::max(worst, fasttest::rel_diff(f.blades, e.blades));
      worst = std::max(worst, fasttest::rel_diff(f.waves, e.waves));
    }
  }
  EXPECT_LE(worst, 1e-10) << "m = " << solver.mistuned_count();
  RecordProperty("worst_relative_difference", fasttest::sci(worst));
}

INSTANTIATE_TEST_SUITE_P(
    Rows, WoodburyFast,
    ::testing::ValuesIn(fasttest::case_matrix({Kind::Rogue, Kind::Alternating, Kind::ExplicitList,
                                               Kind::Random, Kind::AllFields})),
    fasttest::CaseName());

TEST(WoodburyFast, RealCascadeRogueBladeN56) {
  const int n = 56;
  BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::Rogue, true);
  for (auto& b : row.blades) b.mu = 258.5;  // Rotor-12 mass ratio, k = 1.2
  const AeroTable table = fasttest::cascade_table(n, 1.2, row.blades[0].a);
  const WoodburySolver solver(row, table);
  EXPECT_EQ(solver.mistuned_count(), 1);
  EXPECT_EQ(solver.mistuned().front(), n / 3);
  for (double w : {0.98, 0.999, 1.0, 1.004}) {
    const WakeExcitation exc{11, 1.0};
    const ForcedResponse f = solver.response(exc, w);
    const ForcedResponse e = response_e_matrix(row, table, exc, w);
    EXPECT_LE(fasttest::rel_diff(f.blades, e.blades), 1e-10) << "w " << w;
  }
}

TEST(WoodburyFast, ExplicitReferenceAndGeneralRightHandSide) {
  const int n = 8;
  const BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::ExplicitList, true);
  const AeroTable table = fasttest::decaying_table(n, 3, 0.0);
  WoodburyOptions options;
  options.reference = row.blades[0];  // blade 0 is one of the changed ones: m = N - 1
  const WoodburySolver solver(row, table, options);
  EXPECT_EQ(solver.mistuned_count(), n - 1);
  const RowImpedance z(row, table);
  const cd gamma(1.01, 0.0);
  fasttest::Uniform u(5);
  Eigen::VectorXcd f(z.size());
  for (Eigen::Index i = 0; i < f.size(); ++i) f(i) = u.complex(1.0);
  const Eigen::VectorXcd x = solver.solve(gamma, f);
  Eigen::VectorXcd zx(z.size());
  z.apply(gamma, x, zx);
  EXPECT_LE((zx - f).norm(), 1e-12 * f.norm());
}

TEST(WoodburyFast, MistunedAxesAreRejected) {
  const BladeRow row = fasttest::make_row(8, DofModel::Coupled, Kind::Axes, true);
  EXPECT_THROW(WoodburySolver(row, fasttest::decaying_table(8, 1)), std::invalid_argument);
}

TEST(WoodburyFast, MostCommonBladeIsTheNominalOne) {
  const BladeRow row = fasttest::make_row(7, DofModel::Coupled, Kind::Rogue, true);
  EXPECT_EQ(most_common_blade(row), row.blades[0]);
  EXPECT_EQ(mistuned_blades(row, row.blades[0]), std::vector<int>{7 / 3});
}

}  // namespace
}  // namespace bladerow
