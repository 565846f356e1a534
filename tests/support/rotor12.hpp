#pragma once
// NASA Rotor 12 (Kaza & Kielb 1981, table 1) for the tests and benchmarks, read from the shipped
// case examples/rotor12/fig04.toml (every Rotor-12 example has the same [row] and [blade]):
//   N = 56, mu = m/(pi rho b^2) = 258.5, s/c = 0.534 (the OCR's "b/c"),
//   stagger 34.4 deg between chord and cascade line = 55.6 deg in the aerodynamics' convention
//   (aero/cascade_geometry.hpp), a = 0, r_alpha = 0.5774 (0.7638 at a = +-0.5), c.g. at
//   mid-chord (x_alpha = -a), omega_h/omega_alpha = 0.357, omega0 = mean omega_alpha = 1.
// The reading of the table is issue 3's (examples/rotor12/README.md).
#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/flutter_sweep.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "support/example_case.hpp"

namespace bladerow::test::rotor12 {

/// The shipped base case (read once).
inline const ExampleCase& base_case() {
  static const ExampleCase c("rotor12/fig04.toml");
  return c;
}

inline const int kBlades = base_case().integer("row.blades");
inline const double kOmegaHRatio = base_case().number("blade.omega_h");

inline CascadeGeometry geometry() {
  return base_case().geometry();
}

/// One blade with elastic axis a (c.g. at mid-chord: x_alpha = -a, r_alpha^2 = 0.5774^2 + a^2,
/// flutter_sweep.hpp's move_elastic_axis), bending frequency ratio omega_h/omega0 and damping
/// zeta_h = zeta_alpha = zeta.
inline BladeProperties blade(double a = 0.0, double omega_h = kOmegaHRatio, double zeta = 0.0) {
  BladeProperties b = base_case().blade();
  b.omega_h = omega_h;
  b.zeta_h = zeta;
  b.zeta_alpha = zeta;
  return move_elastic_axis(b, a);
}

/// The tuned row; add alternating torsional-frequency mistuning with
/// parameter_row_factory(row, SweptParameter::AlternatingMistuning).
inline BladeRow row(DofModel dof, double a = 0.0, double omega_h = kOmegaHRatio,
                    double zeta = 0.0) {
  return make_tuned_row(kBlades, blade(a, omega_h, zeta), dof);
}

/// Whitehead's tables of the row about a = 0, one cache for the whole test program (tables about
/// one axis serve every elastic axis, aero_cache.hpp).
inline AeroCache& aero() {
  static AeroCache cache(geometry(), kBlades, 0.0);
  return cache;
}

}  // namespace bladerow::test::rotor12
