#include "bladerow/solvers/aero_table.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "structure/validation.hpp"

namespace bladerow {

namespace {
bool finite(std::complex<double> z) {
  return std::isfinite(z.real()) && std::isfinite(z.imag());
}
}  // namespace

void AeroTable::validate() const {
  if (per_r.empty()) throw std::invalid_argument("AeroTable: per_r must not be empty");
  detail::require_finite("AeroTable: ", "elastic_axis", elastic_axis);
  static const char* const kMotion[2][2] = {{"l_hh", "l_ha"}, {"l_ah", "l_aa"}};
  static const char* const kWake[2] = {"l_wh", "l_wa"};
  for (std::size_t r = 0; r < per_r.size(); ++r) {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        if (!finite(per_r[r].motion(i, j))) {
          throw std::invalid_argument("AeroTable: r = " + std::to_string(r) + ": " + kMotion[i][j] +
                                      " is not finite");
        }
      }
      if (!finite(per_r[r].wake(i))) {
        throw std::invalid_argument("AeroTable: r = " + std::to_string(r) + ": " + kWake[i] +
                                    " is not finite");
      }
    }
  }
}

Eigen::Matrix2d motion_axis_transform(double d) {
  Eigen::Matrix2d t;
  t << 1.0, -d, 0.0, 1.0;  // h_ref/b = h_a/b - d alpha
  return t;
}

Eigen::Matrix2d load_axis_transform(double d) {
  Eigen::Matrix2d s;
  s << 1.0, 0.0, -d, 1.0;  // m_a = m_ref - d l
  return s;
}

AeroCoefficients shift_elastic_axis(const AeroCoefficients& coefficients, double from_a,
                                    double to_a) {
  detail::require_finite("shift_elastic_axis: ", "from_a", from_a);
  detail::require_finite("shift_elastic_axis: ", "to_a", to_a);
  const double d = to_a - from_a;
  const Eigen::Matrix2cd s = load_axis_transform(d).cast<std::complex<double>>();
  const Eigen::Matrix2cd t = motion_axis_transform(d).cast<std::complex<double>>();
  AeroCoefficients out;
  out.motion = s * coefficients.motion * t;  // A(a) = S(d) A(a_ref) T(d)
  out.wake = s * coefficients.wake;          // AD(a) = S(d) AD(a_ref)
  return out;
}

AeroTable shift_elastic_axis(const AeroTable& table, double to_a) {
  AeroTable out;
  out.elastic_axis = to_a;
  out.per_r.reserve(table.per_r.size());
  for (const auto& c : table.per_r) {
    out.per_r.push_back(shift_elastic_axis(c, table.elastic_axis, to_a));
  }
  return out;
}

}  // namespace bladerow
