// The solver choice: Auto's picks, forced paths agreeing with the dense reference, names.
#include <gtest/gtest.h>

#include "bladerow/fast/fast_solve.hpp"
#include "bladerow/fast/solver_choice.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "fast_cases.hpp"

namespace bladerow {
namespace {

using fasttest::cd;
using fasttest::Kind;

TEST(SolverChoice, NamesRoundTrip) {
  for (SolverChoice c :
       {SolverChoice::Auto, SolverChoice::Dense, SolverChoice::Tuned, SolverChoice::Woodbury,
        SolverChoice::Krylov, SolverChoice::Schur, SolverChoice::Truncated}) {
    EXPECT_EQ(SolverChoiceFromString(ToString(c)), c);
  }
  for (SolveRequest r : {SolveRequest::Response, SolveRequest::Sweep, SolveRequest::AllEigenvalues,
                         SolveRequest::LeastStable}) {
    EXPECT_EQ(SolveRequestFromString(ToString(r)), r);
  }
  EXPECT_THROW(SolverChoiceFromString("fastest"), std::invalid_argument);
  EXPECT_THROW(SolveRequestFromString("flutter"), std::invalid_argument);
}

TEST(SolverChoice, AutoPicksByStructure) {
  const auto pick = [](const BladeRow& row, SolveRequest r, int f = 1) {
    return choose_solver(row, r, f).solver;
  };
  const BladeRow tuned = fasttest::make_row(56, DofModel::Coupled, Kind::Tuned, true);
  const BladeRow rogue = fasttest::make_row(56, DofModel::Coupled, Kind::Rogue, true);
  const BladeRow random = fasttest::make_row(56, DofModel::Coupled, Kind::Random, true);
  const BladeRow axes = fasttest::make_row(56, DofModel::Coupled, Kind::Axes, true);
  EXPECT_EQ(pick(tuned, SolveRequest::Response), SolverChoice::Tuned);
  EXPECT_EQ(pick(rogue, SolveRequest::Response), SolverChoice::Woodbury);
  EXPECT_EQ(pick(rogue, SolveRequest::AllEigenvalues), SolverChoice::Woodbury);
  EXPECT_EQ(pick(random, SolveRequest::Response), SolverChoice::Krylov);
  // The Schur form pays only for many frequencies (cost model in solver_choice.cpp): at
  // N = 56 coupled from ~190 on (so the 500-point sweep takes it), at N = 40 from ~115; a
  // sweep on 4 threads divides the Krylov cost by 4 and keeps GMRES + KLU at 500 points.
  EXPECT_EQ(pick(random, SolveRequest::Sweep, 5000), SolverChoice::Schur);
  EXPECT_EQ(pick(random, SolveRequest::Sweep, 500), SolverChoice::Schur);
  EXPECT_EQ(pick(random, SolveRequest::Sweep, 100), SolverChoice::Krylov);
  EXPECT_EQ(choose_solver(random, SolveRequest::Sweep, 500, std::nullopt, 4).solver,
            SolverChoice::Krylov);
  const BladeRow random40 = fasttest::make_row(40, DofModel::Coupled, Kind::Random, true);
  EXPECT_EQ(pick(random40, SolveRequest::Sweep, 1000), SolverChoice::Schur);
  EXPECT_EQ(pick(random40, SolveRequest::Sweep, 50), SolverChoice::Krylov);
  EXPECT_EQ(pick(random, SolveRequest::Sweep, 2), SolverChoice::Krylov);
  EXPECT_EQ(pick(random, SolveRequest::AllEigenvalues), SolverChoice::Dense);
  EXPECT_EQ(pick(random, SolveRequest::LeastStable), SolverChoice::Dense);
  EXPECT_EQ(pick(axes, SolveRequest::Response), SolverChoice::Krylov);
  const SolverPlan p = choose_solver(rogue, SolveRequest::Response);
  EXPECT_EQ(p.mistuned, 1);
  EXPECT_TRUE(p.common_axis);
  // A BendingOnly row whose only mistuning is omega_alpha is tuned in its kept DOF.
  std::vector<double> deviation(8, 0.0);
  deviation[3] = 0.05;
  const BladeRow bending =
      apply_deviations(make_tuned_row(8, fasttest::light_blade(true), DofModel::BendingOnly),
                       BladeField::OmegaAlpha, deviation);
  EXPECT_EQ(pick(bending, SolveRequest::Response), SolverChoice::Tuned);
  const BladeRow large = fasttest::make_row(600, DofModel::TorsionOnly, Kind::Random, true);
  EXPECT_EQ(pick(large, SolveRequest::LeastStable), SolverChoice::Krylov);
}

TEST(SolverChoice, EveryForcedPathAgreesWithDense) {
  const WakeExcitation exc{3, 1.0};  // engine order 3, unit gust
  const int n = 16;
  const BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::Rogue, true);
  const AeroTable table = fasttest::decaying_table(n, 21, 0.0);
  const ForcedResponse ref = response_e_matrix(row, table, exc, 0.98);
  for (SolverChoice c : {SolverChoice::Auto, SolverChoice::Dense, SolverChoice::Woodbury,
                         SolverChoice::Krylov, SolverChoice::Schur}) {
    FastOptions o;
    o.solver = c;
    o.krylov.gmres.tolerance = 1e-13;
    FastSummary s;
    const ForcedResponse f = fast_response(row, table, exc, 0.98, o, &s);
    EXPECT_LE(fasttest::rel_diff(f.blades, ref.blades), 1e-10) << s.BriefReport();
    const std::vector<ForcedResponse> sw = fast_sweep(row, table, exc, {0.9, 0.98}, o, &s);
    EXPECT_LE(fasttest::rel_diff(sw[1].blades, ref.blades), 1e-10) << s.BriefReport();
  }
  FastOptions truncated;
  truncated.solver = SolverChoice::Truncated;
  FastSummary s;
  fast_response(row, table, exc, 0.98, truncated, &s);
  EXPECT_GT(s.truncated_residual, 0.0);
  FastOptions tuned;
  tuned.solver = SolverChoice::Tuned;
  EXPECT_THROW(fast_response(row, table, exc, 0.98, tuned), std::invalid_argument);

  const std::vector<cd> dense = fasttest::eigenvalues(eigen_e_matrix(row, table));
  for (SolverChoice c : {SolverChoice::Auto, SolverChoice::Woodbury, SolverChoice::Dense}) {
    FastOptions o;
    o.solver = c;
    const std::vector<cd> fast = fasttest::eigenvalues(fast_eigen(row, table, o));
    EXPECT_LE(fasttest::set_distance(fast, dense), 1e-10 * fasttest::max_abs(dense));
  }
  FastOptions schur;
  schur.solver = SolverChoice::Schur;
  EXPECT_THROW(fast_eigen(row, table, schur), std::invalid_argument);
  FastOptions ls;
  ls.least_stable.count = 4;
  ls.solver = SolverChoice::Krylov;
  const EigenResult k = fast_least_stable(row, table, ls);
  ls.solver = SolverChoice::Auto;
  const EigenResult a = fast_least_stable(row, table, ls);
  ASSERT_EQ(k.modes.size(), 4u);
  ASSERT_EQ(a.modes.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(k.modes[i].frequency.mu_bar, a.modes[i].frequency.mu_bar, 1e-10);
  }
}

}  // namespace
}  // namespace bladerow
