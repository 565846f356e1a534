#pragma once
// The mistuned blade row in impedance form, O(N) storage, with the aerodynamic coupling
// applied by FFT: the operator every fast solver works on.
//
// Multiplying (D + G A_phys - gamma I) X = -G F_wake (solvers/physical_system.hpp, eq. 10')
// by K = G^{-1} gives the impedance form
//   Z(gamma) X = -F_wake,   Z(gamma) = blockdiag_s(M_s - gamma K_s) + A_phys,
//   M_s = mu_s [[1, x_alpha,s], [x_alpha,s, r_alpha,s^2]]                 (eq. 7, 11)
//   K_s = diag(G_Kh,s, G_Ka,s),  G_Kh = mu gamma_h^2 (1 + 2 i zeta_h),
//                                G_Ka = mu r_alpha^2 gamma_alpha^2 (1 + 2 i zeta_alpha)
// so D_s = K_s^{-1} M_s and G_s = K_s^{-1} (structure/section_matrices.hpp), gamma =
// (omega0/omega)^2, and the eigenvalues solve the generalised problem (M + A_phys) X =
// gamma K X. Single-DOF models keep the alpha (or h) row and column (d = 1).
//
// The aerodynamic part is written A_phys = L C R with C block-circulant (symbol A_r, by FFT):
//  * common elastic axis a (every blade): the table is moved to a (aero_table.hpp), C has the
//    d x d symbol A_r(a) restricted to the kept DOFs, and L = R = I;
//  * axes that differ: C has the 2 x 2 symbol A_r(a_ref) of the table's own axis, and
//    L = blockdiag(P^T S(d_s)), R = blockdiag(T(d_s) P), d_s = a_s - a_ref, P the kept-DOF
//    selection, so block (s, t) is P^T S(d_s) C_{s-t} T(d_t) P exactly as in
//    physical_system.hpp.
// F_wake,s = L_s AD_R e^{i beta_R s} q_R for excitation in engine order R.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "bladerow/fast/block_circulant.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/wake_excitation.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// M_s and the diagonal of K_s above for one blade (d = dofs_per_blade(dof)).
struct ImpedanceBlocks {
  Eigen::MatrixXcd mass;       ///< M_s, d x d (real entries)
  Eigen::VectorXcd stiffness;  ///< diag(K_s), d
};
ImpedanceBlocks impedance_blocks(const BladeProperties& blade, double omega0, DofModel dof);

class RowImpedance {
 public:
  /// Validates like the dense assemblies (N = table.size(), every blade, the table).
  RowImpedance(const BladeRow& row, const AeroTable& table,
               FftPlanning planning = FftPlanning::Estimate);

  int blades() const { return n_; }
  int dofs() const { return d_; }
  DofModel dof() const { return dof_; }
  double omega0() const { return omega0_; }
  Eigen::Index size() const { return static_cast<Eigen::Index>(n_) * d_; }
  /// True when L = R = I (every blade on one elastic axis).
  bool common_axis() const { return common_axis_; }

  const BladeRow& row() const { return row_; }
  const ImpedanceBlocks& blade(int s) const { return blocks_[static_cast<std::size_t>(s)]; }
  /// C (d_a x d_a symbol; d_a = d on a common axis, 2 otherwise).
  const BlockCirculant& aero() const { return aero_; }
  /// AD_r of C's axis, restricted to the kept DOFs on a common axis (d_a values).
  const Eigen::VectorXcd& wake_symbol(int r) const { return wake_[static_cast<std::size_t>(r)]; }
  /// L_s (d x d_a) and R_s (d_a x d); identities on a common axis.
  Eigen::MatrixXcd load_map(int s) const;
  Eigen::MatrixXcd motion_map(int s) const;

  /// The aerodynamic influence block (s, t) of A_phys: L_s c_{(s-t) mod N} R_t.
  Eigen::MatrixXcd influence(int s, int t) const;

  /// y = Z(gamma) x in O(N log N); x and y of length N d, not overlapping.
  void apply(std::complex<double> gamma, const Eigen::Ref<const Eigen::VectorXcd>& x,
             Eigen::Ref<Eigen::VectorXcd> y) const;
  /// y = A_phys x, and y += A_phys x.
  void apply_aero(const Eigen::Ref<const Eigen::VectorXcd>& x,
                  Eigen::Ref<Eigen::VectorXcd> y) const;
  void add_aero(const Eigen::Ref<const Eigen::VectorXcd>& x, Eigen::Ref<Eigen::VectorXcd> y) const;
  /// y = K x, y = K^{-1} x, y = M x (block-diagonal, O(N)).
  void apply_stiffness(const Eigen::Ref<const Eigen::VectorXcd>& x,
                       Eigen::Ref<Eigen::VectorXcd> y) const;
  void apply_stiffness_inverse(const Eigen::Ref<const Eigen::VectorXcd>& x,
                               Eigen::Ref<Eigen::VectorXcd> y) const;
  void apply_mass(const Eigen::Ref<const Eigen::VectorXcd>& x,
                  Eigen::Ref<Eigen::VectorXcd> y) const;

  /// F_wake (N d) for `excitation` (engine order R checked: 0 <= R < N).
  Eigen::VectorXcd wake_force(const WakeExcitation& excitation) const;

  /// trace(K^{-1} (M + A_phys)) = sum of all N d eigenvalues gamma, in O(N).
  std::complex<double> eigenvalue_sum() const;

  /// Dense Z(gamma) (tests; O(N^2) memory).
  Eigen::MatrixXcd to_dense(std::complex<double> gamma) const;

  /// Internal: the per-r aerodynamic data C and AD_r are built from.
  struct AeroParts {
    std::vector<Eigen::MatrixXcd> symbol;
    std::vector<Eigen::VectorXcd> wake;
  };

 private:
  RowImpedance(const BladeRow& row, AeroParts parts, double table_axis, FftPlanning planning);

  BladeRow row_;
  int n_ = 0;
  int d_ = 0;
  DofModel dof_ = DofModel::Coupled;
  double omega0_ = 1.0;
  bool common_axis_ = true;
  BlockCirculant aero_;
  std::vector<Eigen::VectorXcd> wake_;
  std::vector<ImpedanceBlocks> blocks_;
  std::vector<Eigen::MatrixXcd> load_;     // L_s (only when the axes differ)
  std::vector<Eigen::MatrixXcd> motion_;   // R_s (only when the axes differ)
  std::vector<Eigen::MatrixXcd> columns_;  // c_m of C
};

}  // namespace bladerow
