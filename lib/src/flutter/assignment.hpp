#pragma once
// Internal: assignment problems for branch matching (branch_tracking.hpp).
#include <Eigen/Core>
#include <vector>

namespace bladerow::detail {

/// Minimum-total-cost perfect matching of a square matrix of finite costs, rows to columns:
/// the Hungarian method (Kuhn 1955, Munkres 1957) in its shortest-augmenting-path form with
/// row and column dual potentials u, v (reduced costs c_ij - u_i - v_j >= 0, zero on matched
/// pairs). O(n^3). Returns column[i] for every row i.
std::vector<int> hungarian_assignment(const Eigen::MatrixXd& cost);

/// One admissible (row, column) pair of a sparse assignment problem.
struct CandidatePair {
  double cost;
  int row;
  int col;
};

/// Greedy matching over candidate pairs: by cost ascending, each taken when its row and
/// column are both free. O(p log p) for p pairs; not optimal in general (for very large n).
/// Returns column[i] for rows 0 .. rows-1, -1 where no free candidate was left.
std::vector<int> greedy_assignment(std::vector<CandidatePair> pairs, int rows, int cols);

}  // namespace bladerow::detail
