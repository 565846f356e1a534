// All eigenvalues of rows with m mistuned blades by the secular (Aberth) solver, against the
// dense E-matrix eigen-solve (sets), with mode residuals and the trace check.
#include <gtest/gtest.h>

#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/fast/secular_eigen.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "fast_cases.hpp"

namespace bladerow {
namespace {

using fasttest::Case;
using fasttest::cd;
using fasttest::Kind;

class SecularFast : public ::testing::TestWithParam<Case> {};

TEST_P(SecularFast, EigenvaluesMatchDenseAsSets) {
  const Case c = GetParam();
  const BladeRow row = fasttest::make_row(c.n, c.dof, c.kind, c.damped);
  const AeroTable table = fasttest::decaying_table(c.n, 200 + c.n, 0.0);
  SecularEigenSummary summary;
  const EigenResult fast = eigen_secular(row, table, {}, &summary);
  const EigenResult dense = eigen_e_matrix(row, table);
  const std::vector<cd> ref = fasttest::eigenvalues(dense);
  const double err =
      fasttest::set_distance(fasttest::eigenvalues(fast), ref) / fasttest::max_abs(ref);
  EXPECT_LE(err, 1e-10) << summary.BriefReport();
  EXPECT_TRUE(summary.complete) << summary.BriefReport();
  EXPECT_LE(summary.max_residual, 1e-11) << summary.BriefReport();
  RecordProperty("eigenvalue_set_error", fasttest::sci(err));
  RecordProperty("summary", summary.BriefReport());
}

std::vector<Case> secular_cases() {
  std::vector<Case> out;
  for (const Case& c :
       fasttest::case_matrix({Kind::Rogue, Kind::ExplicitList, Kind::Alternating})) {
    // Alternating mistuning has m = N/2: beyond m d = 40 it is not the m << N regime (each
    // root costs O((m d)^3)); the dense or Krylov paths serve it.
    if (c.kind == Kind::Alternating && c.n / 2 * dofs_per_blade(c.dof) > 40) continue;
    out.push_back(c);
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Rows, SecularFast, ::testing::ValuesIn(secular_cases()),
                         fasttest::CaseName());

// A symmetric cascade (c_m = c_{-m}, so A_r = A_{N-r}): the tuned waves r and N-r are
// degenerate and one combination of each pair survives a rogue blade exactly.
TEST(SecularFast, PersistingTunedModesOfASymmetricTable) {
  const int n = 16;
  AeroTable table = fasttest::decaying_table(n, 5, 0.0);
  for (int r = 1; r < n / 2; ++r) {
    const AeroCoefficients mean = [&] {
      AeroCoefficients a;
      a.motion = 0.5 * (table.per_r[r].motion + table.per_r[n - r].motion);
      a.wake = table.per_r[r].wake;
      return a;
    }();
    table.per_r[r] = mean;
    table.per_r[n - r] = mean;
  }
  const BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::Rogue, true);
  SecularEigenSummary summary;
  const EigenResult fast = eigen_secular(row, table, {}, &summary);
  EXPECT_EQ(summary.persisting, 2 * (n / 2 - 1)) << summary.BriefReport();
  const std::vector<cd> ref = fasttest::eigenvalues(eigen_e_matrix(row, table));
  EXPECT_LE(fasttest::set_distance(fasttest::eigenvalues(fast), ref),
            1e-10 * fasttest::max_abs(ref))
      << summary.BriefReport();
  EXPECT_TRUE(summary.complete);
  EXPECT_LE(summary.max_residual, 1e-11);
}

TEST(SecularFast, RealCascadeRogueN56) {
  const int n = 56;
  BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::Rogue, false);
  for (auto& b : row.blades) b.mu = 258.5;
  const AeroTable table = fasttest::cascade_table(n, 1.2, row.blades[0].a);
  SecularEigenSummary summary;
  const EigenResult fast = eigen_secular(row, table, {}, &summary);
  const std::vector<cd> ref = fasttest::eigenvalues(eigen_e_matrix(row, table));
  EXPECT_LE(fasttest::set_distance(fasttest::eigenvalues(fast), ref),
            1e-10 * fasttest::max_abs(ref))
      << summary.BriefReport();
  EXPECT_TRUE(summary.complete);
}

TEST(SecularFast, BadOptions) {
  SecularEigenOptions o;
  o.max_iterations = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  const BladeRow row = fasttest::make_row(4, DofModel::Coupled, Kind::Axes, true);
  EXPECT_THROW(eigen_secular(row, fasttest::decaying_table(4, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
