// The Hungarian assignment against brute force over all permutations (n <= 7), and the greedy
// candidate-pair pass on a matrix where it is optimal.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "bladerow/structure/random_normal.hpp"
#include "flutter/assignment.hpp"

namespace bladerow {
namespace {

double total(const Eigen::MatrixXd& c, const std::vector<int>& col) {
  double s = 0.0;
  for (std::size_t i = 0; i < col.size(); ++i) s += c(static_cast<Eigen::Index>(i), col[i]);
  return s;
}

double brute_force(const Eigen::MatrixXd& c) {
  std::vector<int> p(static_cast<std::size_t>(c.rows()));
  std::iota(p.begin(), p.end(), 0);
  double best = total(c, p);
  while (std::next_permutation(p.begin(), p.end())) best = std::min(best, total(c, p));
  return best;
}

bool is_permutation_of_n(std::vector<int> col) {
  std::sort(col.begin(), col.end());
  for (std::size_t i = 0; i < col.size(); ++i) {
    if (col[i] != static_cast<int>(i)) return false;
  }
  return true;
}

TEST(Assignment, HungarianIsOptimalOnRandomMatrices) {
  Xoshiro256StarStar rng(2024);
  for (int n = 1; n <= 7; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd c(n, n);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          // Integer costs with many ties, and a few large ones.
          c(i, j) = trial % 2 ? std::floor(5.0 * rng.uniform()) : 1e3 * rng.uniform();
        }
      }
      const std::vector<int> col = detail::hungarian_assignment(c);
      ASSERT_TRUE(is_permutation_of_n(col)) << "n = " << n;
      EXPECT_NEAR(total(c, col), brute_force(c), 1e-9 * (1.0 + brute_force(c))) << "n = " << n;
    }
  }
}

TEST(Assignment, GreedyTakesClearlySeparatedMinima) {
  // A permuted identity-like cost: every row has one clear minimum in a distinct column.
  const int n = 9;
  Eigen::MatrixXd c = Eigen::MatrixXd::Constant(n, n, 10.0);
  std::vector<int> want = {3, 0, 8, 1, 5, 2, 7, 4, 6};
  for (int i = 0; i < n; ++i) c(i, want[i]) = 0.1 * i;
  std::vector<detail::CandidatePair> pairs;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) pairs.push_back({c(i, j), i, j});
  }
  EXPECT_EQ(detail::greedy_assignment(pairs, n, n), want);
  EXPECT_EQ(detail::hungarian_assignment(c), want);
  // Only the diagonal candidates of a 3 x 3 problem, one of them left out: that row is -1.
  EXPECT_EQ(detail::greedy_assignment({{0.5, 0, 0}, {0.1, 2, 2}}, 3, 3),
            (std::vector<int>{0, -1, 2}));
}

TEST(Assignment, RejectsNonSquareOrNonFinite) {
  EXPECT_THROW(detail::hungarian_assignment(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2, 2);
  c(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(detail::hungarian_assignment(c), std::invalid_argument);
  EXPECT_THROW(detail::greedy_assignment({{NAN, 0, 0}}, 1, 1), std::invalid_argument);
  EXPECT_THROW(detail::greedy_assignment({{1.0, 0, 3}}, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
