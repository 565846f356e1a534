#include "aero/upstream_rule.hpp"

#include <algorithm>
#include <cmath>

#include "aero/gauss_legendre.hpp"

namespace bladerow::detail {

namespace {

double near_length(double s, double c, double k) {
  return std::min(s / c, std::max(4.0, 3.0 * std::sqrt(s / (k * c))));
}

double panel_length(double s, double c, double k) {
  return std::min({s * c, 6.0 / k, 2.0});
}

UpstreamRule make_rule(double L, double panel) {
  UpstreamRule r;
  r.X = -1.0 - L;
  r.panels = static_cast<int>(std::ceil(L / panel));
  const double h = L / r.panels;
  const QuadratureRule& gl = gauss_legendre(16);
  r.x.resize(16 * r.panels);
  r.w.resize(16 * r.panels);
  for (int p = 0; p < r.panels; ++p) {
    for (int i = 0; i < 16; ++i) {
      r.x[16 * p + i] = r.X + h * (p + 0.5 * (gl.nodes[i] + 1.0));
      r.w[16 * p + i] = 0.5 * h * gl.weights[i];
    }
  }
  return r;
}

}  // namespace

double upstream_rule_nodes(double gap_semichords, double stagger, double k_min, double k_max) {
  const double c = std::cos(stagger);
  return 16.0 *
         std::ceil(near_length(gap_semichords, c, k_min) / panel_length(gap_semichords, c, k_max));
}

UpstreamRule upstream_rule(double gap_semichords, double stagger, double k) {
  const double c = std::cos(stagger);
  return make_rule(near_length(gap_semichords, c, k), panel_length(gap_semichords, c, k));
}

UpstreamRule upstream_rule(double gap_semichords, double stagger, double k_min, double k_max) {
  const double c = std::cos(stagger);
  return make_rule(near_length(gap_semichords, c, k_min), panel_length(gap_semichords, c, k_max));
}

}  // namespace bladerow::detail
