#include "flutter/branch_matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "flutter/assignment.hpp"
#include "linalg/dense_product.hpp"

namespace bladerow::detail {

namespace {

using cd = std::complex<double>;
constexpr double kCostCap = 1e12;  // keeps the assignment costs finite

double cluster_radius(cd gamma, const BranchTrackingOptions& options) {
  return options.cluster_tolerance * std::max(1.0, std::abs(gamma));
}

/// The cost scale s_i of branch_tracking.hpp: distance to the second-nearest new eigenvalue.
double cost_scale(const Eigen::Ref<const Eigen::VectorXd>& distances, cd predicted,
                  const BranchTrackingOptions& options) {
  double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
  for (Eigen::Index j = 0; j < distances.size(); ++j) {
    const double d = distances(j);
    if (d < d1) {
      d2 = d1;
      d1 = d;
    } else if (d < d2) {
      d2 = d;
    }
  }
  if (!std::isfinite(d2)) d2 = std::max(d1, 1.0);  // a single mode
  return std::max({d2, cluster_radius(predicted, options), 1e-300});
}

/// The ambiguity rule of branch_tracking.hpp for one branch matched to mode `chosen`.
bool is_ambiguous(const Eigen::Ref<const Eigen::VectorXd>& distances,
                  const Eigen::Ref<const Eigen::VectorXd>& overlaps, int chosen,
                  const ModeSet& next, const BranchTrackingOptions& options) {
  const cd g = next.gamma[static_cast<std::size_t>(chosen)];
  const double radius = cluster_radius(g, options);
  double d_alt = std::numeric_limits<double>::infinity();
  double o_alt = 0.0;
  for (int j = 0; j < next.size(); ++j) {
    if (std::abs(next.gamma[static_cast<std::size_t>(j)] - g) <= radius) continue;  // same point
    d_alt = std::min(d_alt, distances(j));
    o_alt = std::max(o_alt, overlaps(j));
  }
  if (!std::isfinite(d_alt)) return false;  // nothing else to confuse it with
  const bool by_distance = distances(chosen) <= options.distance_ratio * d_alt;
  const bool by_vector = overlaps(chosen) >= o_alt + options.overlap_margin;
  return !(by_distance || by_vector);
}

}  // namespace

BranchMatch match_branches(const std::vector<cd>& predicted,
                           const Eigen::MatrixXcd& previous_vectors, const ModeSet& next,
                           const BranchTrackingOptions& options) {
  const int n = static_cast<int>(predicted.size());
  if (next.size() != n || previous_vectors.cols() != n ||
      previous_vectors.rows() != next.vectors.rows()) {
    throw std::invalid_argument("match_branches: mismatched branch and mode counts");
  }
  Eigen::MatrixXd distance(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) distance(i, j) = std::abs(next.gamma[j] - predicted[i]);
  }
  Eigen::MatrixXd overlap = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> scale(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    scale[i] = cost_scale(distance.row(i).transpose(), predicted[i], options);
  auto cost_of = [&](int i, int j) {
    return std::min(kCostCap, distance(i, j) / scale[i] +
                                  options.overlap_weight * (1.0 - std::min(1.0, overlap(i, j))));
  };
  BranchMatch match;
  if (n <= options.dense_limit) {
    // Every overlap (one product, O(n^2 L)) and the optimal assignment (O(n^3)).
    Eigen::MatrixXcd inner(n, n);
    dense_product(previous_vectors.adjoint(), next.vectors, inner);  // zgemm (linalg/)
    overlap = inner.cwiseAbs();
    Eigen::MatrixXd cost(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) cost(i, j) = cost_of(i, j);
    }
    match.index = hungarian_assignment(cost);
  } else {
    // Large rows: overlaps only with each branch's `candidates` nearest new eigenvalues, and a
    // greedy assignment over those pairs (O(n^2 + n m L)); a branch left without a free
    // candidate takes the cheapest free mode (overlap computed then).
    const int m = std::min(n, options.candidates);
    std::vector<int> order(static_cast<std::size_t>(n));
    std::vector<CandidatePair> pairs;
    pairs.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(m));
    for (int i = 0; i < n; ++i) {
      std::iota(order.begin(), order.end(), 0);
      std::partial_sort(order.begin(), order.begin() + m, order.end(),
                        [&](int x, int y) { return distance(i, x) < distance(i, y); });
      for (int c = 0; c < m; ++c) {
        const int j = order[static_cast<std::size_t>(c)];
        overlap(i, j) = std::abs(previous_vectors.col(i).dot(next.vectors.col(j)));
        pairs.push_back(CandidatePair{cost_of(i, j), i, j});
      }
    }
    match.index = greedy_assignment(std::move(pairs), n, n);
    std::vector<char> taken(static_cast<std::size_t>(n), 0);
    for (int j : match.index) {
      if (j >= 0) taken[j] = 1;
    }
    for (int i = 0; i < n; ++i) {
      if (match.index[i] >= 0) continue;
      double best = std::numeric_limits<double>::infinity();
      for (int j = 0; j < n; ++j) {
        if (taken[j]) continue;
        overlap(i, j) = std::abs(previous_vectors.col(i).dot(next.vectors.col(j)));
        if (cost_of(i, j) < best) {
          best = cost_of(i, j);
          match.index[i] = j;
        }
      }
      // n rows and n columns: a free column is always left (costs are finite).
      const int j = match.index[i];
      if (j < 0 || j >= n) throw std::logic_error("match_branches: no free mode left");
      taken[static_cast<std::size_t>(j)] = 1;
    }
  }
  match.ambiguous.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    if (is_ambiguous(distance.row(i).transpose(), overlap.row(i).transpose(), match.index[i], next,
                     options)) {
      match.ambiguous[static_cast<std::size_t>(i)] = 1;
      ++match.ambiguous_count;
    }
  }
  return match;
}

SingleMatch match_one(cd predicted, const Eigen::Ref<const Eigen::VectorXcd>& previous_vector,
                      const ModeSet& next, const BranchTrackingOptions& options) {
  const int n = next.size();
  if (n == 0 || previous_vector.size() != next.vectors.rows()) {
    throw std::invalid_argument("match_one: mismatched mode vectors");
  }
  Eigen::VectorXd distance(n);
  for (int j = 0; j < n; ++j) distance(j) = std::abs(next.gamma[j] - predicted);
  const Eigen::VectorXd overlap = (next.vectors.adjoint() * previous_vector).cwiseAbs();
  const double s = cost_scale(distance, predicted, options);
  SingleMatch match;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) {
    const double c = distance(j) / s + options.overlap_weight * (1.0 - std::min(1.0, overlap(j)));
    if (c < best) {
      best = c;
      match.index = j;
    }
  }
  match.ambiguous = is_ambiguous(distance, overlap, match.index, next, options);
  return match;
}

}  // namespace bladerow::detail
