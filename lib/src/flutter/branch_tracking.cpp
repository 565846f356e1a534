#include "bladerow/flutter/branch_tracking.hpp"

#include <cmath>
#include <stdexcept>

#include "structure/validation.hpp"

namespace bladerow {

namespace {
bool fail(std::string* error, const std::string& message) {
  if (error) *error = "BranchTrackingOptions: " + message;
  return false;
}
}  // namespace

bool BranchTrackingOptions::IsValid(std::string* error) const {
  using detail::format_value;
  if (!(distance_ratio > 0.0 && distance_ratio < 1.0)) {
    return fail(error,
                "distance_ratio must be in (0, 1) (got " + format_value(distance_ratio) + ")");
  }
  if (!(overlap_margin > 0.0 && overlap_margin <= 1.0)) {
    return fail(error,
                "overlap_margin must be in (0, 1] (got " + format_value(overlap_margin) + ")");
  }
  if (!(overlap_weight >= 0.0) || !std::isfinite(overlap_weight)) {
    return fail(
        error, "overlap_weight must be finite and >= 0 (got " + format_value(overlap_weight) + ")");
  }
  if (!(cluster_tolerance >= 0.0 && cluster_tolerance <= 1e-2)) {
    return fail(error, "cluster_tolerance must be in [0, 1e-2] (got " +
                           format_value(cluster_tolerance) + ")");
  }
  if (max_bisections < 0 || max_bisections > 40) {
    return fail(error,
                "max_bisections must be in [0, 40] (got " + std::to_string(max_bisections) + ")");
  }
  if (dense_limit < 1) {
    return fail(error, "dense_limit must be >= 1 (got " + std::to_string(dense_limit) + ")");
  }
  if (candidates < 1) {
    return fail(error, "candidates must be >= 1 (got " + std::to_string(candidates) + ")");
  }
  return true;
}

void BranchTrackingOptions::validate() const {
  std::string error;
  if (!IsValid(&error)) throw std::invalid_argument(error);
}

}  // namespace bladerow
