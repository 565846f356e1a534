#include "bladerow/flutter/k_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "flutter/breakpoint_rules.hpp"
#include "structure/validation.hpp"

namespace bladerow {

std::string ToString(KSpacing spacing) {
  switch (spacing) {
    case KSpacing::Logarithmic:
      return "logarithmic";
    case KSpacing::Linear:
      return "linear";
  }
  throw std::invalid_argument("ToString(KSpacing): unknown value");
}

KSpacing KSpacingFromString(const std::string& name) {
  if (name == "logarithmic" || name == "log") return KSpacing::Logarithmic;
  if (name == "linear") return KSpacing::Linear;
  throw std::invalid_argument("KSpacing: '" + name + "' is not one of logarithmic, linear");
}

std::vector<double> make_k_grid(double k_min, double k_max, int points, KSpacing spacing) {
  detail::require_positive("make_k_grid: ", "k_min", k_min);
  detail::require_positive("make_k_grid: ", "k_max", k_max);
  if (!(k_max > k_min)) {
    throw std::invalid_argument(
        "make_k_grid: k_max must be > k_min (got k_min = " + detail::format_value(k_min) +
        ", k_max = " + detail::format_value(k_max) + ")");
  }
  if (points < 2) {
    throw std::invalid_argument("make_k_grid: points must be >= 2 (got " + std::to_string(points) +
                                ")");
  }
  std::vector<double> k(static_cast<std::size_t>(points));
  const double n = static_cast<double>(points - 1);
  for (int i = 0; i < points; ++i) {
    const double t = static_cast<double>(i) / n;
    k[i] = spacing == KSpacing::Logarithmic
               ? std::exp(std::log(k_min) + t * (std::log(k_max) - std::log(k_min)))
               : k_min + t * (k_max - k_min);
  }
  k.front() = k_min;
  k.back() = k_max;
  return k;
}

std::vector<double> make_k_grid(double k_min, double k_max, int points, KSpacing spacing,
                                const std::vector<double>& breakpoints) {
  std::vector<double> k = make_k_grid(k_min, k_max, points, spacing);
  if (breakpoints.empty()) return k;
  for (const double b : breakpoints) {
    if (!std::isfinite(b)) {
      throw std::invalid_argument("make_k_grid: breakpoints must be finite (got " +
                                  detail::format_value(b) + ")");
    }
    if (!(b > k_min && b < k_max)) continue;
    const double x = detail::point_beside(b);
    if (x > k_min && x < k_max) k.push_back(x);
  }
  std::sort(k.begin(), k.end());
  std::vector<double> out;
  out.reserve(k.size());
  for (const double x : k) {
    if (out.empty() || x - out.back() > 1e-12 * x) out.push_back(x);
  }
  out.back() = k_max;
  return out;
}

double k_midpoint(double k_lo, double k_hi, KSpacing spacing) {
  return spacing == KSpacing::Logarithmic ? std::sqrt(k_lo * k_hi) : 0.5 * (k_lo + k_hi);
}

}  // namespace bladerow
