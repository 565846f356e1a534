#include "bladerow/problem.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "facade/checks.hpp"

namespace bladerow {
namespace detail {

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

std::string band_error(const FrequencyBand& b) {
  if (!(b.omega_min > 0.0) || !std::isfinite(b.omega_min)) {
    return "problem.band.omega_min must be > 0 and finite (is " + number(b.omega_min) + ")";
  }
  if (!(b.omega_max >= b.omega_min) || !std::isfinite(b.omega_max)) {
    return "problem.band.omega_max must be >= omega_min and finite (is " + number(b.omega_max) +
           ")";
  }
  if (b.points < 1) {
    return "problem.band.points must be >= 1 (is " + std::to_string(b.points) + ")";
  }
  return {};
}

std::string row_and_source_error(const Problem& p) {
  try {
    p.row.validate();
  } catch (const std::invalid_argument& ex) {
    return std::string("problem.row: ") + ex.what();
  }
  if (p.aero.empty()) {
    return "problem.aero: no aerodynamic source (use AeroSource::whitehead or AeroSource::tables)";
  }
  return {};
}

std::string k_range_error(const FlutterRange& k) {
  if (!(k.k_min > 0.0) || !std::isfinite(k.k_min)) {
    return "problem.k_range.k_min must be > 0 and finite (is " + number(k.k_min) + ")";
  }
  if (!(k.k_max > k.k_min) || !std::isfinite(k.k_max)) {
    return "problem.k_range.k_max must be > k_min = " + number(k.k_min) + " and finite (is " +
           number(k.k_max) + ")";
  }
  if (k.points < 2) {
    return "problem.k_range.points must be >= 2 (is " + std::to_string(k.points) + ")";
  }
  return {};
}

}  // namespace detail

std::vector<double> FrequencyBand::ratios() const {
  const std::string error = detail::band_error(*this);
  if (!error.empty()) throw std::invalid_argument(error);
  std::vector<double> out(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    out[static_cast<std::size_t>(i)] =
        points == 1 ? omega_min : omega_min + (omega_max - omega_min) * i / (points - 1);
  }
  return out;
}

bool Problem::IsValid(std::string* error) const {
  std::string e = detail::row_and_source_error(*this);
  if (e.empty()) e = detail::k_range_error(k_range);
  if (e.empty()) e = detail::band_error(band);
  if (error != nullptr) *error = e;
  return e.empty();
}

}  // namespace bladerow
