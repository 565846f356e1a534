#pragma once
// Internal: the stiffness terms of one section (eq. 7, 11) shared by section_matrices()
// (structure/section_matrices.hpp) and impedance_blocks() (fast/row_impedance.hpp).
#include <complex>
#include <string>

#include "bladerow/structure/blade_properties.hpp"
#include "structure/validation.hpp"

namespace bladerow::detail {

struct SectionStiffness {
  double r2;                  ///< r_alpha^2
  std::complex<double> g_kh;  ///< mu gamma_h^2 (1 + 2 i zeta_h)
  std::complex<double> g_ka;  ///< mu r_alpha^2 gamma_alpha^2 (1 + 2 i zeta_alpha)
};

/// blade.validate() and omega0 > 0 (messages start with `where`), then the terms with
/// gamma = omega / omega0 (eq. 11).
inline SectionStiffness section_stiffness(const BladeProperties& blade, double omega0,
                                          const std::string& where) {
  blade.validate();
  require_positive(where, "omega0", omega0);
  using cd = std::complex<double>;
  const double gamma_h = blade.omega_h / omega0;
  const double gamma_alpha = blade.omega_alpha / omega0;
  const double r2 = blade.r_alpha * blade.r_alpha;
  return {r2, blade.mu * gamma_h * gamma_h * cd(1.0, 2.0 * blade.zeta_h),
          blade.mu * r2 * gamma_alpha * gamma_alpha * cd(1.0, 2.0 * blade.zeta_alpha)};
}

}  // namespace bladerow::detail
