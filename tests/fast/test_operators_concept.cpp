// Every structured operator meets the LinearOperator concept, and one generic check (written
// once against the concept) holds for each against the dense physical H: products and
// shift-invert solves.
#include <gtest/gtest.h>

#include <memory>

#include "bladerow/fast/low_rank_eigen_operator.hpp"
#include "bladerow/fast/mistuned_eigen_operator.hpp"
#include "bladerow/operators/dense_operator.hpp"
#include "bladerow/operators/linear_operator.hpp"
#include "bladerow/solvers/physical_system.hpp"
#include "fast_cases.hpp"

namespace bladerow {
namespace {

using fasttest::cd;
using fasttest::Kind;

static_assert(is_linear_operator_v<LowRankEigenOperator>);
static_assert(is_linear_operator_v<MistunedEigenOperator>);
static_assert(is_linear_operator_v<DenseOperator>);

// The generic cross-check: op against the dense matrix h.
template <class Op>
void expect_matches(const Op& op, const Eigen::MatrixXcd& h, cd sigma, double tol) {
  ASSERT_EQ(op.rows(), h.rows());
  fasttest::Uniform u(9);
  Eigen::VectorXcd x(h.rows());
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = u.complex(1.0);
  Eigen::VectorXcd y(h.rows());
  op.perform_op(x, y);
  EXPECT_LE((y - h * x).norm(), tol * (h * x).norm());
  Eigen::MatrixXcd shifted = h;
  shifted.diagonal().array() -= sigma;
  const Eigen::MatrixXcd z = op.shift_solver(sigma).solve(x);
  EXPECT_LE((shifted * z - x).norm(), 1e3 * tol * x.norm());
}

TEST(OperatorConcept, EveryModelMatchesTheDensePhysicalOperator) {
  const int n = 13;
  const BladeRow row = fasttest::make_row(n, DofModel::Coupled, Kind::ExplicitList, true);
  const AeroTable table = fasttest::decaying_table(n, 4, 0.0);
  const Eigen::MatrixXcd h = assemble_physical(row, table).H;
  const cd sigma(1.05, 0.03);
  expect_matches(DenseOperator(h), h, sigma, 1e-14);
  expect_matches(LowRankEigenOperator(std::make_shared<const WoodburySolver>(row, table)), h, sigma,
                 1e-13);
  KrylovOptions k;
  k.gmres.tolerance = 1e-13;
  expect_matches(MistunedEigenOperator(std::make_shared<const KrylovSolver>(row, table, k)), h,
                 sigma, 1e-13);
}

}  // namespace
}  // namespace bladerow
