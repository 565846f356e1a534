#pragma once
// A tuned blade row from its Fourier symbol alone (Kaza & Kielb 1981, eq. (1)): with every
// blade equal to a reference blade (M_0, K_0 of row_impedance.hpp) the impedance Z(gamma) is
// block-circulant with the d x d symbol
//   T_r(gamma) = M_0 + A_r - gamma K_0,   r = 0 .. N-1,  beta_r = 2 pi r / N,
// the waves decouple, and
//  * eigenvalues: (M_0 + A_r) y = gamma K_0 y, i.e. gamma of P_r = K_0^{-1}(M_0 + A_r) = D_0 +
//    G_0 A_r (solvers/tuned.hpp), blade s moving as y e^{i beta_r s}: O(N d^3) in all;
//  * forced response in engine order R: only wave R responds, T_R(gamma) y = -AD_R q_R, and
//    X_s = y e^{i beta_R s}: O(d^3) + O(N) to write the blades.
// The same symbol is the "tuned part" T of the Woodbury solver (woodbury_response.hpp).
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/solvers/complex_frequency.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/solvers/forced_response.hpp"

namespace bladerow {

/// One tuned mode: blade s moves as wave * e^{i beta_r s}. `wave` (d values, the kept DOFs)
/// is normalised as eigenmode.hpp states for the expanded mode: largest modulus 1, the first
/// entry of largest modulus real and positive.
struct TunedMode {
  int r = 0;
  std::complex<double> gamma;
  ComplexFrequency frequency;
  Eigen::VectorXcd wave;
};

class TunedSymbol {
 public:
  /// A tuned row (std::invalid_argument naming the first blade that differs from blade 0).
  TunedSymbol(const BladeRow& row, const AeroTable& table);
  /// The tuned row of `reference` blades with `model`'s aerodynamics and omega0. Needs
  /// model.common_axis() and reference.a equal to that axis (std::invalid_argument).
  TunedSymbol(const RowImpedance& model, const BladeProperties& reference);

  int blades() const { return n_; }
  int dofs() const { return d_; }
  DofModel dof() const { return dof_; }
  const ImpedanceBlocks& reference() const { return ref_; }

  /// T_r(gamma).
  Eigen::MatrixXcd impedance(int r, std::complex<double> gamma) const;
  /// Flat T_r(gamma) for all r (block r row-major at r d^2).
  std::vector<std::complex<double>> impedance_flat(std::complex<double> gamma) const;
  /// AD_r (d values) of the reference axis.
  const Eigen::VectorXcd& wake(int r) const { return wake_[static_cast<std::size_t>(r)]; }
  /// P_r = K_0^{-1}(M_0 + A_r), the tuned.hpp wave matrices.
  std::vector<Eigen::MatrixXcd> wave_matrices() const;

  /// All N d modes, least stable first (mu_bar descending, ties by nu_bar descending).
  std::vector<TunedMode> eigen() const;
  /// The mode expanded to blades and waves (eigenmode.hpp), O(N).
  Eigenmode expand(const TunedMode& mode) const;

  /// Forced response at omega/omega0 = omega_ratio: O(1) + O(N). SingularSystemError when
  /// T_R(gamma) is singular to working precision (undamped exact resonance).
  ForcedResponse response(const WakeExcitation& excitation, double omega_ratio) const;

 private:
  int n_ = 0;
  int d_ = 0;
  DofModel dof_ = DofModel::Coupled;
  ImpedanceBlocks ref_;
  std::vector<std::complex<double>> base_;  // M_0 + A_r, flat
  std::vector<Eigen::VectorXcd> wake_;
};

}  // namespace bladerow
