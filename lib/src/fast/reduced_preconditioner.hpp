#pragma once
// Internal: a preconditioner for Z(sigma) (row_impedance.hpp) of a row whose mistuning is
// confined to some DOFs ("mistuned" U; e.g. alpha of a coupled row mistuned in omega_alpha),
// the others ("tuned" T, e.g. h) equal on every blade in M_s (row and column) and K_s, with a
// common elastic axis. The shift-invert solves near the torsion branch use it
// (mistuned_eigen_operator.hpp, ShiftPreconditioner::Reduced).
//
// Exact reduction. With the blades' means M_bar, K_bar, T_r(sigma) = M_bar + A_r - sigma K_bar
// (the tuned wave blocks of circulant_preconditioner.hpp) and Delta_s = (M_s - M_bar) -
// sigma (K_s - K_bar), non-zero only in the U x U block, Z = C + blockdiag(Delta_s) with C
// block-circulant (symbol T_r). Ordering the DOFs (T, U) and eliminating x_T in waves:
//   x^_T,r = T_TT,r^{-1} (v^_T,r - T_TU,r x^_U,r),
//   (S_c + blockdiag(Delta_s,UU)) x_U = c,   c^_r = v^_U,r - T_UT,r T_TT,r^{-1} v^_T,r,
// S_c the block-circulant Schur complement with symbol s_r = T_UU,r - T_UT,r T_TT,r^{-1} T_TU,r
// (|U| x |U|). Z x = v holds exactly when x_U solves the reduced system. The preconditioner
// replaces the reduced matrix by S~ = (S_c truncated to q neighbours in blade space, its
// influence blocks c_m = (1/N) sum_r s_r e^{+i beta_r m}, |m| <= q circularly) +
// blockdiag(Delta_s,UU): a sparse N|U| x N|U| matrix (KLU), a quarter of the non-zeros of
// the truncated impedance Z_q at |U| = d / 2 (truncated_impedance.hpp), with the mistuning
// exact. Near the torsion branch T_TT,r (the bending part) is far from singular, so s_r is
// smooth in r and S_c is nearly local. Each application: two forward and two backward FFTs
// (d and |U| sequences), O(N d^2) block products and one sparse solve.
//
// Only a preconditioner: GMRES on the exact Z(sigma) decides the accuracy (its true
// residual), so S~'s truncation and the means' rounding change iteration counts, not results.
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <vector>

#include "bladerow/fast/gmres.hpp"
#include "bladerow/fast/row_impedance.hpp"

namespace bladerow::detail {

class FftEngine;
class KluLU;

class ReducedPreconditioner {
 public:
  /// Whether the model has the structure above: a common axis, d = 2 (h, alpha), one tuned and
  /// one mistuned DOF (both equal on every blade: a tuned row, nothing to reduce; both
  /// mistuned, e.g. mass mistuning: the truncated preconditioner's case).
  static bool applicable(const RowImpedance& model);

  /// Needs applicable(model) and q >= 0 (std::invalid_argument otherwise); SingularSystemError
  /// when some T_TT,r or S~ is singular at sigma. `model` must outlive the preconditioner.
  ReducedPreconditioner(const RowImpedance& model, std::complex<double> sigma, int neighbours);
  ~ReducedPreconditioner();
  ReducedPreconditioner(const ReducedPreconditioner&) = delete;
  ReducedPreconditioner& operator=(const ReducedPreconditioner&) = delete;

  /// u = P v (length N d each, not overlapping).
  void apply(const Eigen::Ref<const Eigen::VectorXcd>& v, Eigen::Ref<Eigen::VectorXcd> u) const;

  /// Solves Z(sigma) x = b (length N d) by GMRES on the reduced system (S_c +
  /// blockdiag(Delta_s,UU)) x_U = c itself (N |U| unknowns: S_c applied by FFT, S~ the right
  /// preconditioner) and the exact back-substitution for x_T. The T rows of Z x = b then hold
  /// to rounding, so ||Z x - b|| = ||S x_U - c||: the reduced GMRES runs to options.tolerance
  /// ||b|| / ||c||; the true residual is then computed once on Z (RowImpedance::apply) and,
  /// if rounding left it above options.tolerance ||b||, GMRES on Z with apply() as the
  /// preconditioner goes on from x (the iterations of both counted). The summary's
  /// relative_residual is always the true ||Z x - b|| / ||b||.
  GmresSummary solve(const Eigen::VectorXcd& b, Eigen::VectorXcd& x,
                     const GmresOptions& options) const;

  /// The DOF indices of T and U (ascending).
  const std::vector<int>& tuned_dofs() const { return tuned_; }
  const std::vector<int>& mistuned_dofs() const { return mistuned_; }
  /// Non-zeros of S~ and of its LU factors.
  long long nonzeros() const { return nonzeros_; }
  long long factor_nonzeros() const;

 private:
  const RowImpedance* model_;
  std::complex<double> sigma_;
  int n_ = 0, d_ = 0;
  std::vector<int> tuned_, mistuned_;
  // d = 2: s_r (the Schur complement's symbol) and Delta_s,UU (the mistuning), one per r / s.
  std::vector<std::complex<double>> schur_, delta_;
  // Per wave r, row-major flat: T_TT,r^{-1} (t x t), T_TT,r^{-1} T_TU,r (t x u),
  // T_UT,r T_TT,r^{-1} (u x t).
  std::vector<std::complex<double>> inv_tt_, w_, v_;
  long long nonzeros_ = 0;
  std::unique_ptr<KluLU> lu_;
  std::unique_ptr<FftEngine> fft_d_, fft_u_;
};

}  // namespace bladerow::detail
