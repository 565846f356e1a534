#pragma once
// One blade of a row: the typical section of Kaza & Kielb 1981, fig. 2 and eq. (7), (11).
//
// Conventions (used by every solver):
//  * h is bending, positive DOWN, made nondimensional as h/b (b the semichord);
//    alpha is torsion about the elastic axis, positive nose UP (aero/coefficients.hpp).
//  * mu = m / (pi rho b^2) (eq. 11's definition; the nomenclature's m/(rho b^2) is a misprint).
//  * r_alpha = sqrt(I_alpha / (m b^2)), radius of gyration about the elastic axis, in b.
//  * x_alpha = S_alpha / (m b), static unbalance, positive when the c.g. is AFT of the axis.
//  * a = elastic axis, semichords aft of mid-chord.
//  * omega_h = sqrt(K_h/m), omega_alpha = sqrt(K_alpha/I_alpha): uncoupled natural frequencies
//    in any unit common to the whole row; the solvers only use gamma_h = omega_h/omega0 and
//    gamma_alpha = omega_alpha/omega0, omega0 from BladeRow (blade_row.hpp).
//  * zeta_h, zeta_alpha: structural damping ratios; stiffness K (1 + 2 i zeta) (eq. 7),
//    logarithmic decrement delta = 2 pi zeta.
namespace bladerow {

struct BladeProperties {
  double mu = 1.0;           ///< mass ratio m/(pi rho b^2), > 0
  double r_alpha = 0.5;      ///< radius of gyration about the elastic axis [b], > 0
  double x_alpha = 0.0;      ///< static unbalance [b], c.g. aft of axis positive, x^2 < r^2
  double a = 0.0;            ///< elastic axis [b aft of mid-chord], finite
  double omega_h = 1.0;      ///< uncoupled bending frequency, > 0
  double omega_alpha = 1.0;  ///< uncoupled torsional frequency, > 0
  double zeta_h = 0.0;       ///< bending structural damping ratio, >= 0
  double zeta_alpha = 0.0;   ///< torsional structural damping ratio, >= 0

  /// Throws std::invalid_argument naming the field, the admissible range and the value.
  /// Also requires r_alpha^2 > x_alpha^2 (positive-definite section mass matrix).
  void validate() const;
};

/// Field-by-field exact equality (what "tuned" means).
bool operator==(const BladeProperties& lhs, const BladeProperties& rhs);
inline bool operator!=(const BladeProperties& lhs, const BladeProperties& rhs) {
  return !(lhs == rhs);
}

/// Blade with its elastic axis moved to `a`, the c.g. (at a + x_alpha, semichords aft of
/// mid-chord) and the radius of gyration about the c.g. unchanged (parallel-axis theorem):
///   x_alpha' = x_alpha + a_old - a,   r_alpha'^2 = r_alpha^2 - x_alpha^2 + x_alpha'^2.
/// Rotor 12 (c.g. at mid-chord): r_alpha 0.5774 at a = 0 gives 0.7638 at a = +-0.5 (table 1).
/// Frequencies and damping are kept. Throws std::invalid_argument for a non-finite `a`
/// or a blade that fails validate() after the move.
BladeProperties move_elastic_axis(const BladeProperties& blade, double a);

}  // namespace bladerow
