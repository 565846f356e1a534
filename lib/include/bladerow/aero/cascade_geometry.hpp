#pragma once
// Geometry of an infinite cascade of flat-plate airfoils (Whitehead 1960; Kaza & Kielb 1981, fig.
// 1).
//
// Conventions, used everywhere in bladerow:
//  * Lengths are in semichords b (chord c = 2b). The reference blade (blade 0) occupies
//    x in [-1, 1]; x runs along the chord, downstream; y is normal to the chord, on the side of
//    positive lift. The undisturbed flow V is along +x (flat plates at zero incidence).
//  * Blade n+1 sits at s * (sin(stagger), cos(stagger)) from blade n, s the gap (blade spacing).
//    So `stagger` is the angle between the chord and the axial direction (the normal to the
//    cascade line); stagger = 0 is an unstaggered cascade, |stagger| < 90 deg.
//    NASA Rotor 12's "34.4 deg" (paper table 1) is the angle between chord and cascade line,
//    i.e. stagger = 90 - 34.4 = 55.6 deg here.
//  * Blade n moves e^{i n beta} times blade 0 (blade n+1 leads blade n by the interblade phase
//    angle beta); time dependence e^{i omega t}.
#include <string>

namespace bladerow {

struct CascadeGeometry {
  double gap_chord = 1.0;  ///< s/c, gap over chord, > 0
  double stagger = 0.0;    ///< stagger angle [rad], |stagger| < pi/2

  /// Throws std::invalid_argument naming the offending field if not finite / out of range.
  void validate() const;
};

}  // namespace bladerow
