// Formulation 1 (E-matrix, eq. 10-14 literally) against formulation 2 (physical blade
// coordinates, block-circulant aerodynamics): eigenvalues as sets, eigenvectors up to scale and
// by residual, and forced responses, for N in {2, 3, 5, 8, 12, 56}, every DOF model, with every
// blade property randomly mistuned (elastic axes included).
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "bladerow/solvers/e_matrix_system.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/physical_system.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

using test::cd;

class FormulationsAgree : public ::testing::TestWithParam<std::tuple<int, DofModel, bool>> {};

TEST_P(FormulationsAgree, EigenvaluesModesAndResponses) {
  const auto [n, dof, mistune_axis] = GetParam();
  const BladeRow row = test::random_mistuned_row(n, dof, 1000 + n, mistune_axis);
  const AeroTable table = test::random_table(n, 77 + n, /*axis=*/0.05);

  const AeroelasticSystem e_sys = assemble_system(row, table, Formulation::EMatrix);
  const AeroelasticSystem p_sys = assemble_system(row, table, Formulation::Physical);
  const EigenResult e = solve_eigen(e_sys);
  const EigenResult p = solve_eigen(p_sys);
  const std::vector<cd> ge = test::eigenvalues(e);
  const std::vector<cd> gp = test::eigenvalues(p);
  ASSERT_EQ(ge.size(), static_cast<std::size_t>(n * dofs_per_blade(dof)));

  double scale = 0.0;
  for (cd g : ge) scale = std::max(scale, std::abs(g));
  double max_error = 0.0;
  const std::vector<int> match = test::match_sets(ge, gp, &max_error);
  EXPECT_LE(max_error, 1e-10 * scale) << "eigenvalue sets differ";

  // Eigenvectors: E-form X = E Y against physical X, up to scale (isolated eigenvalues), and
  // the residual of the E-form's X in the physical matrix H for every mode.
  const Eigen::MatrixXcd& h = p_sys.op.dense();
  const double h_norm = h.norm();
  double worst_vector = 0.0, worst_residual = 0.0;
  int compared = 0;
  for (std::size_t i = 0; i < ge.size(); ++i) {
    const Eigenmode& me = e.modes[i];
    const Eigenmode& mp = p.modes[match[i]];
    Eigen::VectorXcd x(n * dofs_per_blade(dof));
    for (int s = 0; s < n; ++s) {
      for (int j = 0; j < dofs_per_blade(dof); ++j) {
        x(s * dofs_per_blade(dof) + j) = me.blades(s, full_dof_index(dof, j));
      }
    }
    worst_residual = std::max(worst_residual, (h * x - me.gamma * x).norm() / (h_norm * x.norm()));
    if (test::isolation(ge, i) > 1e-5 * scale) {
      worst_vector = std::max(worst_vector, test::distance_up_to_scale(me.blades, mp.blades));
      // Both follow the same normalisation rule, so the interblade content agrees directly.
      worst_vector = std::max(worst_vector,
                              (me.wave_content - mp.wave_content).norm() / me.wave_content.norm());
      ++compared;
    }
  }
  EXPECT_LE(worst_residual, 1e-12);
  EXPECT_LE(worst_vector, 1e-10);
  EXPECT_GE(compared, static_cast<int>(ge.size()) / 2);

  // Forced responses at several engine orders and frequencies around the resonances.
  double worst_response = 0.0;
  for (int r : {0, n / 2, n - 1}) {
    for (double w : {0.55, 0.8, 0.97, 1.0, 1.04, 1.3}) {
      const ForcedResponse fe = solve_response(e_sys, WakeExcitation{r, cd(0.3, -0.2)}, w);
      const ForcedResponse fp = solve_response(p_sys, WakeExcitation{r, cd(0.3, -0.2)}, w);
      worst_response = std::max(worst_response, (fe.blades - fp.blades).norm() / fe.blades.norm());
      worst_response = std::max(worst_response, (fe.waves - fp.waves).norm() / fe.waves.norm());
    }
  }
  EXPECT_LE(worst_response, 1e-10);
  RecordProperty("max_eigenvalue_error", test::sci(max_error / scale));
  RecordProperty("max_response_error", test::sci(worst_response));
}

std::string name(const ::testing::TestParamInfo<std::tuple<int, DofModel, bool>>& info) {
  std::string dof = ToString(std::get<1>(info.param));
  for (char& c : dof) c = c == '-' ? '_' : c;
  return "N" + std::to_string(std::get<0>(info.param)) + "_" + dof +
         (std::get<2>(info.param) ? "_axes_mistuned" : "_common_axis");
}

INSTANTIATE_TEST_SUITE_P(AllSizes, FormulationsAgree,
                         ::testing::Combine(::testing::Values(2, 3, 5, 8, 12, 56),
                                            ::testing::Values(DofModel::Coupled,
                                                              DofModel::TorsionOnly,
                                                              DofModel::BendingOnly),
                                            ::testing::Bool()),
                         name);

TEST(FormulationsAgree, PhysicalMatrixIsSimilarToP) {
  // H = E P E^{-1} entry by entry (eq. 3): a stronger statement than equal spectra.
  const int n = 7;
  const BladeRow row = test::random_mistuned_row(n, DofModel::Coupled, 5);
  const AeroTable table = test::random_table(n, 6, -0.2);
  const EMatrixSystem e = assemble_e_matrix(row, table);
  const PhysicalSystem p = assemble_physical(row, table);
  EXPECT_LE((e.E * e.P * e.E_inv - p.H).norm(), 1e-13 * p.H.norm());
  EXPECT_LE((e.E * e.wake_rhs - p.wake_rhs).norm(), 1e-13 * p.wake_rhs.norm());
}

}  // namespace
}  // namespace bladerow
