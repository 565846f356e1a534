// The circulant-plus-coarse-waves preconditioner (circulant_preconditioner.hpp) against the
// dense impedance Z(sigma) = RowImpedance::to_dense: exact (P = Z^{-1}) when every wave is
// coarse or the row is tuned (mistuned elastic axes included), a convergent GMRES
// preconditioner otherwise, and the least stable eigenvalues with it forced equal to the
// dense E-matrix solve's.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/fast/circulant_preconditioner.hpp"
#include "bladerow/fast/least_stable_eigen.hpp"
#include "bladerow/fast/mistuned_eigen_operator.hpp"
#include "bladerow/operators/singular_system_error.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/physical_system.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "fast/reduced_preconditioner.hpp"
#include "fast_cases.hpp"
#include "support/rotor12.hpp"

namespace bladerow {
namespace {

using fasttest::Case;
using fasttest::cd;
using fasttest::Kind;

bool row_has_common_axis(const BladeRow& row) {
  for (const auto& b : row.blades) {
    if (b.a != row.blades.front().a) return false;
  }
  return true;
}

// A shift between the row's eigenvalues: well inside the spectrum's range, off the real axis.
cd inner_shift(const RowImpedance& model) {
  return cd(1.05, 0.03) * model.blade(0).mass(0, 0) / model.blade(0).stiffness(0);
}

class CirculantExact : public ::testing::TestWithParam<Case> {};

TEST_P(CirculantExact, EveryWaveCoarseIsTheExactInverse) {
  const Case c = GetParam();
  const BladeRow row = fasttest::make_row(c.n, c.dof, c.kind, c.damped);
  const AeroTable table = fasttest::decaying_table(c.n, 300 + c.n);
  const RowImpedance model(row, table);
  const cd sigma = inner_shift(model);
  const CirculantPreconditioner p(model, sigma, c.n);
  EXPECT_EQ(static_cast<int>(p.coarse_set().size()), c.n);
  const Eigen::VectorXcd b = fasttest::random_vector(model.size(), 11);
  Eigen::VectorXcd x(model.size());
  p.apply(b, x);
  const Eigen::VectorXcd ref = model.to_dense(sigma).fullPivLu().solve(b);
  EXPECT_LE((x - ref).norm(), 1e-10 * ref.norm()) << c.name();
}

TEST_P(CirculantExact, TunedRowWithoutCoarseWavesIsTheExactInverse) {
  const Case c = GetParam();
  const BladeRow row = fasttest::make_row(c.n, c.dof, Kind::Tuned, c.damped);
  const AeroTable table = fasttest::decaying_table(c.n, 400 + c.n);
  const RowImpedance model(row, table);
  const cd sigma = inner_shift(model);
  const CirculantPreconditioner p(model, sigma, 0);
  const Eigen::VectorXcd b = fasttest::random_vector(model.size(), 12);
  Eigen::VectorXcd x(model.size());
  p.apply(b, x);
  const Eigen::VectorXcd ref = model.to_dense(sigma).fullPivLu().solve(b);
  EXPECT_LE((x - ref).norm(), 1e-10 * ref.norm()) << c.name();
}

// Axes: every field and the elastic axis mistuned (the L C R coupling terms of E_S).
INSTANTIATE_TEST_SUITE_P(Rows, CirculantExact,
                         ::testing::ValuesIn(fasttest::case_matrix({Kind::Axes, Kind::Random,
                                                                    Kind::Alternating, Kind::Rogue,
                                                                    Kind::AllFields})),
                         fasttest::CaseName());

TEST(CirculantPreconditioner, CoarseSetHoldsTheNearestSingularWaves) {
  const int n = 40;
  const BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::Random, true);
  const AeroTable table = fasttest::decaying_table(n, 5);
  const RowImpedance model(row, table);
  const cd sigma = inner_shift(model);
  const int k = 7;
  const CirculantPreconditioner p(model, sigma, k);
  ASSERT_EQ(static_cast<int>(p.coarse_set().size()), k);
  // sigma_min(T_r) by an SVD, T_r = mean M + A_r - sigma mean K.
  Eigen::MatrixXcd m_bar = Eigen::MatrixXcd::Zero(2, 2), k_bar = m_bar;
  for (int s = 0; s < n; ++s) {
    m_bar += model.blade(s).mass / double(n);
    k_bar += Eigen::MatrixXcd(model.blade(s).stiffness.asDiagonal()) / double(n);
  }
  std::vector<double> smin(n);
  for (int r = 0; r < n; ++r) {
    const Eigen::MatrixXcd t = m_bar + model.aero().symbol_block(r) - sigma * k_bar;
    smin[r] = Eigen::JacobiSVD<Eigen::MatrixXcd>(t).singularValues()(1);
  }
  double worst_in = 0.0;
  for (int i = 0; i < k; ++i) {
    const int r = p.coarse_set()[i];
    if (i > 0) {
      EXPECT_LE(smin[p.coarse_set()[i - 1]], smin[r] * (1 + 1e-12));
    }
    worst_in = std::max(worst_in, smin[r]);
  }
  for (int r = 0; r < n; ++r) {
    if (std::find(p.coarse_set().begin(), p.coarse_set().end(), r) != p.coarse_set().end()) {
      continue;
    }
    EXPECT_GE(smin[r], worst_in * (1 - 1e-12)) << "r = " << r;
  }
}

TEST(CirculantPreconditioner, PreconditionedShiftSolveMatchesDensePhysical) {
  for (const auto& [dof, kind] :
       {std::pair{DofModel::Coupled, Kind::Random}, std::pair{DofModel::TorsionOnly, Kind::Random},
        std::pair{DofModel::Coupled, Kind::Axes}}) {
    const int n = 24;
    const BladeRow row = fasttest::make_row(n, dof, kind, true);
    const AeroTable table = fasttest::decaying_table(n, 9);
    const PhysicalSystem phys = assemble_physical(row, table);
    const MistunedEigenOperator op(std::make_shared<const KrylovSolver>(row, table));
    const cd sigma = inner_shift(op.solver().model());
    const MistunedShiftSolver solver = op.shift_solver(sigma, ShiftPreconditioner::Circulant, 3);
    EXPECT_EQ(solver.preconditioner(), ShiftPreconditioner::Circulant);
    const Eigen::VectorXcd b = fasttest::random_vector(op.rows(), 13);
    const Eigen::VectorXcd z = solver.solve(b);
    Eigen::MatrixXcd shifted = phys.H;
    shifted.diagonal().array() -= sigma;
    EXPECT_LE((shifted * z - b).norm(), 1e-11 * b.norm());
    EXPECT_GT(solver.gmres_iterations(), 1);  // an approximation, not the exact inverse
  }
}

TEST(CirculantPreconditioner, AutoKeepsOneAndSolvesWithIt) {
  const int n = 16;
  const BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::Random, true);
  const AeroTable table = fasttest::decaying_table(n, 10);
  const PhysicalSystem phys = assemble_physical(row, table);
  const MistunedEigenOperator op(std::make_shared<const KrylovSolver>(row, table));
  const cd sigma = inner_shift(op.solver().model());
  const MistunedShiftSolver solver = op.shift_solver(sigma, ShiftPreconditioner::Auto);
  EXPECT_EQ(solver.preconditioner(), ShiftPreconditioner::Auto);  // undecided before a solve
  Eigen::MatrixXcd b(op.rows(), 3);
  for (int j = 0; j < 3; ++j) b.col(j) = fasttest::random_vector(op.rows(), 20 + j);
  const Eigen::MatrixXcd z = solver.solve(b);
  EXPECT_NE(solver.preconditioner(), ShiftPreconditioner::Auto);
  Eigen::MatrixXcd shifted = phys.H;
  shifted.diagonal().array() -= sigma;
  EXPECT_LE((shifted * z - b).norm(), 1e-11 * b.norm());
  EXPECT_EQ(solver.operator_solves(), 3);
}

// The fall-back of an Auto solver: a zero first column makes the circulant trial win with no
// iterations; the second column needs more than the two GMRES iterations allowed with one
// coarse wave, and the truncated preconditioner (here exact: 2q + 1 >= N) solves it in one,
// so the solver switches and keeps it.
TEST(CirculantPreconditioner, AutoSwitchesWhenTheKeptOneFails) {
  const int n = 12;
  const BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::Random, true);
  const AeroTable table = fasttest::decaying_table(n, 14);
  KrylovOptions o;
  o.neighbours = n / 2;
  o.gmres.max_iterations = 2;
  o.gmres.tolerance = 1e-12;
  const MistunedEigenOperator op(std::make_shared<const KrylovSolver>(row, table, o));
  const cd sigma = inner_shift(op.solver().model());
  const MistunedShiftSolver solver = op.shift_solver(sigma, ShiftPreconditioner::Auto, 1);
  Eigen::MatrixXcd b = Eigen::MatrixXcd::Zero(op.rows(), 2);
  b.col(1) = fasttest::random_vector(op.rows(), 15);
  const Eigen::MatrixXcd z = solver.solve(b.leftCols(1));
  EXPECT_EQ(solver.preconditioner(), ShiftPreconditioner::Circulant);
  EXPECT_EQ(z.norm(), 0.0);
  const Eigen::MatrixXcd y = solver.solve(b.rightCols(1));
  EXPECT_EQ(solver.preconditioner(), ShiftPreconditioner::Truncated);
  EXPECT_EQ(solver.switches(), 1);
  const PhysicalSystem phys = assemble_physical(row, table);
  Eigen::MatrixXcd shifted = phys.H;
  shifted.diagonal().array() -= sigma;
  EXPECT_LE((shifted * y - b.rightCols(1)).norm(), 1e-11 * b.col(1).norm());
}

class CirculantLeastStable : public ::testing::TestWithParam<Case> {};

// The circulant preconditioner forced against (a) the truncated one forced: the same shifts,
// so the same eigenvalues to the inner tolerance, for every kind; (b) the dense E-matrix
// solve's least stable list on rows with one elastic axis (with mistuned axes the shift
// search has no Bauer-Fike bound and may miss a less stable eigenvalue outside its discs,
// whatever the preconditioner: least_stable_eigen.hpp).
TEST_P(CirculantLeastStable, ForcedCirculantMatchesTruncatedAndTheDenseLeastStableModes) {
  const Case c = GetParam();
  const BladeRow row = fasttest::make_row(c.n, c.dof, c.kind, c.damped);
  const AeroTable table = fasttest::decaying_table(c.n, 500 + c.n, 0.0);
  LeastStableOptions options;
  options.preconditioner = ShiftPreconditioner::Circulant;
  options.coarse_waves = 4;
  const int n = c.n * dofs_per_blade(c.dof);
  options.count = std::min(10, std::max(1, n / 3));
  LeastStableSummary summary, truncated_summary;
  const EigenResult fast = least_stable_eigen(row, table, options, &summary);
  LeastStableOptions truncated_options = options;
  truncated_options.preconditioner = ShiftPreconditioner::Truncated;
  const EigenResult truncated =
      least_stable_eigen(row, table, truncated_options, &truncated_summary);
  const EigenResult dense = eigen_e_matrix(row, table);
  ASSERT_EQ(static_cast<int>(fast.modes.size()), options.count) << summary.BriefReport();
  ASSERT_EQ(truncated.modes.size(), fast.modes.size()) << truncated_summary.BriefReport();
  if (summary.method == LeastStableMethod::ShiftInvertArnoldi) {
    EXPECT_EQ(summary.circulant_shifts, summary.shifts) << summary.BriefReport();
    EXPECT_EQ(truncated_summary.circulant_shifts, 0) << truncated_summary.BriefReport();
  }
  const double scale = fasttest::max_abs(fasttest::eigenvalues(dense));
  double worst_value = 0.0, worst_pair = 0.0, worst_mu = 0.0;
  for (int i = 0; i < options.count; ++i) {
    double nearest = 1e300;
    for (const auto& m : dense.modes)
      nearest = std::min(nearest, std::abs(m.gamma - fast.modes[i].gamma));
    worst_value = std::max(worst_value, nearest / scale);
    worst_pair = std::max(worst_pair, std::abs(fast.modes[i].gamma - truncated.modes[i].gamma));
    worst_mu = std::max(worst_mu,
                        std::abs(fast.modes[i].frequency.mu_bar - dense.modes[i].frequency.mu_bar));
  }
  EXPECT_LE(worst_value, 1e-10) << summary.BriefReport();  // each one a dense eigenvalue
  EXPECT_LE(worst_pair / scale, 1e-10) << summary.BriefReport();
  if (row_has_common_axis(row)) {
    EXPECT_LE(worst_mu, 1e-10) << summary.BriefReport();
  }
}

INSTANTIATE_TEST_SUITE_P(Rows, CirculantLeastStable,
                         ::testing::ValuesIn(fasttest::case_matrix({Kind::Axes, Kind::Random,
                                                                    Kind::Rogue})),
                         fasttest::CaseName());

// The physics the preconditioner is for: a Rotor-12-like row (Whitehead's cascade theory at
// k = 1.2, zeta = 0.002) with every blade mistuned by 1 % on omega_alpha. Its least stable modes
// are nearly tuned bending waves; Auto must take the circulant preconditioner at the bending
// shift and return the dense solve's 10 least stable eigenvalues.
TEST(CirculantPreconditioner, AutoTakesItOnTheBendingBranchOfARotor12LikeRow) {
  const int n = 96;
  MistuningSpec spec;
  spec.kind = MistuningKind::RandomNormal;
  spec.field = BladeField::OmegaAlpha;
  spec.level = 0.01;
  spec.seed = 2024;
  const BladeRow row = apply_mistuning(
      make_tuned_row(n, test::rotor12::blade(0.0, test::rotor12::kOmegaHRatio, 0.002),
                     DofModel::Coupled),
      spec);
  AeroTable table;
  table.elastic_axis = 0.0;
  table.per_r = cascade_coefficients_all(test::rotor12::geometry(), 1.2, n, 0.0);
  LeastStableOptions options;
  options.max_shifts = 1;
  LeastStableSummary summary;
  const EigenResult fast = least_stable_eigen(row, table, options, &summary);
  EXPECT_EQ(summary.circulant_shifts, 1) << summary.BriefReport();
  const EigenResult dense = eigen_e_matrix(row, table);
  ASSERT_EQ(fast.modes.size(), 10u) << summary.BriefReport();
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(fast.modes[i].frequency.mu_bar, dense.modes[i].frequency.mu_bar, 1e-12) << i;
    EXPECT_NEAR(fast.modes[i].frequency.nu_bar, dense.modes[i].frequency.nu_bar, 1e-10) << i;
  }
}

TEST(CirculantPreconditioner, BadInput) {
  const int n = 6;
  const AeroTable table = fasttest::decaying_table(n, 3);
  const RowImpedance model(fasttest::make_row(n, DofModel::Coupled, Kind::Random, true), table);
  EXPECT_THROW(CirculantPreconditioner(model, 1.0, -1), std::invalid_argument);
  EXPECT_THROW(CirculantPreconditioner(model, cd(std::nan(""), 0.0), 2), std::invalid_argument);
  const CirculantPreconditioner p(model, 1.0, 2);
  Eigen::VectorXcd short_v(5), out(5);
  EXPECT_THROW(p.apply(short_v, out), std::invalid_argument);
  LeastStableOptions o;
  o.coarse_waves = -1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(CirculantPreconditioner, SingularAtAnUndampedTunedEigenvalue) {
  const int n = 8;
  const BladeRow row = fasttest::make_row(n, DofModel::TorsionOnly, Kind::Tuned, false);
  const AeroTable table = fasttest::decaying_table(n, 4);
  const RowImpedance model(row, table);
  // gamma of wave 3 (d = 1): M + A_3 = gamma K, so T_3(gamma) = 0.
  const cd gamma = (model.blade(0).mass(0, 0) + model.aero().symbol_block(3)(0, 0)) /
                   model.blade(0).stiffness(0);
  EXPECT_THROW(CirculantPreconditioner(model, gamma, 0), SingularSystemError);
  EXPECT_THROW(CirculantPreconditioner(model, gamma, 2), SingularSystemError);
  EXPECT_NO_THROW(CirculantPreconditioner(model, gamma + cd(0.0, 1e-3 * std::abs(gamma)), 2));
}

// ---- The reduced preconditioner (fast/reduced_preconditioner.hpp) ---------------------------

// Coupled rows mistuned in one frequency only: omega_alpha (the tuned DOF is h) or omega_h.
BladeRow one_dof_mistuned_row(int n, Kind kind, bool damped, BladeField field) {
  if (field == BladeField::OmegaAlpha)
    return fasttest::make_row(n, DofModel::Coupled, kind, damped);
  MistuningSpec spec;
  spec.kind = kind == Kind::Random ? MistuningKind::RandomNormal : MistuningKind::Alternating;
  spec.field = field;
  spec.level = 0.02;
  spec.seed = 3;
  return apply_mistuning(make_tuned_row(n, fasttest::light_blade(damped), DofModel::Coupled), spec);
}

// With every neighbour kept (2q + 1 >= N) the reduced matrix is the exact Schur complement,
// so P = Z(sigma)^{-1}: against the dense LU of Z (RowImpedance::to_dense), rows mistuned in
// omega_alpha (tuned DOF h) and in omega_h (tuned DOF alpha), damped and undamped.
TEST(ReducedPreconditioner, EveryNeighbourKeptIsTheExactInverse) {
  for (int n : {2, 3, 5, 8, 16}) {
    for (const auto& [kind, field] : {std::pair{Kind::Random, BladeField::OmegaAlpha},
                                      std::pair{Kind::Rogue, BladeField::OmegaAlpha},
                                      std::pair{Kind::Alternating, BladeField::OmegaH}}) {
      const BladeRow row = one_dof_mistuned_row(n, kind, n % 2 == 0, field);
      const AeroTable table = fasttest::decaying_table(n, 600 + n);
      const RowImpedance model(row, table);
      ASSERT_TRUE(detail::ReducedPreconditioner::applicable(model)) << n;
      const cd sigma = inner_shift(model);
      const detail::ReducedPreconditioner p(model, sigma, n);
      const int tuned = field == BladeField::OmegaAlpha ? 0 : 1;
      EXPECT_EQ(p.tuned_dofs(), std::vector<int>{tuned});
      EXPECT_EQ(p.mistuned_dofs(), std::vector<int>{1 - tuned});
      const Eigen::VectorXcd b = fasttest::random_vector(model.size(), 17);
      Eigen::VectorXcd x(model.size());
      p.apply(b, x);
      const Eigen::VectorXcd ref = model.to_dense(sigma).fullPivLu().solve(b);
      EXPECT_LE((x - ref).norm(), 1e-10 * ref.norm()) << "N = " << n;
    }
  }
}

// Where it does not apply: a tuned row, every DOF mistuned, one DOF per blade, mistuned axes.
TEST(ReducedPreconditioner, AppliesOnlyToOneMistunedDofOfTwo) {
  const int n = 8;
  const AeroTable table = fasttest::decaying_table(n, 4);
  EXPECT_FALSE(detail::ReducedPreconditioner::applicable(
      RowImpedance(fasttest::make_row(n, DofModel::Coupled, Kind::Tuned, true), table)));
  EXPECT_FALSE(detail::ReducedPreconditioner::applicable(
      RowImpedance(fasttest::make_row(n, DofModel::Coupled, Kind::AllFields, true), table)));
  EXPECT_FALSE(detail::ReducedPreconditioner::applicable(
      RowImpedance(fasttest::make_row(n, DofModel::TorsionOnly, Kind::Random, true), table)));
  EXPECT_FALSE(detail::ReducedPreconditioner::applicable(
      RowImpedance(fasttest::make_row(n, DofModel::Coupled, Kind::Axes, true), table)));
  const RowImpedance tuned(fasttest::make_row(n, DofModel::Coupled, Kind::Tuned, true), table);
  EXPECT_THROW(detail::ReducedPreconditioner(tuned, cd(1.0, 0.1), 2), std::invalid_argument);
}

// The torsion branch of the flutter search's row (Rotor 12 coupled, zeta = 0, sigma = 0.005
// on omega_alpha, Whitehead at k = 1, N = 64): Auto takes the circulant preconditioner at the
// bending shift and the reduced one at the torsion shift (where the circulant trial fails),
// and the 10 least stable eigenvalues (bending here) equal the dense E-matrix solve's; the
// reduced one forced solves a torsion shift system to the GMRES tolerance against the dense
// H - sigma I.
TEST(ReducedPreconditioner, AutoTakesItOnTheTorsionBranchOfTheSearchRow) {
  const int n = 64;
  const BladeRow row =
      apply_deviations(make_tuned_row(n, test::rotor12::blade(), DofModel::Coupled),
                       BladeField::OmegaAlpha, random_normal_deviations(n, 0.005, 7));
  AeroTable table;
  table.elastic_axis = 0.0;
  table.per_r = cascade_coefficients_all(test::rotor12::geometry(), 1.0, n, 0.0);
  LeastStableSummary summary;
  const EigenResult fast = least_stable_eigen(row, table, {}, &summary);
  EXPECT_EQ(summary.shifts, 2) << summary.BriefReport();
  EXPECT_EQ(summary.circulant_shifts, 1) << summary.BriefReport();  // the bending one
  EXPECT_EQ(summary.reduced_shifts, 1) << summary.BriefReport();    // the torsion one
  const EigenResult dense = eigen_e_matrix(row, table);
  ASSERT_EQ(fast.modes.size(), 10u) << summary.BriefReport();
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(fast.modes[i].frequency.mu_bar, dense.modes[i].frequency.mu_bar, 1e-12) << i;
    EXPECT_NEAR(fast.modes[i].frequency.nu_bar, dense.modes[i].frequency.nu_bar, 1e-10) << i;
  }

  const MistunedEigenOperator op(
      std::make_shared<const KrylovSolver>(row, table, eigen_krylov_defaults()));
  const cd torsion(1.0, 1e-3);  // near the torsion branch (gamma ~ 1; bending ~ 7.8)
  const MistunedShiftSolver solver = op.shift_solver(torsion, ShiftPreconditioner::Reduced);
  EXPECT_EQ(solver.preconditioner(), ShiftPreconditioner::Reduced);
  const Eigen::VectorXcd b = fasttest::random_vector(op.rows(), 19);
  const Eigen::VectorXcd z = solver.solve(b);
  Eigen::MatrixXcd shifted = assemble_physical(row, table).H;
  shifted.diagonal().array() -= torsion;
  EXPECT_LE((shifted * z - b).norm(), 1e-11 * b.norm());
  EXPECT_GT(solver.gmres_iterations(), 1);  // an approximation, not the exact inverse
  EXPECT_EQ(solver.switches(), 0);
}

}  // namespace
}  // namespace bladerow
