#pragma once
// Internal: matching tracked branches to a new eigen-solution (rules in
// bladerow/flutter/branch_tracking.hpp).
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "bladerow/flutter/branch_tracking.hpp"
#include "flutter/mode_set.hpp"

namespace bladerow::detail {

struct BranchMatch {
  std::vector<int> index;       ///< index[i]: the mode of `next` that continues branch i
  std::vector<char> ambiguous;  ///< per branch
  int ambiguous_count = 0;
};

/// All branches at once. predicted[i] is branch i's predicted eigenvalue at next.k,
/// previous_vectors column i its unit mode vector at the last accepted k.
BranchMatch match_branches(const std::vector<std::complex<double>>& predicted,
                           const Eigen::MatrixXcd& previous_vectors, const ModeSet& next,
                           const BranchTrackingOptions& options);

struct SingleMatch {
  int index = 0;
  bool ambiguous = false;
};

/// One branch (the root finder's trial points): the mode of `next` of least cost.
SingleMatch match_one(std::complex<double> predicted,
                      const Eigen::Ref<const Eigen::VectorXcd>& previous_vector,
                      const ModeSet& next, const BranchTrackingOptions& options);

}  // namespace bladerow::detail
