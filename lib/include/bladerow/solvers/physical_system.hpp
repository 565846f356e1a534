#pragma once
// The blade-coordinate form of eq. (10): with X = E Y (eq. 3),
//   (D + G A_phys) X - gamma X = -G F_wake                                     (10')
//   A_phys = E A E^{-1}: block-circulant, block (s, t) = (1/N) sum_r A_r e^{i beta_r (s - t)}
//   (operators/block_circulant_dense.hpp), the influence of blade t's motion on blade s,
//   F_wake,s = AD_R e^{i beta_R s} q_R for excitation in engine order R.
// D and G are the block-diagonal mistuned structure (section_matrices.hpp). Elastic axes that
// differ between blades: block (s, t) becomes S(d_s) C_{s-t} T(d_t) and F_wake,s gets S(d_s)
// (aero_table.hpp), d_s = a_s - a_ref. Single-DOF models keep the alpha (or h) rows/columns.
#include <Eigen/Core>

#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

struct PhysicalSystem {
  int blades = 0;             ///< N
  int dofs = 0;               ///< d
  Eigen::MatrixXcd D;         ///< block-diagonal, eq. (11)
  Eigen::MatrixXcd G;         ///< diagonal, eq. (11)
  Eigen::MatrixXcd A_phys;    ///< block-circulant aerodynamic matrix (for a common axis)
  Eigen::MatrixXcd F_wake;    ///< (N d) x N: column R is F_wake for unit w/V in engine order R
  Eigen::MatrixXcd H;         ///< D + G A_phys
  Eigen::MatrixXcd wake_rhs;  ///< (N d) x N: column R is -G F_wake,R
};

/// Validates `row` and `table` (table.size() must equal row.size()) and assembles (10').
PhysicalSystem assemble_physical(const BladeRow& row, const AeroTable& table);

}  // namespace bladerow
