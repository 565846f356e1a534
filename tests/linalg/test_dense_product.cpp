// dense_product (BLAS zgemm) against Eigen's product, on whole matrices and on blocks whose
// leading dimension differs from their row count, with alpha and beta.
#include <gtest/gtest.h>

#include "linalg/dense_product.hpp"
#include "linalg_cases.hpp"

namespace bladerow {
namespace {

using linalgtest::cd;
using linalgtest::kEps;
using linalgtest::random_matrix;

TEST(DenseProduct, MatchesEigenOnMatricesAndBlocks) {
  const Eigen::MatrixXcd a = random_matrix(37, 23, 1), b = random_matrix(23, 70, 2);
  Eigen::MatrixXcd c(37, 70);
  detail::dense_product(a, b, c);
  EXPECT_LE((c - a * b).norm(), 10.0 * 23 * kEps * a.norm() * b.norm());
  // Blocks: C(3:20, 5:40) = alpha A(2:19, 1:11) B(4:14, 7:42) + beta C(3:20, 5:40).
  const cd alpha(0.5, -2.0), beta(-1.0, 0.25);
  Eigen::MatrixXcd big = random_matrix(40, 50, 3);
  const Eigen::MatrixXcd before = big;
  detail::dense_product(a.block(2, 1, 17, 10), b.block(4, 7, 10, 35), big.block(3, 5, 17, 35),
                        alpha, beta);
  Eigen::MatrixXcd expected = before;
  expected.block(3, 5, 17, 35) =
      alpha * a.block(2, 1, 17, 10) * b.block(4, 7, 10, 35) + beta * before.block(3, 5, 17, 35);
  EXPECT_LE((big - expected).norm(), 1e-13 * expected.norm());
  // Outside the block nothing changed.
  big.block(3, 5, 17, 35) = before.block(3, 5, 17, 35);
  EXPECT_EQ(big, before);
}

TEST(DenseProduct, OneColumnAndEmptyInnerDimension) {
  const Eigen::MatrixXcd a = random_matrix(5, 4, 4), b = random_matrix(4, 1, 5);
  Eigen::MatrixXcd c(5, 1);
  detail::dense_product(a, b, c);
  EXPECT_LE((c - a * b).norm(), 1e-14);
  Eigen::MatrixXcd d = Eigen::MatrixXcd::Constant(3, 2, cd(1.0, 1.0));
  detail::dense_product(Eigen::MatrixXcd(3, 0), Eigen::MatrixXcd(0, 2), d, 1.0, 2.0);
  EXPECT_EQ(d, Eigen::MatrixXcd::Constant(3, 2, cd(2.0, 2.0)));
  detail::dense_product(Eigen::MatrixXcd(3, 0), Eigen::MatrixXcd(0, 2), d);
  EXPECT_EQ(d, Eigen::MatrixXcd::Zero(3, 2));
}

TEST(DenseProduct, ShapeMismatchThrows) {
  Eigen::MatrixXcd c(3, 3);
  EXPECT_THROW(detail::dense_product(Eigen::MatrixXcd::Zero(3, 2), Eigen::MatrixXcd::Zero(3, 3), c),
               std::invalid_argument);
  EXPECT_THROW(detail::dense_product(Eigen::MatrixXcd::Zero(3, 3), Eigen::MatrixXcd::Zero(3, 2), c),
               std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
