#pragma once
// detail: the quadrature of the near-upstream region [X, -1] of the upstream functional U.
//
// U_reg[p] = int_{-inf}^{-1} e^{ikx} v_reg(x) dx is split at X = -1 - L: composite 16-point
// Gauss-Legendre on [X, -1] (this rule), the exponential series of the row beyond
// (RowKernel::far_upstream_block). The far series wants L ~ s/cos(xi) (each term e^{-2 pi}
// smaller than the last); for very wide gaps L is balanced against the oscillations of
// e^{ikx}: L = min(s/cos xi, max(4, 3 sqrt(s/(k cos xi)))). Panels are no longer than the
// normal gap s cos(xi) (the kernel's analyticity), 6/k (the oscillation) and 2.
#include <vector>

namespace bladerow::detail {

struct UpstreamRule {
  double X = -1.0;        ///< left end of the near region, X = -1 - L
  int panels = 0;         ///< Gauss-Legendre panels of 16 nodes on [X, -1]
  std::vector<double> x;  ///< nodes, 16 per panel
  std::vector<double> w;  ///< weights (without the factor e^{ikx})
  int size() const { return static_cast<int>(x.size()); }
};

/// The rule for one k (gap in semichords, stagger in rad, k > 0).
UpstreamRule upstream_rule(double gap_semichords, double stagger, double k);

/// One rule for every k in [k_min, k_max]: the longest near region (that of k_min) cut into
/// the shortest panels (those of k_max); at least as accurate as upstream_rule(k) there.
UpstreamRule upstream_rule(double gap_semichords, double stagger, double k_min, double k_max);

/// The number of nodes upstream_rule(gap, stagger, k_min, k_max) would have, computed without
/// building it (as a double: no integer overflow for inputs outside the admissible domain,
/// admissible_domain.hpp). k_min = k_max for the one-k rule.
double upstream_rule_nodes(double gap_semichords, double stagger, double k_min, double k_max);

}  // namespace bladerow::detail
