#pragma once
// A preconditioner for Z(sigma) (row_impedance.hpp), built in travelling waves: the exact
// aerodynamic coupling, the mean structure, and the mistuning coupling kept exactly among a
// few "coarse" waves.
//
// Waves: x^_r = sum_s x_s e^{-i beta_r s} (unscaled forward DFT, beta_r = 2 pi r / N). With
// M_bar, K_bar the averages over the blades of M_s, K_s and the deviations
//   D_s(sigma) = (M_s - M_bar) - sigma (K_s - K_bar),   D~_m = (1/N) sum_s D_s e^{-i beta_m s},
// the impedance in waves is exactly
//   (Z(sigma) x)^_r = T_r x^_r + sum_{r'} D~_{(r - r') mod N} x^_{r'},
//   T_r(sigma) = M_bar + A_r - sigma K_bar   (D~_0 = 0 by the choice of the means),
// i.e. a block-circulant part (T. Chan's optimal circulant approximation of Z) plus the
// mistuning, which couples wave r to wave r' through D~_{r - r'} (the DFT of the blades'
// deviations). The preconditioner keeps that coupling only inside the coarse set S, the
// `coarse_waves` waves where T_r(sigma) is nearest singular (smallest sigma_min(T_r); ties to
// the lower r), and drops it elsewhere:
//   P = F^{-1} A^{-1} F,   A = blockdiag(T_r, r not in S) (+) E_S,
//   E_S = [delta_{r r'} T_r + D~_{r - r'}]_{r, r' in S}   (|S| d x |S| d, dense LU).
// Cost: setup O(N log N + N d^3 + (|S| d)^3), each application two FFTs of d sequences and
// O(N d^2 + (|S| d)^2). With S = every wave, P = Z(sigma)^{-1} exactly.
//
// Mistuned elastic axes (A_phys = L C R, L_s and R_s the per-blade axis maps of
// row_impedance.hpp, C with the 2 x 2 symbol A_r): with L_bar, R_bar the blades' means and
// dL~_m, dR~_m the DFTs of L_s - L_bar, R_s - R_bar as above, the wave form is still exact,
//   T_r = M_bar + L_bar A_r R_bar - sigma K_bar,
//   coupling (r, r') = D~_{r-r'} + L_bar A_r dR~_{r-r'} + dL~_{r-r'} A_r' R_bar
//                      + sum_r'' dL~_{r-r''} A_r'' dR~_{r''-r'},
// and E_S holds all of it (the last sum costs O(|S|^2 N) in the setup, axes only).
//
// When it is the right one: near eigenvalues of a branch that the mistuning hardly moves (e.g.
// the bending waves of a row mistuned in omega_alpha), Z(sigma) is nearly singular in a few
// nearly tuned waves. The truncated-aerodynamics LU of truncated_impedance.hpp misses the
// aerodynamic tail there, and preconditioned GMRES needs ~N iterations; this one has that tail
// exactly (Rotor-12-like row, sigma = 1 % on omega_alpha, shift 20 spacings off the bending
// branch: 10-11 GMRES iterations from N = 1024 to 2^16, against 28 .. > 400 with KLU q = 4).
// Where the mistuning dominates (a branch it spreads by more than its tuned width, e.g. the
// torsion waves of the same row) the dropped coupling matters and the truncated LU is better:
// least_stable_eigen tries both (mistuned_eigen_operator.hpp).
#include <Eigen/Core>
#include <Eigen/LU>
#include <complex>
#include <memory>
#include <vector>

#include "bladerow/fast/row_impedance.hpp"

namespace bladerow {

namespace detail {
class FftEngine;
}

/// The coarse waves by default (least_stable_eigen.hpp): 8 to 128 gave the same 10-11
/// iterations on the bending shift of the Rotor-12-like row; 16 keeps E_S at 32 x 32.
inline constexpr int kDefaultCoarseWaves = 16;

class CirculantPreconditioner {
 public:
  /// Needs 0 <= coarse_waves (at most N are used) and a finite sigma; std::invalid_argument
  /// otherwise. SingularSystemError when E_S or some T_r outside S is singular to working
  /// precision at sigma. `model` must outlive the preconditioner.
  CirculantPreconditioner(const RowImpedance& model, std::complex<double> sigma, int coarse_waves);
  ~CirculantPreconditioner();
  CirculantPreconditioner(CirculantPreconditioner&&) noexcept;
  CirculantPreconditioner& operator=(CirculantPreconditioner&&) noexcept;

  /// u = P v (length N d each, not overlapping).
  void apply(const Eigen::Ref<const Eigen::VectorXcd>& v, Eigen::Ref<Eigen::VectorXcd> u) const;

  std::complex<double> sigma() const { return sigma_; }
  /// The coarse waves r, nearest singular first.
  const std::vector<int>& coarse_set() const { return coarse_; }

 private:
  const RowImpedance* model_;
  int n_ = 0;
  int d_ = 0;
  std::complex<double> sigma_;
  std::vector<int> coarse_;
  std::vector<std::complex<double>> inverse_;  // T_r^{-1} flat (zero for r in S)
  Eigen::PartialPivLU<Eigen::MatrixXcd> coarse_lu_;
  std::unique_ptr<detail::FftEngine> fft_;
};

}  // namespace bladerow
