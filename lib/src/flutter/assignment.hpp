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

/// Greedy matching: all pairs by cost ascending, each taken when its row and column are both
/// free. O(n^2 log n), not optimal in general; for very large n.
std::vector<int> greedy_assignment(const Eigen::MatrixXd& cost);

}  // namespace bladerow::detail
