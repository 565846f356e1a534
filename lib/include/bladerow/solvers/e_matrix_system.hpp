#pragma once
// Kaza & Kielb 1981, eq. (10)-(11), assembled literally as dense matrices.
//
// Per blade (section_matrices.hpp): gamma X_s = D_s X_s + G_s F_s, with the aerodynamic loads
// of eq. (8) on blade s
//   F_s = sum_r [A_r Y_r + AD_r q_r] e^{i beta_r s},   beta_r = 2 pi r / N,
// Y_r the travelling-wave amplitudes of eq. (2) and q_r the wake amplitude (w/V) in engine
// order r. Stacking the blades, F = E (A Y + {AD}) and X = E Y (eq. 3-4), so
//   [P - I gamma] {Y} = -E^{-1} G E {AD}                                      (10)
//   P = E^{-1} D E + E^{-1} G E A                                              (11)
//   D = blockdiag(D_s), G = blockdiag(G_s), A = blockdiag(A_r)                 (11)
// For excitation in engine order R alone, {AD} is zero except block R = AD_R q_R (sec. IV.C).
//
// Elastic axis: when every blade has the same axis a, the table is moved to a
// (aero_table.hpp) and A = blockdiag(A_r(a)) exactly as in the paper. When the axes differ,
// A is the travelling-wave image E^{-1} A_phys E of the physical aerodynamic matrix with
// blocks S(d_s) C_{s-t} T(d_t) (aero_table.hpp), which is not block-diagonal, and {AD}_R is
// E^{-1} (S(d_s) AD_R e^{i beta_R s})_s; eq. (10)-(11) are then used unchanged.
// TorsionOnly / BendingOnly keep the alpha (resp. h) rows and columns of every 2x2 block.
#include <Eigen/Core>

#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

struct EMatrixSystem {
  int blades = 0;             ///< N
  int dofs = 0;               ///< d, degrees of freedom per blade
  Eigen::MatrixXcd E;         ///< eq. (4), (N d) x (N d)
  Eigen::MatrixXcd E_inv;     ///< E^{-1} = E^H / N
  Eigen::MatrixXcd D;         ///< eq. (11), block-diagonal
  Eigen::MatrixXcd G;         ///< eq. (11), diagonal
  Eigen::MatrixXcd A;         ///< eq. (11), blockdiag(A_r) for a common elastic axis
  Eigen::MatrixXcd AD;        ///< (N d) x N: column R is {AD} for unit w/V in engine order R
  Eigen::MatrixXcd P;         ///< eq. (11)
  Eigen::MatrixXcd wake_rhs;  ///< (N d) x N: column R is -E^{-1} G E {AD}_R (eq. 10)
};

/// Validates `row` and `table` (table.size() must equal row.size()) and assembles eq. (10)-(11).
EMatrixSystem assemble_e_matrix(const BladeRow& row, const AeroTable& table);

}  // namespace bladerow
