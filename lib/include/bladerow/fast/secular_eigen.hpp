#pragma once
// Every eigenvalue of a row with m mistuned blades from a determinant ("secular") equation of
// size m d, started from the tuned eigenvalues: exact (to rounding), O(N d) roots at
// O(N (d^3 + |D| d^2) + (m d)^3) each per iteration (|D| = number of distinct blade
// differences s_i - s_j in the mistuned set; by FFT, O(d^2 N log N), when that is smaller).
//
// Equation. With Z(gamma) = T(gamma) + P dZ(gamma) P^T (woodbury_solver.hpp),
//   p(gamma) = det Z(gamma) = det T(gamma) det S(gamma),  S = I + dZ G,  G = P^T T^{-1} P,
// a polynomial of degree N d (K invertible) whose roots are the eigenvalues gamma of
// (M + A) X = gamma K X. Its logarithmic derivative is exact and cheap:
//   p'/p = sum_k 1 / (gamma - lambda_k) + trace(S^{-1} S'),
//   S' = -dK G + dZ G',  G' = P^T T^{-1} K_0 T^{-1} P
// (lambda_k the N d tuned eigenvalues, tuned_symbol.hpp; T' = -K_0 on every blade).
//
// Root finder: the Ehrlich-Aberth iteration on p (Newton's correction p/p' with the mutual
// repulsion of all current approximations, Gauss-Seidel order), i.e. Newton with the
// safeguard that two approximations cannot settle on one simple root. It converges cubically
// to simple roots and needs no bracketing; the start is each tuned eigenvalue moved by its
// first-order perturbation delta gamma_k = sum_{s in set} w_k^T dZ_s(lambda_k) v_k /
// (N w_k^T K_0 v_k) (v_k, w_k right and left tuned vectors).
//
// Tuned modes that survive mistuning exactly (a degenerate tuned eigenvalue, e.g. waves r and
// N - r of a symmetric cascade, has combinations that vanish on every mistuned blade): their
// combinations c with dM P^T X c = dK P^T X c = 0 are eigenvectors of the mistuned row at the
// same lambda; they are found first (null space of that 2 m d x k matrix) and deflated from p.
//
// Completeness check: the sum of all eigenvalues must equal trace(K^{-1}(M + A_phys))
// (RowImpedance::eigenvalue_sum, O(N)); the summary reports the mismatch, and every root
// met the step tolerance. With modes, the residual ||Z(gamma) X|| / (||Z||_est ||X||) of each.
//
// Requires a common elastic axis (as the Woodbury solver).
#include <optional>
#include <string>

#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

struct SecularEigenOptions {
  std::optional<BladeProperties> reference;  ///< tuned reference; unset: most common blade
  int max_iterations = 200;                  ///< Aberth sweeps, >= 1
  /// A root is converged when its Aberth step is below step_tolerance * max_k |lambda_k|.
  double step_tolerance = 1e-15;
  /// The sum-of-eigenvalues check passes when |sum - trace| <= trace_tolerance * sum |gamma|.
  double trace_tolerance = 1e-10;
  bool compute_modes = true;  ///< modes cost O(N log N) each (O(N^2) memory for all)

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct SecularEigenSummary {
  bool converged = false;     ///< every root met step_tolerance
  bool complete = false;      ///< converged and the trace check passed
  int iterations = 0;         ///< Aberth sweeps done
  int roots = 0;              ///< N d
  int persisting = 0;         ///< tuned eigenvalues deflated exactly
  int mistuned_blades = 0;    ///< m
  double trace_error = 0.0;   ///< |sum gamma - trace(K^{-1}(M + A))| / sum |gamma|
  double max_residual = 0.0;  ///< worst mode residual (compute_modes only)

  std::string BriefReport() const;
};

/// All N d eigenvalues (and modes, normalised as eigenmode.hpp states) of the row, least
/// stable first. std::invalid_argument for mistuned elastic axes or bad options.
EigenResult eigen_secular(const BladeRow& row, const AeroTable& table,
                          const SecularEigenOptions& options = {},
                          SecularEigenSummary* summary = nullptr);

}  // namespace bladerow
