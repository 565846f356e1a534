#pragma once
// Rows of the façade tests: Rotor-12 blades (tests/support/rotor12.hpp) with random,
// alternating or rogue omega_alpha mistuning, and the dense references' direct tables
// (cascade_coefficients_all, not the façade's AeroSource).
#include <cstdint>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/bladerow.hpp"
#include "support/rotor12.hpp"

namespace bladerow::facade_test {

namespace r12 = test::rotor12;

inline BladeRow random_row(int n, DofModel dof, double zeta, double sigma = 0.01,
                           std::uint64_t seed = 7) {
  const BladeRow tuned = make_tuned_row(n, r12::blade(0.0, r12::kOmegaHRatio, zeta), dof);
  return apply_deviations(tuned, BladeField::OmegaAlpha, random_normal_deviations(n, sigma, seed));
}

inline BladeRow alternating_row(int n, DofModel dof, double zeta, double delta = 0.02) {
  const BladeRow tuned = make_tuned_row(n, r12::blade(0.0, r12::kOmegaHRatio, zeta), dof);
  return apply_deviations(tuned, BladeField::OmegaAlpha, alternating_deviations(n, delta));
}

inline BladeRow rogue_row(int n, DofModel dof, double zeta, double delta = 0.03) {
  const BladeRow tuned = make_tuned_row(n, r12::blade(0.0, r12::kOmegaHRatio, zeta), dof);
  return apply_deviations(tuned, BladeField::OmegaAlpha, rogue_blade_deviations(n, 1, delta));
}

inline Problem rotor12_problem(BladeRow row) {
  return {std::move(row), AeroSource::whitehead(r12::geometry())};
}

/// The direct Whitehead table at k about axis 0 (the reference paths' input).
inline AeroTable direct_table(int n, double k) {
  AeroTable t;
  t.elastic_axis = 0.0;
  t.per_r = cascade_coefficients_all(r12::geometry(), k, n, 0.0);
  return t;
}

}  // namespace bladerow::facade_test
