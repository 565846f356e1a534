#include "bladerow/solvers/physical_system.hpp"

#include "bladerow/operators/block_circulant_dense.hpp"
#include "bladerow/operators/dft_matrix.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

PhysicalSystem assemble_physical(const BladeRow& row, const AeroTable& table) {
  PhysicalSystem sys = detail::structural_system<PhysicalSystem>(row, table, "assemble_physical");
  const int n = sys.blades;
  const int d = sys.dofs;
  sys.F_wake = Eigen::MatrixXcd::Zero(n * d, n);

  if (has_common_elastic_axis(row)) {
    // A_phys: block (s, t) = (1/N) sum_r A_r e^{i beta_r (s - t)} (inverse DFT of the A_r).
    const AeroTable at_axis = shift_elastic_axis(table, row.blades.front().a);
    std::vector<Eigen::MatrixXcd> symbol;
    symbol.reserve(static_cast<std::size_t>(n));
    for (const auto& c : at_axis.per_r) symbol.push_back(detail::restrict_block(c.motion, row.dof));
    sys.A_phys = dense_block_circulant(symbol);
    // F_wake,s = AD_R e^{i beta_R s} for engine order R.
    for (int r = 0; r < n; ++r) {
      const Eigen::VectorXcd ad = detail::restrict_vector(at_axis.per_r[r].wake, row.dof);
      for (int s = 0; s < n; ++s) sys.F_wake.block(s * d, r, d, 1) = ad * dft_phase(s, r, n);
    }
  } else {
    // Per-blade axes: block (s, t) = S(d_s) C_{s-t} T(d_t), F_wake,s = S(d_s) AD_R e^{i beta_R s},
    // with the 2x2 influence blocks C_m of the reference-axis table, then the kept DOFs.
    std::vector<Eigen::MatrixXcd> symbol;
    symbol.reserve(static_cast<std::size_t>(n));
    for (const auto& c : table.per_r) symbol.push_back(c.motion);
    const std::vector<Eigen::MatrixXcd> c = block_circulant_columns(symbol);
    Eigen::MatrixXcd a_full(2 * n, 2 * n);
    Eigen::MatrixXcd f_full(2 * n, n);
    for (int s = 0; s < n; ++s) {
      const Eigen::Matrix2cd s_s =
          load_axis_transform(row.blades[s].a - table.elastic_axis).cast<std::complex<double>>();
      for (int t = 0; t < n; ++t) {
        const Eigen::Matrix2cd t_t = motion_axis_transform(row.blades[t].a - table.elastic_axis)
                                         .cast<std::complex<double>>();
        a_full.block<2, 2>(2 * s, 2 * t) = s_s * c[((s - t) % n + n) % n] * t_t;
      }
      for (int r = 0; r < n; ++r) {
        f_full.block<2, 1>(2 * s, r) = s_s * table.per_r[r].wake * dft_phase(s, r, n);
      }
    }
    const std::vector<Eigen::Index> keep = detail::kept_indices(n, row.dof);
    sys.A_phys = a_full(keep, keep);
    sys.F_wake = f_full(keep, Eigen::all);
  }

  // (10'): (D + G A_phys) X - gamma X = -G F_wake. G is diagonal (section_matrices.hpp): row
  // scalings, O((N d)^2), instead of dense O((N d)^3) products.
  const auto g = sys.G.diagonal().asDiagonal();
  sys.H = sys.D;
  sys.H.noalias() += g * sys.A_phys;
  sys.wake_rhs = -(g * sys.F_wake);
  return sys;
}

}  // namespace bladerow
