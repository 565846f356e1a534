// Swap evaluations of the least-stable objective (arrangement/eigen_swap.hpp) against fresh
// dense re-solves of the swapped rows (statistics/row_spectrum.hpp's zgeev path, and the
// E-matrix path's Eigen::ComplexEigenSolver for one row): many swaps, coupled and torsion-only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "arrangement_rows.hpp"
#include "bladerow/arrangement/eigen_swap.hpp"
#include "bladerow/solvers/eigen_solve.hpp"

namespace bladerow {
namespace {

using arrangement_test::kFlutterK;
using arrangement_test::swapped;

int argmax_mu(const Eigen::VectorXcd& gamma) {
  int best = 0;
  for (int j = 1; j < gamma.size(); ++j) {
    if (frequency_from_gamma(gamma(j)).mu_bar > frequency_from_gamma(gamma(best)).mu_bar) best = j;
  }
  return best;
}

int nearest(const Eigen::VectorXcd& gamma, std::complex<double> z) {
  int best = 0;
  for (int j = 1; j < gamma.size(); ++j) {
    if (std::abs(gamma(j) - z) < std::abs(gamma(best) - z)) best = j;
  }
  return best;
}

// `swaps` swaps, half of them moving the blade of lowest omega_alpha (where the least stable
// mode of a torsionally mistuned row tends to sit): each evaluated by AllRoots (certified,
// equal to the dense re-solve to 1e-8) and by Candidates (a lower bound, equal on most). Returns
// how often the least stable mode of the swapped row is another mode than the current one.
int check_swaps(const BladeRow& row, double k, int swaps, std::uint64_t seed) {
  Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
  const AeroTable& table = p.aero.table(row.size(), 0.0, k);
  const PhysicalAero aero = physical_aero(row, table, k);
  const EigenSwapState state(row, table, aero);
  EXPECT_NEAR(state.max_mu_bar(), dense_max_mu_bar(row, table, aero), 1e-12);
  int weakest = 0;
  for (int s = 1; s < row.size(); ++s) {
    if (row.blades[s].omega_alpha < row.blades[weakest].omega_alpha) weakest = s;
  }
  const int top = argmax_mu(state.eigenvalues());
  EigenSwapOptions candidates;
  EigenSwapOptions all;
  all.all_roots = true;
  int changed = 0;
  int missed = 0;
  const std::uint64_t key = sample_seed(seed, 0);
  for (int i = 0; i < swaps; ++i) {
    const int n = row.size();
    int a = static_cast<int>(counter_uniform({key, static_cast<std::uint64_t>(i), 0, 0}) * n) % n;
    int b = static_cast<int>(counter_uniform({key, static_cast<std::uint64_t>(i), 1, 0}) * n) % n;
    if (i % 2 == 0) a = weakest;
    if (a == b) b = (a + 1 + i) % n;
    const double reference = dense_max_mu_bar(swapped(row, a, b), table, aero);
    const EigenSwapResult c = state.evaluate_swap(a, b, candidates);
    EXPECT_TRUE(c.converged) << "swap " << a << " <-> " << b;
    EXPECT_FALSE(c.certified);
    // Candidates: exact eigenvalues, so never above the dense maximum; equal unless the new
    // least stable mode was not among the candidates.
    EXPECT_LE(c.mu_bar, reference + 1e-10) << "candidates, swap " << a << " <-> " << b;
    if (std::abs(c.mu_bar - reference) > 1e-8) ++missed;
    const EigenSwapResult r = state.evaluate_swap(a, b, all);
    EXPECT_TRUE(r.certified) << "swap " << a << " <-> " << b << " trace " << r.trace_error;
    EXPECT_NEAR(r.mu_bar, reference, 1e-8) << "all roots, swap " << a << " <-> " << b;
    if (nearest(state.eigenvalues(), r.gamma) != top) ++changed;
  }
  EXPECT_LE(missed, swaps / 8) << "Candidates missed the least stable mode too often";
  return changed;
}

TEST(EigenSwap, CoupledRotor12With56MeasuredBladesEqualsDenseResolve) {
  const BladeRow row = arrangement_test::measured_row(56, DofModel::Coupled, 0.01, 0.0, 11);
  const int changed = check_swaps(row, kFlutterK, 16, 5);
  EXPECT_GT(changed, 0) << "no swap moved the least stable mode to another one";
}

TEST(EigenSwap, CoupledWithMassScatterAndDampingEqualsDenseResolve) {
  const BladeRow row = arrangement_test::measured_row(24, DofModel::Coupled, 0.02, 0.01, 12, 0.002);
  check_swaps(row, 0.4, 12, 6);
}

TEST(EigenSwap, TorsionOnly97BladesEqualsDenseResolve) {
  const BladeRow row = arrangement_test::measured_row(97, DofModel::TorsionOnly, 0.01, 0.0, 13);
  const int changed = check_swaps(row, kFlutterK, 12, 7);
  EXPECT_GT(changed, 0);
}

// The state's decomposition against the independent E-matrix solver (Eigen's
// ComplexEigenSolver on eq. (10)-(11) literally).
TEST(EigenSwap, StateMatchesTheEMatrixPath) {
  const BladeRow row = arrangement_test::measured_row(12, DofModel::Coupled, 0.01, 0.01, 14);
  Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
  const AeroTable& table = p.aero.table(12, 0.0, kFlutterK);
  const EigenSwapState state(row, table, physical_aero(row, table, kFlutterK));
  const EigenResult e = eigen_e_matrix(row, table);
  EXPECT_NEAR(state.max_mu_bar(), e.least_stable().frequency.mu_bar, 1e-10);
  const BladeRow sw = swapped(row, 2, 9);
  EigenSwapOptions all;
  all.all_roots = true;
  EXPECT_NEAR(state.evaluate_swap(2, 9, all).mu_bar,
              eigen_e_matrix(sw, table).least_stable().frequency.mu_bar, 1e-9);
}

// Two slots holding equal blades: no DOF of the swap is active (dM = dK = 0), the swapped row
// is the current one, and both modes must return its dense value (certified for AllRoots).
TEST(EigenSwap, SwapOfEqualBladesIsTheDenseValueOfTheRow) {
  BladeRow row = arrangement_test::measured_row(16, DofModel::Coupled, 0.01, 0.01, 16);
  row.blades[9] = row.blades[3];
  Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
  const AeroTable& table = p.aero.table(16, 0.0, kFlutterK);
  const PhysicalAero aero = physical_aero(row, table, kFlutterK);
  const EigenSwapState state(row, table, aero);
  const double reference = dense_max_mu_bar(swapped(row, 3, 9), table, aero);
  EigenSwapOptions all;
  all.all_roots = true;
  for (const EigenSwapOptions& o : {EigenSwapOptions{}, all}) {
    const EigenSwapResult r = state.evaluate_swap(3, 9, o);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.certified, o.all_roots);
    EXPECT_NEAR(r.mu_bar, reference, 1e-10);
    EXPECT_NEAR(frequency_from_gamma(r.gamma).mu_bar, reference, 1e-10);
  }
  // A swap of the copy with a third blade moves it (all four DOFs active: mu differs too).
  EXPECT_NEAR(state.evaluate_swap(3, 5, all).mu_bar,
              dense_max_mu_bar(swapped(row, 3, 5), table, aero), 1e-8);
}

TEST(EigenSwap, RejectsBadSlotsAndMismatchedAero) {
  const BladeRow row = arrangement_test::measured_row(8, DofModel::Coupled, 0.01, 0.0, 15);
  Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
  const AeroTable& table = p.aero.table(8, 0.0, kFlutterK);
  const EigenSwapState state(row, table, physical_aero(row, table, kFlutterK));
  EXPECT_THROW(state.evaluate_swap(0, 8, {}), std::invalid_argument);
  EXPECT_THROW(state.evaluate_swap(3, 3, {}), std::invalid_argument);
  const BladeRow other = arrangement_test::measured_row(8, DofModel::TorsionOnly, 0.01, 0.0, 15);
  EXPECT_THROW(EigenSwapState(other, table, physical_aero(row, table, kFlutterK)),
               std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
