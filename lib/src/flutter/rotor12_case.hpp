#pragma once
// Internal (tests and benchmarks only): NASA Rotor 12 as read from Kaza & Kielb 1981, table 1,
// in the reading issue 3 established (the only one that reproduces the paper's figures):
//   N = 56, mu = m/(pi rho b^2) = 258.5, s/c = 0.534 (the OCR's "b/c"),
//   stagger 34.4 deg between chord and cascade line = 55.6 deg in the aerodynamics' convention
//   (aero/cascade_geometry.hpp), a = 0, r_alpha = 0.5774 (0.7638 at a = +-0.5), c.g. at
//   mid-chord (x_alpha = -a), omega_h/omega_alpha = 0.357, omega0 = mean omega_alpha = 1.
// The same numbers are listed in examples/rotor12/flutter/README.md.
#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/flutter/flutter_sweep.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow::detail::rotor12 {

constexpr int kBlades = 56;
constexpr double kMu = 258.5;
constexpr double kGapChord = 0.534;
constexpr double kStaggerDeg = 55.6;
constexpr double kRAlphaMidChord = 0.5774;
constexpr double kOmegaHRatio = 0.357;

inline CascadeGeometry geometry() {
  CascadeGeometry g;
  g.gap_chord = kGapChord;
  g.stagger = kStaggerDeg * 3.14159265358979323846 / 180.0;
  return g;
}

/// One blade with elastic axis a (c.g. at mid-chord: x_alpha = -a, r_alpha^2 = 0.5774^2 + a^2),
/// bending frequency ratio omega_h/omega0 and damping zeta_h = zeta_alpha = zeta.
inline BladeProperties blade(double a = 0.0, double omega_h = kOmegaHRatio, double zeta = 0.0) {
  BladeProperties b;
  b.mu = kMu;
  b.r_alpha = kRAlphaMidChord;
  b.x_alpha = 0.0;
  b.a = 0.0;
  b.omega_h = omega_h;
  b.omega_alpha = 1.0;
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

}  // namespace bladerow::detail::rotor12
