#include "flutter/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

std::vector<int> greedy_assignment(std::vector<CandidatePair> pairs, int rows, int cols) {
  for (const CandidatePair& p : pairs) {
    if (!std::isfinite(p.cost) || p.row < 0 || p.row >= rows || p.col < 0 || p.col >= cols) {
      throw std::invalid_argument(
          "greedy_assignment: every pair needs a finite cost and indices in range");
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const CandidatePair& x, const CandidatePair& y) { return x.cost < y.cost; });
  std::vector<int> column(static_cast<std::size_t>(rows), -1);
  std::vector<char> taken(static_cast<std::size_t>(cols), 0);
  int matched = 0;
  for (const CandidatePair& p : pairs) {
    if (column[p.row] >= 0 || taken[p.col]) continue;
    column[p.row] = p.col;
    taken[p.col] = 1;
    if (++matched == std::min(rows, cols)) break;
  }
  return column;
}

}  // namespace bladerow::detail
