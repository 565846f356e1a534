// complex_schur (LAPACK zgees): U unitary, T upper triangular, U T U^H = H to rounding, and
// diag(T) equal to Eigen's ComplexSchur eigenvalues as a set.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <limits>

#include "linalg/complex_schur.hpp"
#include "linalg/dense_eigen.hpp"
#include "linalg_cases.hpp"

namespace bladerow {
namespace {

using detail::complex_schur;
using detail::ComplexSchurForm;
using linalgtest::cd;
using linalgtest::kEps;
using linalgtest::MatrixCase;

class ComplexSchur : public ::testing::TestWithParam<MatrixCase> {};

TEST_P(ComplexSchur, UnitaryTriangularAndReproducesH) {
  const Eigen::MatrixXcd h = linalgtest::make_matrix(GetParam());
  const Eigen::Index n = h.rows();
  const ComplexSchurForm s = complex_schur(h);
  ASSERT_EQ(s.t.rows(), n);
  ASSERT_EQ(s.t.cols(), n);
  ASSERT_EQ(s.u.rows(), n);
  ASSERT_EQ(s.u.cols(), n);
  // Strictly lower part exactly zero (the sweep's back substitution reads only the upper part,
  // but the documented form is triangular).
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j + 1; i < n; ++i) ASSERT_EQ(s.t(i, j), cd(0.0)) << i << ", " << j;
  }
  const double orthogonality = (s.u.adjoint() * s.u - Eigen::MatrixXcd::Identity(n, n)).norm();
  const double backward = (s.u * s.t * s.u.adjoint() - h).norm() / h.norm();
  // Householder and Givens products: orthogonality and backward error p(n) eps, p(n) = 10 n.
  EXPECT_LE(orthogonality, 10.0 * n * kEps);
  EXPECT_LE(backward, 10.0 * n * kEps);
  RecordProperty("orthogonality", linalgtest::sci(orthogonality));
  RecordProperty("backward_error", linalgtest::sci(backward));
}

TEST_P(ComplexSchur, DiagonalMatchesEigenComplexSchur) {
  const Eigen::MatrixXcd h = linalgtest::make_matrix(GetParam());
  const ComplexSchurForm s = complex_schur(h);
  const Eigen::ComplexSchur<Eigen::MatrixXcd> reference(h, /*computeU=*/false);
  ASSERT_EQ(reference.info(), Eigen::Success);
  const Eigen::VectorXcd diag = s.t.diagonal();
  const Eigen::VectorXcd ref = reference.matrixT().diagonal();
  // Condition numbers from the left and right eigenvectors (dense_eigen), matched by value.
  const detail::DenseEigenDecomposition d =
      detail::dense_eigen(h, detail::EigenvectorSides::LeftAndRight);
  const auto to_ref = linalgtest::match(diag, ref);
  const auto to_vec = linalgtest::match(diag, d.values);
  ASSERT_EQ(static_cast<Eigen::Index>(to_ref.size()), h.rows());
  Eigen::VectorXd kappa(h.rows());
  for (const auto& [i, j] : to_vec) {
    kappa(i) = 1.0 / std::abs(d.left.col(j).dot(d.right.col(j)));
  }
  const double scale = 20.0 * static_cast<double>(h.rows()) * kEps * h.norm();
  for (const auto& [i, j] : to_ref) {
    EXPECT_LE(std::abs(diag(i) - ref(j)), scale * std::max(1.0, kappa(i)))
        << diag(i) << " vs " << ref(j) << ", kappa = " << kappa(i);
  }
}

INSTANTIATE_TEST_SUITE_P(Matrices, ComplexSchur, ::testing::ValuesIn(linalgtest::matrix_cases()),
                         linalgtest::CaseName());

TEST(ComplexSchurErrors, MisuseThrowsInvalidArgument) {
  EXPECT_THROW(complex_schur(Eigen::MatrixXcd::Zero(3, 2)), std::invalid_argument);
  Eigen::MatrixXcd nan = Eigen::MatrixXcd::Identity(2, 2);
  nan(0, 1) = cd(0.0, std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(complex_schur(nan), std::invalid_argument);
}

TEST(ComplexSchurErrors, EmptyAndOneByOne) {
  const ComplexSchurForm empty = complex_schur(Eigen::MatrixXcd(0, 0));
  EXPECT_EQ(empty.t.size(), 0);
  EXPECT_EQ(empty.u.size(), 0);
  Eigen::MatrixXcd one(1, 1);
  one(0, 0) = cd(3.0, -2.0);
  const ComplexSchurForm s = complex_schur(one);
  EXPECT_EQ(s.t(0, 0), cd(3.0, -2.0));
  EXPECT_NEAR(std::abs(s.u(0, 0)), 1.0, 1e-15);
}

}  // namespace
}  // namespace bladerow
