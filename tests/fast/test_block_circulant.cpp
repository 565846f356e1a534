// BlockCirculant (FFT) against the dense block-circulant of operators/ and a direct DFT.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <tuple>

#include "bladerow/fast/block_circulant.hpp"
#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/operators/block_circulant_dense.hpp"
#include "bladerow/operators/linear_operator.hpp"
#include "bladerow/operators/singular_system_error.hpp"
#include "bladerow/solvers/physical_system.hpp"
#include "fast_models.hpp"

namespace bladerow {
namespace {

using fasttest::cd;

static_assert(is_linear_operator_v<BlockCirculant>, "BlockCirculant models LinearOperator");

std::vector<Eigen::MatrixXcd> random_symbol(int n, int d, std::uint64_t seed) {
  fasttest::Uniform u(seed);
  std::vector<Eigen::MatrixXcd> s;
  for (int r = 0; r < n; ++r) {
    Eigen::MatrixXcd b(d, d);
    for (int i = 0; i < d; ++i) {
      for (int j = 0; j < d; ++j) b(i, j) = u.complex(1.0);
    }
    b.diagonal().array() += 3.0;  // comfortably invertible
    s.push_back(b);
  }
  return s;
}

class BlockCirculantSizes : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(BlockCirculantSizes, ApplySolveColumnsMatchDense) {
  const auto [n, d] = GetParam();
  const std::vector<Eigen::MatrixXcd> symbol = random_symbol(n, d, 11 + n);
  const BlockCirculant c(symbol);
  const Eigen::MatrixXcd dense = dense_block_circulant(symbol);
  ASSERT_EQ(c.rows(), n * d);
  EXPECT_LE((c.to_dense() - dense).norm(), 1e-13 * dense.norm());

  const Eigen::VectorXcd x = fasttest::random_vector(n * d, 5);
  EXPECT_LE((c.apply(x) - dense * x).norm(), 1e-13 * (dense * x).norm());

  const cd sigma(0.3, -0.2);
  Eigen::MatrixXcd shifted = dense;
  shifted.diagonal().array() -= sigma;
  const Eigen::VectorXcd y = c.shift_solver(sigma).solve(x);
  EXPECT_LE((shifted * y - x).norm(), 1e-13 * x.norm());
  EXPECT_LE((c.shifted(sigma).apply(x) - shifted * x).norm(), 1e-13 * x.norm() * dense.norm());
  const Eigen::VectorXcd z = c.inverse().apply(x);
  EXPECT_LE((dense * z - x).norm(), 1e-13 * x.norm());

  const std::vector<Eigen::MatrixXcd> cols = c.columns();
  const std::vector<Eigen::MatrixXcd> ref = block_circulant_columns(symbol);
  for (int m = 0; m < n; ++m) EXPECT_LE((cols[m] - ref[m]).norm(), 1e-13) << "m = " << m;
}

INSTANTIATE_TEST_SUITE_P(Sizes, BlockCirculantSizes,
                         ::testing::Combine(::testing::Values(1, 2, 3, 4, 5, 7, 8, 16, 56, 64, 97),
                                            ::testing::Values(1, 2, 3)),
                         [](const auto& info) {
                           return "N" + std::to_string(std::get<0>(info.param)) + "_d" +
                                  std::to_string(std::get<1>(info.param));
                         });

TEST(BlockCirculant, SingularShiftIsReported) {
  std::vector<Eigen::MatrixXcd> symbol(4, Eigen::MatrixXcd::Identity(2, 2));
  symbol[2](1, 1) = 0.5;
  const BlockCirculant c(symbol);
  EXPECT_THROW(c.shift_solver(0.5), SingularSystemError);
  EXPECT_NO_THROW(c.shift_solver(0.7));
}

TEST(BlockCirculant, BadSymbolIsRejected) {
  EXPECT_THROW(BlockCirculant(std::vector<Eigen::MatrixXcd>{}), std::invalid_argument);
  std::vector<Eigen::MatrixXcd> bad(3, Eigen::MatrixXcd::Identity(2, 2));
  bad[1] = Eigen::MatrixXcd::Identity(3, 3);
  EXPECT_THROW(BlockCirculant{bad}, std::invalid_argument);
  const BlockCirculant c(std::vector<Eigen::MatrixXcd>(3, Eigen::MatrixXcd::Identity(2, 2)));
  EXPECT_THROW(c.apply(Eigen::VectorXcd::Zero(5)), std::invalid_argument);
  EXPECT_EQ(FftPlanningFromString(ToString(FftPlanning::Measure)), FftPlanning::Measure);
  EXPECT_THROW(FftPlanningFromString("fast"), std::invalid_argument);
}

TEST(BlockCirculant, MeasuredPlansGiveTheSameProduct) {
  const std::vector<Eigen::MatrixXcd> symbol = random_symbol(64, 2, 3);
  const Eigen::VectorXcd x = fasttest::random_vector(128, 9);
  const Eigen::VectorXcd a = BlockCirculant(symbol, FftPlanning::Estimate).apply(x);
  const Eigen::VectorXcd b = BlockCirculant(symbol, FftPlanning::Measure).apply(x);
  EXPECT_LE((a - b).norm(), 1e-13 * a.norm());
}

// RowImpedance: Z(gamma) = K (H - gamma I) with H, G from the dense physical assembly.
class ImpedanceMatchesPhysical
    : public ::testing::TestWithParam<std::tuple<int, DofModel, fasttest::Kind>> {};

TEST_P(ImpedanceMatchesPhysical, ApplyAndWake) {
  const auto [n, dof, kind] = GetParam();
  const BladeRow row = fasttest::make_row(n, dof, kind, true);
  const AeroTable table = fasttest::decaying_table(n, 3 + n, 0.1);
  const RowImpedance z(row, table);
  const PhysicalSystem p = assemble_physical(row, table);
  const cd gamma(1.02, 0.01);
  Eigen::MatrixXcd h_shift = p.H;
  h_shift.diagonal().array() -= gamma;
  const Eigen::MatrixXcd k = p.G.inverse();
  const Eigen::MatrixXcd z_ref = k * h_shift;
  EXPECT_LE((z.to_dense(gamma) - z_ref).norm(), 1e-12 * z_ref.norm());
  const Eigen::VectorXcd x = fasttest::random_vector(z.size(), 4);
  Eigen::VectorXcd y(z.size());
  z.apply(gamma, x, y);
  EXPECT_LE((y - z_ref * x).norm(), 1e-12 * z_ref.norm() * x.norm());
  for (int r : {0, n / 2, n - 1}) {
    const Eigen::VectorXcd f = z.wake_force(WakeExcitation{r, cd(0.5, 0.1)});
    EXPECT_LE((f - p.F_wake.col(r) * cd(0.5, 0.1)).norm(), 1e-13 * f.norm());
  }
  // Sum of the eigenvalues of H.
  EXPECT_LE(std::abs(z.eigenvalue_sum() - p.H.trace()), 1e-12 * std::abs(p.H.trace()));
}

INSTANTIATE_TEST_SUITE_P(
    Rows, ImpedanceMatchesPhysical,
    ::testing::Combine(::testing::Values(2, 3, 8, 13),
                       ::testing::Values(DofModel::Coupled, DofModel::TorsionOnly,
                                         DofModel::BendingOnly),
                       ::testing::Values(fasttest::Kind::Random, fasttest::Kind::Axes)),
    [](const auto& info) {
      std::string dof = ToString(std::get<1>(info.param));
      dof.erase(std::remove(dof.begin(), dof.end(), '-'), dof.end());
      return "N" + std::to_string(std::get<0>(info.param)) + "_" + dof + "_" +
             fasttest::kind_name(std::get<2>(info.param));
    });

}  // namespace
}  // namespace bladerow
