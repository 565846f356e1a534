#pragma once
// Frequency sweeps at fixed k with one decomposition: at fixed k the A_r do not depend on
// omega/omega0 (the paper's k-method), so H = K^{-1}(M + A_phys) = D + G A_phys is fixed and
// only gamma moves. With the complex Schur form H = U T U^H (U unitary, T upper triangular;
// one O((N d)^3) decomposition, LAPACK's zgees),
//   X(gamma) = -(H - gamma I)^{-1} G F_wake = -U (T - gamma I)^{-1} U^H G F_wake,
// so each frequency costs one triangular solve, O((N d)^2). The solves run for blocks of
// frequencies at once: the shift gamma sits on the diagonal only, so every off-diagonal block
// update of the back substitution is one matrix product for all the block's frequencies, and
// so is the back-transformation X = U Y. This is modal superposition (T's diagonal holds the
// eigenvalues) done with the unitary Schur vectors instead of eigenvectors, so it is backward
// stable: no cond(V) amplification for the close or nearly defective eigenvalues of mistuned
// rows. Exact (to rounding) for any row, mistuned axes included; worth it when the frequencies
// outnumber a small multiple of N d (the measured cost model of solver_choice.cpp), for N d
// up to a few hundred.
#include <Eigen/Core>
#include <vector>

#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/wake_excitation.hpp"

namespace bladerow {

class SchurSweep {
 public:
  /// Assembles H in O((N d)^2) from the FFT model and factorises it (std::runtime_error if the
  /// Schur iteration does not converge).
  SchurSweep(const BladeRow& row, const AeroTable& table);

  Eigen::Index size() const { return t_.rows(); }
  /// The eigenvalues gamma (diagonal of T), in Schur order.
  Eigen::VectorXcd eigenvalues() const { return t_.diagonal(); }

  /// One frequency (SingularSystemError when omega/omega0 hits an eigenvalue to working
  /// precision).
  ForcedResponse response(const WakeExcitation& excitation, double omega_ratio) const;
  /// Every ratio; one triangular solve each, one matrix product for all.
  std::vector<ForcedResponse> sweep(const WakeExcitation& excitation,
                                    const std::vector<double>& omega_ratios) const;

 private:
  int blades_ = 0;
  DofModel dof_ = DofModel::Coupled;
  RowImpedance model_;
  Eigen::MatrixXcd t_;  // T
  Eigen::MatrixXcd u_;  // U
  double h_norm_ = 0.0;
};

}  // namespace bladerow
