#pragma once
// The per-blade structural matrices [D_s] and [G_s] of Kaza & Kielb 1981, eq. (11).
//
// Dividing eq. (7) of blade s by pi rho b^3 omega^2 (bending row) and pi rho b^4 omega^2
// (torsion row), with gamma = (omega0/omega)^2:
//   G_Kh gamma h/b   = mu (h/b + x_alpha alpha) + F_h                        (7)/(11)
//   G_Ka gamma alpha = mu (x_alpha h/b + r_alpha^2 alpha) + F_a
//   G_Kh = mu gamma_h^2 (1 + 2 i zeta_h),  G_Ka = mu r_alpha^2 gamma_alpha^2 (1 + 2 i zeta_alpha)
//   gamma_h = omega_h/omega0, gamma_alpha = omega_alpha/omega0,
// where (F_h, F_a) are the eq. (8) coefficient sums (lift row, moment row). Hence
//   gamma X_s = D_s X_s + G_s F_s,   X_s = (h_s/b, alpha_s),
//   G_s = diag(1/G_Kh, 1/G_Ka),
//   D_s = G_s mu [[1, x_alpha], [x_alpha, r_alpha^2]]
//       = mu [[1/G_Kh, x_alpha/G_Kh], [x_alpha/G_Ka, r_alpha^2/G_Ka]].
// TorsionOnly keeps the alpha row/column (D_s = mu r_alpha^2/G_Ka, G_s = 1/G_Ka), BendingOnly
// the h row/column (D_s = mu/G_Kh, G_s = 1/G_Kh).
#include <Eigen/Core>

#include "bladerow/structure/blade_properties.hpp"
#include "bladerow/structure/dof_model.hpp"

namespace bladerow {

struct SectionMatrices {
  Eigen::MatrixXcd D;  ///< [D_s], d x d (d = dofs_per_blade)
  Eigen::MatrixXcd G;  ///< [G_s], d x d, diagonal
};

/// [D_s], [G_s] of eq. (11) for one blade; omega0 > 0 is the row's reference frequency.
SectionMatrices section_matrices(const BladeProperties& blade, double omega0, DofModel dof);

}  // namespace bladerow
