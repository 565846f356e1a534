// The E matrix (eq. 4), dense block-circulant assembly and the dense operator, each against an
// independent construction.
#include <gtest/gtest.h>

#include <cmath>

#include "bladerow/operators/block_circulant_dense.hpp"
#include "bladerow/operators/dense_operator.hpp"
#include "bladerow/operators/dft_matrix.hpp"
#include "bladerow/operators/linear_operator.hpp"
#include "bladerow/operators/singular_system_error.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

using test::cd;

static_assert(is_linear_operator_v<DenseOperator>, "DenseOperator models LinearOperator");
static_assert(!is_linear_operator_v<Eigen::MatrixXcd>, "a bare matrix does not");

TEST(DftMatrix, EntriesInverseAndLayout) {
  for (int n : {1, 2, 3, 7, 56}) {
    for (int d : {1, 2}) {
      const Eigen::MatrixXcd e = dft_matrix(n, d);
      const Eigen::MatrixXcd e_inv = dft_matrix_inverse(n, d);
      EXPECT_LE((e * e_inv - Eigen::MatrixXcd::Identity(n * d, n * d)).norm(), 1e-13 * n);
      for (int s = 0; s < n; ++s) {
        for (int r = 0; r < n; ++r) {
          // E(s, r) = exp(2 pi i s r / N) evaluated naively in long double.
          const long double ang = 2.0L * 3.14159265358979323846264338327950288L * s * r / n;
          const cd ref(static_cast<double>(std::cos(ang)), static_cast<double>(std::sin(ang)));
          for (int j = 0; j < d; ++j) {
            EXPECT_NEAR(std::abs(e(s * d + j, r * d + j) - ref), 0.0, 1e-14);
            if (d == 2) {
              EXPECT_EQ(e(s * d + j, r * d + (1 - j)), cd(0.0));
            }
          }
        }
      }
    }
  }
}

TEST(BlockCirculant, EqualsEAEinverseAndRoundTrips) {
  test::Uniform u(3);
  for (int n : {1, 2, 5, 12}) {
    for (int d : {1, 2}) {
      std::vector<Eigen::MatrixXcd> symbol(n, Eigen::MatrixXcd(d, d));
      Eigen::MatrixXcd blockdiag = Eigen::MatrixXcd::Zero(n * d, n * d);
      for (int r = 0; r < n; ++r) {
        for (int i = 0; i < d; ++i) {
          for (int j = 0; j < d; ++j) symbol[r](i, j) = u.complex(1.0);
        }
        blockdiag.block(r * d, r * d, d, d) = symbol[r];
      }
      const Eigen::MatrixXcd c = dense_block_circulant(symbol);
      const Eigen::MatrixXcd ref = dft_matrix(n, d) * blockdiag * dft_matrix_inverse(n, d);
      EXPECT_LE((c - ref).norm(), 1e-14 * n * ref.norm());
      // Block-circulant structure: block (s, t) depends on s - t only.
      for (int s = 0; s < n; ++s) {
        for (int t = 0; t < n; ++t) {
          EXPECT_EQ(c.block(s * d, t * d, d, d), c.block(((s - t) % n + n) % n * d, 0, d, d));
        }
      }
      const auto back = block_circulant_symbol(c, d);
      for (int r = 0; r < n; ++r) EXPECT_LE((back[r] - symbol[r]).norm(), 1e-13);
    }
  }
  EXPECT_THROW(dense_block_circulant({}), std::invalid_argument);
  EXPECT_THROW(dense_block_circulant({Eigen::MatrixXcd(2, 2), Eigen::MatrixXcd(1, 1)}),
               std::invalid_argument);
}

TEST(DenseOperator, ApplyAndShiftSolve) {
  test::Uniform u(8);
  Eigen::MatrixXcd m(6, 6);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) m(i, j) = u.complex(1.0);
  }
  const DenseOperator op(m);
  Eigen::VectorXcd x(6), y(6);
  for (int i = 0; i < 6; ++i) x(i) = u.complex(1.0);
  op.perform_op(x, y);
  EXPECT_LE((y - m * x).norm(), 1e-14);
  const cd sigma(0.3, -0.1);
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(6, 3);
  const Eigen::MatrixXcd sol = op.shift_solver(sigma).solve(b);
  EXPECT_LE(((m - sigma * Eigen::MatrixXcd::Identity(6, 6)) * sol - b).norm(), 1e-12);
  EXPECT_THROW(DenseOperator(Eigen::MatrixXcd(2, 3)), std::invalid_argument);
  Eigen::MatrixXcd bad = m;
  bad(1, 1) = NAN;
  EXPECT_THROW(DenseOperator{bad}, std::invalid_argument);
}

TEST(DenseOperator, SingularShiftIsReportedNotInf) {
  // Exactly singular (a real eigenvalue 2 of a triangular matrix) and singular to rounding.
  Eigen::MatrixXcd m = Eigen::MatrixXcd::Zero(3, 3);
  m(0, 0) = 2.0;
  m(1, 1) = 3.0;
  m(2, 2) = 5.0;
  m(0, 2) = 1.0;
  const DenseOperator op(m);
  EXPECT_THROW(op.shift_solver(2.0), SingularSystemError);
  EXPECT_THROW(op.shift_solver(std::nextafter(3.0, 4.0)), SingularSystemError);
  EXPECT_NO_THROW(op.shift_solver(cd(3.0, 1e-6)));
  // 1x1: resonance of a single section.
  const DenseOperator one(Eigen::MatrixXcd::Constant(1, 1, cd(1.25, 0.0)));
  EXPECT_THROW(one.shift_solver(1.25), SingularSystemError);
  try {
    one.shift_solver(1.25);
  } catch (const SingularSystemError& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos);
  }
}

}  // namespace
}  // namespace bladerow
