// dense_eigen (LAPACK zgeev) against its own invariants and against Eigen's ComplexEigenSolver:
// residuals of the right and left eigenvectors, their normalisation, the eigenvalue sets, and
// the eigenvalue derivative w^H H' v / (w^H v) against central differences.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "linalg/dense_eigen.hpp"
#include "linalg/lapack.hpp"
#include "linalg_cases.hpp"

namespace bladerow {
namespace {

using detail::dense_eigen;
using detail::DenseEigenDecomposition;
using detail::EigenvectorSides;
using linalgtest::cd;
using linalgtest::kEps;
using linalgtest::MatrixCase;

class DenseEigen : public ::testing::TestWithParam<MatrixCase> {};

// Backward-stable residual scale: a computed pair (lambda, v), ||v|| = 1, of a backward-stable
// solver is exact for H + E with ||E|| <= p(n) eps ||H||; p(n) = 10 n covers LAPACK's bound
// with room and is still ~1e12 times smaller than the residual of a wrong vector.
double residual_tolerance(const Eigen::MatrixXcd& h) {
  return 10.0 * static_cast<double>(h.rows()) * kEps * h.norm();
}

TEST_P(DenseEigen, RightAndLeftResiduals) {
  const Eigen::MatrixXcd h = linalgtest::make_matrix(GetParam());
  const Eigen::Index n = h.rows();
  const DenseEigenDecomposition d = dense_eigen(h, EigenvectorSides::LeftAndRight);
  ASSERT_EQ(d.values.size(), n);
  ASSERT_EQ(d.right.rows(), n);
  ASSERT_EQ(d.right.cols(), n);
  ASSERT_EQ(d.left.rows(), n);
  ASSERT_EQ(d.left.cols(), n);
  double right = 0.0, left = 0.0, unit = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::VectorXcd v = d.right.col(j), w = d.left.col(j);
    right = std::max(right, (h * v - d.values(j) * v).norm());
    // w^H H = lambda w^H  <=>  H^H w = conj(lambda) w.
    left = std::max(left, (h.adjoint() * w - std::conj(d.values(j)) * w).norm());
    unit = std::max({unit, std::abs(v.norm() - 1.0), std::abs(w.norm() - 1.0)});
  }
  const double tol = residual_tolerance(h);
  EXPECT_LE(right, tol);
  EXPECT_LE(left, tol);
  EXPECT_LE(unit, 10.0 * n * kEps);
  RecordProperty("right_residual_over_norm", linalgtest::sci(right / h.norm()));
  RecordProperty("left_residual_over_norm", linalgtest::sci(left / h.norm()));
}

TEST_P(DenseEigen, EigenvaluesMatchEigenSolver) {
  const Eigen::MatrixXcd h = linalgtest::make_matrix(GetParam());
  const Eigen::Index n = h.rows();
  const DenseEigenDecomposition d = dense_eigen(h, EigenvectorSides::LeftAndRight);
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(h, /*computeEigenvectors=*/false);
  ASSERT_EQ(es.info(), Eigen::Success);
  const auto pairs = linalgtest::match(d.values, es.eigenvalues());
  ASSERT_EQ(static_cast<Eigen::Index>(pairs.size()), n);
  // Both solvers are backward stable, so each eigenvalue differs by at most about
  // kappa_j (||E_1|| + ||E_2||), kappa_j = 1 / |w_j^H v_j| its condition number.
  double worst = 0.0;
  for (const auto& [i, j] : pairs) {
    const double kappa = 1.0 / std::abs(d.left.col(i).dot(d.right.col(i)));
    const double allowed = 2.0 * residual_tolerance(h) * std::max(1.0, kappa);
    const double diff = std::abs(d.values(i) - es.eigenvalues()(j));
    EXPECT_LE(diff, allowed) << "eigenvalue " << d.values(i) << " vs " << es.eigenvalues()(j)
                             << ", kappa = " << kappa;
    worst = std::max(worst, diff / allowed);
  }
  RecordProperty("worst_difference_over_allowed", linalgtest::sci(worst));
}

TEST_P(DenseEigen, ValuesOnlyAndRightOnlyAgree) {
  const Eigen::MatrixXcd h = linalgtest::make_matrix(GetParam());
  const DenseEigenDecomposition all = dense_eigen(h, EigenvectorSides::LeftAndRight);
  const DenseEigenDecomposition none = dense_eigen(h, EigenvectorSides::None);
  const DenseEigenDecomposition right = dense_eigen(h, EigenvectorSides::Right);
  EXPECT_EQ(none.right.size(), 0);
  EXPECT_EQ(none.left.size(), 0);
  EXPECT_EQ(right.left.size(), 0);
  ASSERT_EQ(right.right.cols(), h.rows());
  for (const DenseEigenDecomposition* other : {&none, &right}) {
    const auto pairs = linalgtest::match(all.values, other->values);
    ASSERT_EQ(static_cast<Eigen::Index>(pairs.size()), h.rows());
    for (const auto& [i, j] : pairs) {
      const double kappa = 1.0 / std::abs(all.left.col(i).dot(all.right.col(i)));
      EXPECT_LE(std::abs(all.values(i) - other->values(j)),
                2.0 * residual_tolerance(h) * std::max(1.0, kappa));
    }
  }
  double worst = 0.0;
  for (Eigen::Index j = 0; j < h.rows(); ++j) {
    const Eigen::VectorXcd v = right.right.col(j);
    worst = std::max(worst, (h * v - right.values(j) * v).norm());
  }
  EXPECT_LE(worst, residual_tolerance(h));
}

INSTANTIATE_TEST_SUITE_P(Matrices, DenseEigen, ::testing::ValuesIn(linalgtest::matrix_cases()),
                         linalgtest::CaseName());

// dlambda/dt of H + t E is w^H E v / (w^H v) for a simple eigenvalue (the flutter search's
// eigenvalue derivative): checked against a central difference of the eigenvalues themselves.
// A conjugated or transposed left vector (w^T instead of w^H) fails this by O(1).
TEST(DenseEigenDerivative, LeftRightFormulaMatchesCentralDifference) {
  for (const MatrixCase& c : {MatrixCase{linalgtest::Source::Random, 16, DofModel::Coupled},
                              MatrixCase{linalgtest::Source::Aeroelastic, 8, DofModel::Coupled}}) {
    const Eigen::MatrixXcd h = linalgtest::make_matrix(c);
    const Eigen::Index n = h.rows();
    Eigen::MatrixXcd e = linalgtest::random_matrix(n, n, 77);
    e *= h.norm() / e.norm();
    const DenseEigenDecomposition d = dense_eigen(h, EigenvectorSides::LeftAndRight);
    const double step = 1e-7;
    const DenseEigenDecomposition plus = dense_eigen(h + step * e, EigenvectorSides::None);
    const DenseEigenDecomposition minus = dense_eigen(h - step * e, EigenvectorSides::None);
    const auto to_plus = linalgtest::match(d.values, plus.values);
    const auto to_minus = linalgtest::match(d.values, minus.values);
    Eigen::VectorXcd p(n), m(n);
    for (const auto& [i, j] : to_plus) p(i) = plus.values(j);
    for (const auto& [i, j] : to_minus) m(i) = minus.values(j);
    double worst = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::VectorXcd v = d.right.col(j), w = d.left.col(j);
      const cd formula = w.dot(e * v) / w.dot(v);  // dot() conjugates its first argument
      const cd central = (p(j) - m(j)) / (2.0 * step);
      // Truncation O(step^2 ||E||^3 / gap^2) (the aeroelastic eigenvalues are ~1e-2 ||H||
      // apart) plus rounding O(eps ||H|| kappa / step) ~ 1e-9 ||E|| kappa.
      worst = std::max(worst, std::abs(formula - central) / e.norm());
    }
    EXPECT_LE(worst, 1e-6) << c.name();
    RecordProperty(c.name() + "_worst_derivative_error", linalgtest::sci(worst));
  }
}

TEST(DenseEigenErrors, MisuseThrowsInvalidArgument) {
  EXPECT_THROW(dense_eigen(Eigen::MatrixXcd::Zero(2, 3), EigenvectorSides::None),
               std::invalid_argument);
  Eigen::MatrixXcd nan = Eigen::MatrixXcd::Identity(3, 3);
  nan(1, 2) = cd(std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_THROW(dense_eigen(nan, EigenvectorSides::Right), std::invalid_argument);
  Eigen::MatrixXcd inf = Eigen::MatrixXcd::Identity(3, 3);
  inf(0, 0) = cd(0.0, std::numeric_limits<double>::infinity());
  EXPECT_THROW(dense_eigen(inf, EigenvectorSides::None), std::invalid_argument);
}

TEST(DenseEigenErrors, EmptyMatrixHasNoEigenvalues) {
  const DenseEigenDecomposition d =
      dense_eigen(Eigen::MatrixXcd(0, 0), EigenvectorSides::LeftAndRight);
  EXPECT_EQ(d.values.size(), 0);
}

TEST(DenseEigenErrors, DefectiveMatrixStillHasSmallResiduals) {
  // A Jordan block: one eigenvalue (2) of multiplicity 4, one eigenvector. zgeev returns
  // (nearly) parallel vectors with small residuals; the eigenvalues are only eps^(1/4) accurate.
  Eigen::MatrixXcd j = 2.0 * Eigen::MatrixXcd::Identity(4, 4);
  for (int i = 0; i < 3; ++i) j(i, i + 1) = 1.0;
  const DenseEigenDecomposition d = dense_eigen(j, EigenvectorSides::Right);
  for (Eigen::Index k = 0; k < 4; ++k) {
    EXPECT_NEAR(std::abs(d.values(k) - 2.0), 0.0, 1e-3);
    const Eigen::VectorXcd v = d.right.col(k);
    EXPECT_LE((j * v - d.values(k) * v).norm(), 1e-12);
  }
}

TEST(LapackInfo, NonZeroInfoIsAnErrorThatNamesTheRoutine) {
  EXPECT_NO_THROW(detail::check_lapack_info("caller", "zgeev", 0, "meaning"));
  try {
    detail::check_lapack_info("dense_eigen", "zgeev", 7, "the QR iteration did not converge");
    FAIL() << "no exception for info = 7";
  } catch (const detail::LapackError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.routine(), "zgeev");
    EXPECT_EQ(e.info(), 7);
    EXPECT_NE(what.find("dense_eigen"), std::string::npos) << what;
    EXPECT_NE(what.find("info = 7"), std::string::npos) << what;
    EXPECT_NE(what.find("did not converge"), std::string::npos) << what;
  }
  try {
    detail::check_lapack_info("complex_schur", "zgees", -4, "unused");
    FAIL() << "no exception for info = -4";
  } catch (const std::runtime_error& e) {  // LapackError is a std::runtime_error
    const std::string what = e.what();
    EXPECT_NE(what.find("argument 4 illegal"), std::string::npos) << what;
  }
  EXPECT_THROW(detail::lapack_dimension("caller", 46341), std::invalid_argument);
  EXPECT_THROW(detail::lapack_dimension("caller", -1), std::invalid_argument);
  EXPECT_EQ(detail::lapack_dimension("caller", 46340), 46340);
}

}  // namespace
}  // namespace bladerow
