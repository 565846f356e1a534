#include "flutter/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace bladerow::detail {

namespace {
void check_square_finite(const Eigen::MatrixXd& cost, const char* where) {
  if (cost.rows() != cost.cols()) {
    throw std::invalid_argument(std::string(where) + ": the cost matrix must be square");
  }
  if (!cost.allFinite()) {
    throw std::invalid_argument(std::string(where) + ": every cost must be finite");
  }
}
}  // namespace

std::vector<int> hungarian_assignment(const Eigen::MatrixXd& cost) {
  check_square_finite(cost, "hungarian_assignment");
  const int n = static_cast<int>(cost.rows());
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based rows and columns; column 0 is the virtual start of each augmenting path.
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<int> owner(n + 1, 0);  // owner[j]: row matched to column j (0: free)
  std::vector<int> previous(n + 1, 0);
  std::vector<double> slack(n + 1);
  std::vector<char> visited(n + 1);
  for (int row = 1; row <= n; ++row) {
    owner[0] = row;
    int j0 = 0;
    std::fill(slack.begin(), slack.end(), inf);
    std::fill(visited.begin(), visited.end(), 0);
    // Grow a shortest-path tree in reduced costs from `row` until it reaches a free column.
    do {
      visited[j0] = 1;
      const int i0 = owner[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (visited[j]) continue;
        const double reduced = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < slack[j]) {
          slack[j] = reduced;
          previous[j] = j0;
        }
        if (slack[j] < delta) {
          delta = slack[j];
          j1 = j;
        }
      }
      // Shift the potentials so that the new tree edge has zero reduced cost.
      for (int j = 0; j <= n; ++j) {
        if (visited[j]) {
          u[owner[j]] += delta;
          v[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      j0 = j1;
    } while (owner[j0] != 0);
    // Augment along the path back to the virtual column.
    do {
      const int j1 = previous[j0];
      owner[j0] = owner[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> column(static_cast<std::size_t>(n), -1);
  for (int j = 1; j <= n; ++j) column[owner[j] - 1] = j - 1;
  return column;
}

std::vector<int> greedy_assignment(const Eigen::MatrixXd& cost) {
  check_square_finite(cost, "greedy_assignment");
  const Eigen::Index n = cost.rows();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n * n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index x, Eigen::Index y) {
    return cost(x % n, x / n) < cost(y % n, y / n);
  });
  std::vector<int> column(static_cast<std::size_t>(n), -1);
  std::vector<char> taken(static_cast<std::size_t>(n), 0);
  Eigen::Index matched = 0;
  for (Eigen::Index p : order) {
    const Eigen::Index i = p % n, j = p / n;
    if (column[i] >= 0 || taken[j]) continue;
    column[i] = static_cast<int>(j);
    taken[j] = 1;
    if (++matched == n) break;
  }
  return column;
}

}  // namespace bladerow::detail
