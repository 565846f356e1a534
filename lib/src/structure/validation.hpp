#pragma once
// Internal helpers for argument checking: every message names the quantity, the admissible
// range and the value received, e.g. "mu must be finite and > 0 (got -1)".
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace bladerow::detail {

/// Formats a double with enough digits to identify it.
inline std::string format_value(double value) {
  std::ostringstream os;
  os.precision(17);
  os << value;
  return os.str();
}

[[noreturn]] inline void throw_invalid(const std::string& where, const std::string& what,
                                       double value) {
  throw std::invalid_argument(where + what + " (got " + format_value(value) + ")");
}

inline void require_positive(const std::string& where, const char* name, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw_invalid(where, std::string(name) + " must be finite and > 0", value);
  }
}

inline void require_non_negative(const std::string& where, const char* name, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    throw_invalid(where, std::string(name) + " must be finite and >= 0", value);
  }
}

inline void require_finite(const std::string& where, const char* name, double value) {
  if (!std::isfinite(value)) throw_invalid(where, std::string(name) + " must be finite", value);
}

}  // namespace bladerow::detail
