// The least stable eigenvalues by shift-invert Arnoldi (ARPACK) on the FFT/GMRES/KLU operator,
// against the dense E-matrix eigen-solve: the returned mu_bar list equals the dense list's
// head and every returned eigenvalue is a dense eigenvalue.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "../flutter/flutter_rows.hpp"
#include "bladerow/fast/least_stable_eigen.hpp"
#include "bladerow/fast/mistuned_eigen_operator.hpp"
#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/k_grid.hpp"
#include "bladerow/operators/linear_operator.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/physical_system.hpp"
#include "fast/least_stable_bound.hpp"
#include "fast_cases.hpp"
#include "flutter/spectral_model.hpp"

namespace bladerow {
namespace {

using fasttest::Case;
using fasttest::cd;
using fasttest::Kind;

static_assert(is_linear_operator_v<MistunedEigenOperator>,
              "MistunedEigenOperator models LinearOperator");

class LeastStableFast : public ::testing::TestWithParam<Case> {};

TEST_P(LeastStableFast, MatchesTheDenseLeastStableModes) {
  const Case c = GetParam();
  const BladeRow row = fasttest::make_row(c.n, c.dof, c.kind, c.damped);
  const AeroTable table = fasttest::decaying_table(c.n, 500 + c.n, 0.0);
  LeastStableOptions options;
  const int n = c.n * dofs_per_blade(c.dof);
  options.count = std::min(10, std::max(1, n / 3));
  LeastStableSummary summary;
  const EigenResult fast = least_stable_eigen(row, table, options, &summary);
  const EigenResult dense = eigen_e_matrix(row, table);
  ASSERT_EQ(static_cast<int>(fast.modes.size()), options.count) << summary.BriefReport();
  const double scale = fasttest::max_abs(fasttest::eigenvalues(dense));
  double worst_value = 0.0, worst_mu = 0.0;
  for (int i = 0; i < options.count; ++i) {
    double nearest = 1e300;
    for (const auto& m : dense.modes)
      nearest = std::min(nearest, std::abs(m.gamma - fast.modes[i].gamma));
    worst_value = std::max(worst_value, nearest / scale);
    worst_mu = std::max(worst_mu,
                        std::abs(fast.modes[i].frequency.mu_bar - dense.modes[i].frequency.mu_bar));
  }
  EXPECT_LE(worst_value, 1e-10) << summary.BriefReport();
  EXPECT_LE(worst_mu, 1e-10) << summary.BriefReport();
  EXPECT_LE(summary.max_residual, 1e-11) << summary.BriefReport();
  RecordProperty("eigenvalue_error", fasttest::sci(worst_value));
  RecordProperty("summary", summary.BriefReport());
}

INSTANTIATE_TEST_SUITE_P(Rows, LeastStableFast,
                         ::testing::ValuesIn(fasttest::case_matrix(
                             {Kind::Random, Kind::Axes, Kind::Alternating, Kind::Rogue})),
                         fasttest::CaseName());

TEST(LeastStableFast, OperatorProductAndShiftSolveMatchDensePhysical) {
  const int n = 12;
  const BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::Axes, true);
  const AeroTable table = fasttest::decaying_table(n, 8, 0.1);
  const PhysicalSystem p = assemble_physical(row, table);
  const MistunedEigenOperator op(std::make_shared<const KrylovSolver>(row, table));
  fasttest::Uniform u(3);
  Eigen::VectorXcd x(2 * n);
  for (int i = 0; i < 2 * n; ++i) x(i) = u.complex(1.0);
  Eigen::VectorXcd y(2 * n);
  op.perform_op(x, y);
  EXPECT_LE((y - p.H * x).norm(), 1e-13 * (p.H * x).norm());
  const cd sigma(1.1, 0.05);
  const Eigen::VectorXcd z = op.shift_solver(sigma).solve(x);
  Eigen::MatrixXcd shifted = p.H;
  shifted.diagonal().array() -= sigma;
  EXPECT_LE((shifted * z - x).norm(), 1e-11 * x.norm());
}

// A caller's start vector (a continuation's, LeastStableOptions::start) changes the Krylov
// space, not the answer: the same least stable eigenvalues as the default start and the dense
// solve, from the modes of a nearby k and from a mode of another branch.
TEST(LeastStableFast, StartVectorGivesTheSameModes) {
  const int n = 24;
  const BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::Random, true);
  const AeroTable table = fasttest::decaying_table(n, 524, 0.0);
  LeastStableOptions options;
  options.count = 6;
  const EigenResult cold = least_stable_eigen(row, table, options);
  const EigenResult dense = eigen_e_matrix(row, table);
  ASSERT_EQ(static_cast<int>(cold.modes.size()), options.count);
  for (int variant = 0; variant < 2; ++variant) {
    LeastStableOptions warm = options;
    warm.start = Eigen::VectorXcd::Zero(2 * n);
    const Eigenmode& from = variant == 0 ? cold.modes[1] : dense.modes.back();
    for (int s = 0; s < n; ++s) warm.start.segment(2 * s, 2) = from.blades.row(s).transpose();
    const EigenResult again = least_stable_eigen(row, table, warm);
    ASSERT_EQ(again.modes.size(), cold.modes.size());
    for (int i = 0; i < options.count; ++i) {
      EXPECT_LE(std::abs(again.modes[i].gamma - cold.modes[i].gamma), 1e-10) << i;
      EXPECT_LE(std::abs(again.modes[i].frequency.mu_bar - dense.modes[i].frequency.mu_bar), 1e-10)
          << i;
    }
  }
  LeastStableOptions bad = options;
  bad.start = Eigen::VectorXcd::Zero(2 * n);
  EXPECT_THROW(bad.validate(), std::invalid_argument);  // zero
  bad.start = Eigen::VectorXcd::Ones(5);
  EXPECT_THROW(least_stable_eigen(row, table, bad), std::invalid_argument);  // wrong length
}

// The least-stable model's continuation in k (dense_spectrum.cpp: full Arnoldi solves with
// continued solves between them) against the dense eigen-solve at every k of a search grid:
// each solve's 10 eigenvalues are the dense spectrum's 10 least stable. The row is the
// constructed one of the flutter tests (test_spectral_model.cpp) whose critical branch ranks
// 34th of 64 at k_max and climbs into the least stable set as k falls: were a continued solve
// to hide a mode entering the set from outside its pool, the sets would differ there.
TEST(LeastStableFast, ContinuedSolvesReturnTheDenseLeastStableSet) {
  const int n = 32;
  const BladeRow row =
      flutter_test::make_row(n, flutter_test::Pattern::Random, DofModel::Coupled, 0.002);
  AeroCache aero(test::rotor12::geometry(), n, 0.0);
  const auto subset =
      detail::make_spectral_model(row, make_eigen_strategy(EigenBackend::LeastStable));
  const auto dense =
      detail::make_spectral_model(row, make_eigen_strategy(EigenBackend::DensePhysical));
  std::vector<double> grid = make_k_grid(0.3, 1.6, 12);
  std::reverse(grid.begin(), grid.end());  // the search's order: k_max first
  for (double k : grid) {
    const AeroTable& table = aero.table(k);
    const detail::ModeSet got = subset->solve(0, k, table);
    detail::ModeSet all = dense->solve(0, k, table);
    std::vector<double> mu_dense;
    for (const ComplexFrequency& f : all.frequency) mu_dense.push_back(f.mu_bar);
    std::sort(mu_dense.rbegin(), mu_dense.rend());
    ASSERT_EQ(got.size(), 10);
    std::vector<double> mu_got;
    for (const ComplexFrequency& f : got.frequency) mu_got.push_back(f.mu_bar);
    std::sort(mu_got.rbegin(), mu_got.rend());
    for (int i = 0; i < 10; ++i) {
      EXPECT_NEAR(mu_got[i], mu_dense[i], 1e-10) << "k = " << k << ", rank " << i + 1;
      double nearest = 1e300;
      for (cd g : all.gamma) nearest = std::min(nearest, std::abs(g - got.gamma[i]));
      EXPECT_LE(nearest, 1e-10 * std::abs(got.gamma[i])) << "k = " << k;
    }
  }
  // The continuation ran (and every continued solve counts as uncertified).
  EXPECT_GT(subset->continued_solves(), 0);
  EXPECT_GE(subset->uncertified_solves(), subset->continued_solves());
}

// The frequency floor of the critical stop (fast/least_stable_bound.hpp) against the dense
// spectrum: at every k of a grid, no eigenvalue of the row has nu_bar below it, and it is
// tight enough to stop a search (within 5 % of the lowest nu_bar, 40 % at k = 0.05 where the
// aerodynamics couple the waves' bending and torsion modes: kappa(V_r) ~ 12). Coupled and
// torsion-only random rows; a row with mistuned elastic axes has no floor (-inf).
TEST(LeastStableFast, FrequencyFloorBoundsEveryDenseEigenvalue) {
  for (DofModel dof : {DofModel::Coupled, DofModel::TorsionOnly}) {
    const int n = 24;
    const BladeRow row = flutter_test::make_row(n, flutter_test::Pattern::Random, dof, 0.002);
    AeroCache aero(test::rotor12::geometry(), n, 0.0);
    const auto dense =
        detail::make_spectral_model(row, make_eigen_strategy(EigenBackend::DensePhysical));
    for (double k : make_k_grid(0.05, 3.0, 6)) {
      const AeroTable& table = aero.table(k);
      const double floor = detail::least_stable_nu_bar_floor(row, table);
      double lowest = 1e300;
      for (const ComplexFrequency& f : dense->solve(0, k, table).frequency) {
        lowest = std::min(lowest, f.nu_bar);
      }
      EXPECT_LE(floor, lowest) << "k = " << k;
      EXPECT_GE(floor, (k < 0.1 ? 0.6 : 0.95) * lowest) << "k = " << k;
    }
  }
  const BladeRow axes =
      flutter_test::make_row(12, flutter_test::Pattern::AlternatingAxis, DofModel::Coupled, 0.0);
  AeroCache aero(test::rotor12::geometry(), 12, 0.0);
  EXPECT_EQ(detail::least_stable_nu_bar_floor(axes, aero.table(0.5)),
            -std::numeric_limits<double>::infinity());
}

TEST(LeastStableFast, BadOptions) {
  LeastStableOptions o;
  o.count = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o.count = 5;
  o.search = 3;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  const BladeRow row = fasttest::make_row(4, DofModel::TorsionOnly, Kind::Random, true);
  LeastStableOptions big;
  big.count = 5;
  EXPECT_THROW(least_stable_eigen(row, fasttest::decaying_table(4, 1), big), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
