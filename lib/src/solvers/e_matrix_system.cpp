#include "bladerow/solvers/e_matrix_system.hpp"

#include "bladerow/operators/dft_matrix.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

EMatrixSystem assemble_e_matrix(const BladeRow& row, const AeroTable& table) {
  EMatrixSystem sys = detail::structural_system<EMatrixSystem>(row, table, "assemble_e_matrix");
  const int n = sys.blades;
  const int d = sys.dofs;
  sys.E = dft_matrix(n, d);              // eq. (4)
  sys.E_inv = dft_matrix_inverse(n, d);  // E^H / N
  sys.A = Eigen::MatrixXcd::Zero(n * d, n * d);
  sys.AD = Eigen::MatrixXcd::Zero(n * d, n);

  if (has_common_elastic_axis(row)) {
    // The paper: A = blockdiag(A_r), {AD}_R = AD_R in block R, about the common axis.
    const AeroTable at_axis = shift_elastic_axis(table, row.blades.front().a);
    for (int r = 0; r < n; ++r) {
      sys.A.block(r * d, r * d, d, d) = detail::restrict_block(at_axis.per_r[r].motion, row.dof);
      sys.AD.block(r * d, r, d, 1) = detail::restrict_vector(at_axis.per_r[r].wake, row.dof);
    }
  } else {
    // Per-blade axes (aero_table.hpp): loads about a_s from motions about a_t, written with
    // the 2-DOF E matrices: A = E^{-1} S E A_ref E^{-1} T E, {AD}_R = E^{-1} S E {AD_ref}_R,
    // then the kept DOF rows/columns (restriction commutes with E = F (x) I_d).
    const Eigen::MatrixXcd e2 = dft_matrix(n, 2);
    const Eigen::MatrixXcd e2_inv = dft_matrix_inverse(n, 2);
    Eigen::MatrixXcd s, t;
    detail::axis_transforms(row, table, s, t);
    Eigen::MatrixXcd a_ref = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
    Eigen::MatrixXcd ad_ref = Eigen::MatrixXcd::Zero(2 * n, n);
    for (int r = 0; r < n; ++r) {
      a_ref.block<2, 2>(2 * r, 2 * r) = table.per_r[r].motion;
      ad_ref.block<2, 1>(2 * r, r) = table.per_r[r].wake;
    }
    const Eigen::MatrixXcd se = e2_inv * s * e2;
    const Eigen::MatrixXcd a_full = se * a_ref * (e2_inv * t * e2);
    const Eigen::MatrixXcd ad_full = se * ad_ref;
    const std::vector<Eigen::Index> keep = detail::kept_indices(n, row.dof);
    sys.A = a_full(keep, keep);
    sys.AD = ad_full(keep, Eigen::all);
  }

  // Eq. (11): P = E^{-1} D E + E^{-1} G E A;  eq. (10): RHS = -E^{-1} G E {AD}.
  const Eigen::MatrixXcd e_inv_g_e = sys.E_inv * sys.G * sys.E;
  sys.P = sys.E_inv * sys.D * sys.E + e_inv_g_e * sys.A;
  sys.wake_rhs = -(e_inv_g_e * sys.AD);
  return sys;
}

}  // namespace bladerow
