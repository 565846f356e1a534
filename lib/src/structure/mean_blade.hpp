#pragma once
// Internal: the field-wise mean of a row's blades (every field of BladeProperties averaged over
// the N blades, summed in slot order): the tuned reference blade of the fast solvers' tuned
// symbol and of the arrangement's response amplification.
#include "bladerow/structure/blade_row.hpp"

namespace bladerow::detail {

inline BladeProperties mean_blade(const BladeRow& row) {
  BladeProperties m{0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& b : row.blades) {
    m.mu += b.mu;
    m.r_alpha += b.r_alpha;
    m.x_alpha += b.x_alpha;
    m.a += b.a;
    m.omega_h += b.omega_h;
    m.omega_alpha += b.omega_alpha;
    m.zeta_h += b.zeta_h;
    m.zeta_alpha += b.zeta_alpha;
  }
  const double n = static_cast<double>(row.size());
  m.mu /= n;
  m.r_alpha /= n;
  m.x_alpha /= n;
  m.a /= n;
  m.omega_h /= n;
  m.omega_alpha /= n;
  m.zeta_h /= n;
  m.zeta_alpha /= n;
  return m;
}

}  // namespace bladerow::detail
