#pragma once
// Exact evaluation of a blade swap for the least-stable objective at one k, from the current
// arrangement's full eigendecomposition (docs/arrangement.md §2).
//
// Current state: the impedance form (fast/row_impedance.hpp, from eq. 7, 10-11)
//   Z(gamma) = M + A_phys - gamma K,   H = K^{-1}(M + A_phys) = V Lambda V^{-1}
// (dense, zgeev + one LU of V), so that
//   Z(gamma)^{-1} = V (Lambda - gamma I)^{-1} V^{-1} K^{-1}.
// Swapping the blades of slots a and b changes M and K in those two slots only:
//   Z'(gamma) = Z(gamma) + P dZ(gamma) P^T,  dZ = dM - gamma dK  (2d x 2d, block-diagonal,
//   dZ_a = (M_B - M_A) - gamma (K_B - K_A) = -dZ_b for blade A in a, B in b),
// P the n x 2d selection of the two slots' DOFs. By Sylvester's determinant identity
//   det Z'(gamma) = det Z(gamma) det S(gamma),  S = I_2d + dZ(gamma) G(gamma),
//   G(gamma) = P^T Z^{-1} P = sum_j u_j w_j^T / (lambda_j - gamma),
// u_j = P^T v_j (rows of V), w_j^T = row j of V^{-1} K^{-1} P. The new eigenvalues are the n
// roots of the degree-n polynomial p(gamma) = det(K^{-1}) det Z'(gamma), with
//   p'/p = sum_j 1/(gamma - lambda_j) + trace(S^{-1} S'),  S' = -dK G + dZ G',
//   G' = sum_j u_j w_j^T / (lambda_j - gamma)^2.
// P is restricted to the r active DOFs (a row/column of dM or dK non-zero; exact, since dZ is
// zero elsewhere): r = 2 of 2d = 4 for blades that differ only in omega_alpha (docs/arrangement.md
// §2); r = 0 (equal blades) returns the current spectrum.
// Start: first-order shifts lambda_j + w_j^T dZ(lambda_j) u_j (the dominant pole term of S).
// Root finder: Ehrlich-Aberth (Newton on p with repulsion from the other approximations,
// Gauss-Seidel order), cubic for simple roots; a fixed point is a root of p (an exact
// eigenvalue of the swapped row, to rounding), whatever the repulsion set.
//  * Candidates: the m approximations of largest first-order mu_bar and the m of largest
//    optimistic mu_bar(z_j) + |z_j - lambda_j| |gamma|^{-3/2} / 2 (the first-order shift as an
//    error radius: modes localised on a swapped slot move most and are predicted worst) are
//    iterated (<= 2m), every other first-order prediction is kept fixed in the repulsion set.
//    Each result is an exact eigenvalue, so the reported mu_bar is a LOWER BOUND of the
//    swapped row's largest; that it is the largest is not proven (certified = false). On the
//    tests' swaps it is equal on all but a few per cent (those moving the weakest blade).
//    O(m n r^2) per iteration.
//  * AllRoots: all n roots, certified by root inclusion (lib/src/arrangement/root_inclusion.hpp,
//    docs/arrangement.md §2). p has exact degree n (K' invertible) and p'/p(z) =
//    sum_k 1/(z - zeta_k), so (1) the Newton disc |gamma - z| <= n |p(z)/p'(z)| holds a root;
//    n pairwise disjoint such discs (the last evaluation of each approximation) hold one root
//    each: every eigenvalue of the swapped row is enclosed. (2) Given that, the disc of root i
//    shrinks to second order: 1/(c_i - zeta_i) = p'/p(c_i) - sum_{k != i} 1/(c_i - zeta_k)
//    lies within eps_i = sum_k rho_k / (d_ik (d_ik - rho_k)) of w_i = p'/p(c_i) -
//    sum_{k != i} 1/(c_i - c_k). (3) Over a disc (c, rho) off the cut gamma <= 0,
//    |mu_bar(zeta) - mu_bar(c)| <= rho (|c| - rho)^{-3/2} / 2 (|d(i/sqrt gamma)/d gamma|, eq.
//    12). Certified when the discs are disjoint, avoid the cut, and the resulting bounds on the
//    largest mu_bar differ by <= mu_tolerance (error_bound). Disjointness is tested as
//    rho_i < delta_i / 2 for every disc (delta_i: distance to the nearest other centre; then
//    rho_i + rho_k < |c_i - c_k|); a root is stepped again only while its disc fails that or
//    could hold the maximum. The trace identity
//      sum_i gamma_i' = trace H' = trace H = sum_j lambda_j
//    (a swap permutes the diagonal blocks K_s^{-1}(M_s + A_00) of H, A_00 the diagonal block of
//    the circulant A_phys) is checked as well, to within the discs' radii. Exact for p'/p
//    evaluated exactly (its rounding: a floor of 1e-12 max(1, |c|) on every radius, not proven).
//    O(n r^2) per root step, about n + (a few) steps per swap. For r = 2 and n >=
//    hierarchical_min_size (default 512) the first sweep evaluates p'/p at all n starts at
//    once by hierarchical (multipole) sums whose truncation error is bounded and carried into
//    each Newton disc (|gamma - z| <= n / (|f~| - e)); the certificate keeps its meaning
//    (lib/src/arrangement/hierarchical_sweep.hpp, docs/arrangement.md §2b).
// mu_bar from gamma by eq. (12), principal root (solvers/complex_frequency.hpp).
// Requires a common elastic axis (A_phys independent of the blades).
#include <Eigen/Core>
#include <complex>
#include <limits>
#include <vector>

#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/statistics/row_spectrum.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

struct EigenSwapOptions {
  int candidates = 4;              ///< Candidates: m above (<= 2m approximations iterated), >= 1
  bool all_roots = false;          ///< AllRoots instead of Candidates
  int max_iterations = 80;         ///< Aberth sweeps, >= 1
  double step_tolerance = 1e-14;   ///< converged: |step| <= tol * max(1, |gamma|)
  double trace_tolerance = 1e-10;  ///< AllRoots: |sum - trace| <= sum rho + tol * sum |gamma|
  double mu_tolerance = 1e-10;     ///< AllRoots: certified when error_bound <= this
  /// AllRoots, r = 2: from this many poles (n = N d) on, the first sweep evaluates p'/p at all
  /// n starts at once by the hierarchical (multipole) sums with bounded truncation error
  /// (docs/arrangement.md §2b); the roots its discs do not prove are stepped exactly. 0: never.
  int hierarchical_min_size = 512;
  int hierarchical_order = 12;  ///< the expansions' order p (1 .. 40)
};

struct EigenSwapResult {
  double mu_bar = 0.0;         ///< the largest mu_bar among the computed roots
  std::complex<double> gamma;  ///< its eigenvalue
  bool converged = false;      ///< Candidates: every iterated root met step_tolerance; AllRoots:
                               ///< = certified
  bool certified = false;    ///< AllRoots: every root enclosed, error_bound <= mu_tolerance and the
                             ///< trace identity holds
  int iterations = 0;        ///< sweeps
  int evaluations = 0;       ///< root steps (evaluations of p'/p)
  double trace_error = 0.0;  ///< AllRoots: |sum - trace| / sum |gamma|
  /// AllRoots: |mu_bar - the swapped row's largest mu_bar| <= error_bound when every root is
  /// enclosed (inf otherwise).
  double error_bound = std::numeric_limits<double>::infinity();
  /// AllRoots: roots whose final disc is the hierarchical sweep's (truncation bound included).
  int hierarchical_discs = 0;
};

/// The dense largest mu_bar of a row (zgeev, eigenvalues only): the reference and the Dense
/// evaluation. `aero` must fit the row (PhysicalAero::fits).
double dense_max_mu_bar(const BladeRow& row, const AeroTable& table, const PhysicalAero& aero);

class EigenSwapState {
 public:
  /// Decomposes `row` densely (vectors + LU of V). std::invalid_argument when `aero` does not
  /// fit the row (another N, DOF model or axis).
  EigenSwapState(const BladeRow& row, const AeroTable& table, const PhysicalAero& aero);

  const BladeRow& row() const { return row_; }
  /// Every eigenvalue of the current row (zgeev's order) and the largest mu_bar among them.
  const Eigen::VectorXcd& eigenvalues() const { return lambda_; }
  double max_mu_bar() const { return max_mu_bar_; }

  /// The swapped row's largest mu_bar (the blades of slots a != b exchanged), as stated above.
  EigenSwapResult evaluate_swap(int slot_a, int slot_b, const EigenSwapOptions& options) const;

 private:
  struct Swap;
  Swap prepare(int slot_a, int slot_b) const;
  BladeRow row_;
  double omega0_ = 1.0;
  int n_ = 0;
  int d_ = 0;
  Eigen::VectorXcd lambda_;
  std::vector<double> lambda_re_;  // lambda_ as the kernels read it (padded)
  std::vector<double> lambda_im_;
  Eigen::MatrixXcd v_;                   // right eigenvectors (columns)
  Eigen::MatrixXcd w_;                   // V^{-1} K^{-1}
  std::vector<ImpedanceBlocks> blocks_;  // M_s, K_s per slot
  double max_mu_bar_ = 0.0;
};

}  // namespace bladerow
