#include "bladerow/flutter/root_locus.hpp"

#include <cmath>
#include <stdexcept>

#include "flutter/tracker.hpp"
#include "structure/validation.hpp"

namespace bladerow {

bool RootLocusOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = "RootLocusOptions: " + message;
    return false;
  };
  using detail::format_value;
  if (!std::isfinite(k_min) || !(k_min > 0.0)) {
    return fail("k_min must be finite and > 0 (got " + format_value(k_min) + ")");
  }
  if (!std::isfinite(k_max) || !(k_max > k_min)) {
    return fail("k_max must be finite and > k_min = " + format_value(k_min) + " (got " +
                format_value(k_max) + ")");
  }
  if (k_points < 2) return fail("k_points must be >= 2 (got " + std::to_string(k_points) + ")");
  for (const double b : breakpoints) {
    if (!std::isfinite(b)) return fail("breakpoints must be finite (got " + format_value(b) + ")");
  }
  if (!eigen.solve) return fail("eigen.solve is empty (use make_eigen_strategy)");
  std::string tracking_error;
  if (!tracking.IsValid(&tracking_error)) return fail("tracking: " + tracking_error);
  return true;
}

void RootLocusOptions::validate() const {
  std::string error;
  if (!IsValid(&error)) throw std::invalid_argument(error);
}

namespace {
std::vector<double> branch_series(const RootLocus& locus, int branch, const char* where,
                                  double (*value)(const BranchPoint&, double k)) {
  if (branch < 0 || branch >= locus.branches) {
    throw std::invalid_argument(std::string("RootLocus::") + where + ": branch must be in [0, " +
                                std::to_string(locus.branches) + ") (got " +
                                std::to_string(branch) + ")");
  }
  std::vector<double> out;
  out.reserve(locus.k.size());
  for (std::size_t i = 0; i < locus.k.size(); ++i) {
    out.push_back(value(locus.points[i][static_cast<std::size_t>(branch)], locus.k[i]));
  }
  return out;
}
}  // namespace

std::vector<double> RootLocus::mu_bar(int branch) const {
  return branch_series(*this, branch, "mu_bar",
                       [](const BranchPoint& p, double) { return p.frequency.mu_bar; });
}

std::vector<double> RootLocus::nu_bar(int branch) const {
  return branch_series(*this, branch, "nu_bar",
                       [](const BranchPoint& p, double) { return p.frequency.nu_bar; });
}

std::vector<double> RootLocus::speed(int branch) const {
  return branch_series(*this, branch, "speed",
                       [](const BranchPoint& p, double k) { return p.frequency.nu_bar / k; });
}

RootLocus compute_root_locus(const BladeRow& row, AeroCache& aero,
                             const RootLocusOptions& options) {
  options.validate();
  row.validate();
  detail::SolveCounters counters;
  const auto model = detail::make_spectral_model(row, options.eigen);
  return detail::trace_locus(*model, aero, options, nullptr, counters).locus;
}

}  // namespace bladerow
