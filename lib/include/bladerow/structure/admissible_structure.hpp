#pragma once
// The admissible domain of the structural inputs: the blade properties (blade_properties.hpp)
// and the row's reference frequency omega0 (blade_row.hpp), where every solver of this library
// (the tuned, E-matrix and physical eigen-solves, the fast paths, the forced response) returns
// finite, accurate results. BladeRow::validate() checks it, so every solver that takes a row
// rejects what is outside with the field, the blade and the range; the command-line tool calls
// the same functions (apps/case_schema.cpp) so that `bladerow validate` rejects up front what
// `bladerow run` would reject. The aerodynamic inputs (k, geometry, the axis a) have their own
// domain: aero/admissible_domain.hpp.
//
// The ranges, and why (the eigenvalue is gamma = (omega0/omega)^2, eq. 12; the matrices hold
// mu, mu r_alpha^2, mu x_alpha, and mu gamma_{h,alpha}^2 (1 + 2 i zeta), gamma_i = omega_i/omega0):
//
//   mu (mass ratio)                         [1e-2, 1e8]
//       Outside, the aerodynamic and the structural parts differ by more than ~1e10 and the
//       dense eigen-solvers lose the aerodynamic damping (mu = 1e300: the tuned eigen-solve
//       fails). Blades: ~10 .. 1e4 (Rotor 12: 258.5).
//   r_alpha (radius of gyration, b)         [1e-3, 1e3]
//   x_alpha (static unbalance, b)           |x_alpha| <= 1e3 and r_alpha^2 - x_alpha^2 >=
//                                           1e-8 r_alpha^2 (the section mass matrix is
//                                           positive definite with a condition number <= 1e8)
//   omega_h, omega_alpha, omega0            finite, in [1e-100, 1e100] (any unit common to the
//                                           row: only the ratios enter the solvers)
//   gamma_h = omega_h/omega0,               [1e-3, 1e3]: the eigenvalues gamma span <= 1e12;
//   gamma_alpha = omega_alpha/omega0        beyond, the dense solvers return non-finite or
//                                           failed eigenpairs (omega0 = 1e-300: "frequency_from_
//                                           gamma: gamma must be finite and non-zero")
//   zeta_h, zeta_alpha (damping ratios)     [0, 10] (a damping ratio of 10 is 20 times the
//                                           critical damping; beyond, the stiffness matrix is
//                                           dominated by its imaginary part)
//   forcing frequency omega/omega0          [1e-3, 1e3] (the eigenvalue scale above; omega/omega0
//   (forced response)                       = 1e-300: gamma = inf, a singular system)
//   wake amplitude w/V                      [1e-100, 1e100] (the response is linear in it)
//   the elastic axis a                      aero/admissible_domain.hpp (|a| <= 100)
//   blades N                                [2, 2^20]: structure needs N >= 2; the aerodynamic
//                                           tables hold at most 2^20 phase angles
// The unit tests (tests/structure/test_admissible_structure.cpp) check each bound from both
// sides; tests/cli/test_cli_property.cpp draws values across them through the tool.
#include <string>

#include "bladerow/aero/admissible_domain.hpp"
#include "bladerow/structure/blade_properties.hpp"

namespace bladerow {

struct BladeRow;

/// The bounds above, as numbers (one place; the tool prints them).
struct StructureDomain {
  static constexpr double mu_min = 1e-2;
  static constexpr double mu_max = 1e8;
  static constexpr double r_alpha_min = 1e-3;
  static constexpr double r_alpha_max = 1e3;
  static constexpr double x_alpha_max = 1e3;          ///< |x_alpha|
  static constexpr double mass_matrix_margin = 1e-8;  ///< (r^2 - x^2) / r^2 >=
  static constexpr double frequency_min = 1e-100;     ///< omega_h, omega_alpha, omega0
  static constexpr double frequency_max = 1e100;
  static constexpr double frequency_ratio_min = 1e-3;  ///< omega_i / omega0
  static constexpr double frequency_ratio_max = 1e3;
  static constexpr double zeta_max = 10.0;
  static constexpr double forcing_ratio_min = 1e-3;  ///< omega/omega0 of a forced response
  static constexpr double forcing_ratio_max = 1e3;
  static constexpr double wake_amplitude_min = 1e-100;
  static constexpr double wake_amplitude_max = 1e100;
  static constexpr int blades_min = 2;
  static constexpr int blades_max = 1 << 20;
};

/// One blade on its own (everything but the frequency ratios). `field` is the BladeProperties
/// member name ("mu", "r_alpha", ...); value the offending value.
DomainCheck check_blade_domain(const BladeProperties& blade);

/// One blade of a row whose reference frequency is omega0: check_blade_domain, then
/// omega_h/omega0 and omega_alpha/omega0 (field "omega_h" / "omega_alpha", value the ratio).
DomainCheck check_blade_domain(const BladeProperties& blade, double omega0);

/// The row's reference frequency omega0 (field "omega0").
DomainCheck check_reference_frequency_domain(double omega0);

/// A forced response's frequency omega/omega0 (field "omega") and wake amplitude w/V (field
/// "wake_amplitude").
DomainCheck check_forcing_frequency_domain(double omega_ratio);
DomainCheck check_wake_amplitude_domain(double amplitude);

/// The number of blades of a row (field "blades").
DomainCheck check_row_blades_domain(long blades);

/// The whole row: N, omega0 (set or the mean of omega_alpha) and every blade; the message of a
/// blade's problem starts with "blade S: ". `blade` (if not null) receives the offending
/// blade's index, -1 for a row-level problem.
DomainCheck check_row_domain(const BladeRow& row, int* blade = nullptr);

}  // namespace bladerow
