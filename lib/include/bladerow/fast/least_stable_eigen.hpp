#pragma once
// The least stable eigenvalues (largest mu_bar = -Im(1/sqrt(gamma)), principal root, see
// solvers/complex_frequency.hpp) of a row with every blade mistuned, by shift-invert Arnoldi
// (ARPACK-NG znaupd/zneupd, private) on the mistuned eigen-operator H = K^{-1}(M + A)
// (mistuned_eigen_operator.hpp): each operator application is one GMRES solve with the exact
// FFT-applied Z(sigma), preconditioned per shift by the KLU factors of Z_q(sigma) or by the
// circulant-plus-coarse-waves preconditioner (circulant_preconditioner.hpp), by default
// whichever needs fewer iterations on the shift's first solve (ShiftPreconditioner::Auto). The
// circulant one is what keeps the bending-branch shifts of a row mistuned in omega_alpha at
// ~10 GMRES iterations for any N (the KLU one needs ~N there, bench/RESULTS.md).
//
// Shifts: unless one is given, taken from the tuned eigenvalues of the row's MEAN blade (every
// property averaged; tuned_symbol.hpp), since mistuning moves eigenvalues by about the
// mistuning level from the tuned ones: the `search` tuned eigenvalues of largest mu_bar are
// grouped greedily (groups 0.2 |lambda| apart, e.g. the bending and torsion branches of a
// coupled row) and each group's least stable member, moved towards less stable by a quarter of
// the estimate ||H - H_0|| (never exactly on a tuned eigenvalue), is a shift. ARPACK returns the
// `search` eigenvalues nearest each shift; the union is sorted by mu_bar. While some tuned
// inclusion disc (below) outside every searched disc could still hold an eigenvalue less stable
// than the count-th found, a further shift is placed at its centre (at most max_shifts runs). The
// `count` largest mu_bar are returned.
//
// What is guaranteed. Every returned pair is an eigenpair of the exact operator to the
// reported residual ||Z(gamma) x|| / (||Z||_est ||x||). The returned set is the count least
// stable among the eigenvalues inside the discs |gamma - sigma_j| < R_j (R_j the distance of
// the farthest eigenvalue found for shift j) that ARPACK found, i.e. among all eigenvalues in
// those discs unless the Krylov space missed one
// (possible in principle for any Arnoldi method, not observed in the tests). Outside the disc
// the solver proves a bound when it can: by Bauer-Fike, every eigenvalue lies within
// rho = kappa(V) ||H - H_0|| of a tuned eigenvalue of the mean blade (V the tuned modal
// matrix, block-diagonal in waves, so kappa and ||H - H_0|| cost O(N)); the maximum of mu_bar
// over the inclusion discs not inside a search disc is `mu_bar_bound`, and the result is
// `certified` when that bound is below the count-th returned mu_bar. For large N with
// realistic mistuning rho exceeds the eigenvalue spacing, so expect certified = false there:
// the result is then the least stable set near the shift, not a proof about the whole
// spectrum. Rows with mistuned elastic axes get no bound (certified = false).
//
// Small problems (N d < search + 2, where Arnoldi has no room) use the dense eigen-solve.
#include <Eigen/Core>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "bladerow/fast/krylov_solver.hpp"
#include "bladerow/fast/mistuned_eigen_operator.hpp"
#include "bladerow/solvers/eigenmode.hpp"

namespace bladerow {

enum class LeastStableMethod { ShiftInvertArnoldi, Dense, Continuation };
/// "shift-invert-arnoldi", "dense", "continuation".
std::string ToString(LeastStableMethod method);

/// The inner solver defaults of the eigen-solve: GMRES to 1e-13 (the Arnoldi relation inherits
/// the inner solves' error).
KrylovOptions eigen_krylov_defaults();

struct LeastStableOptions {
  int count = 10;            ///< eigenvalues returned, >= 1
  int search = 0;            ///< eigenvalues computed near the shift; 0: max(2 count, count + 10)
  int subspace = 0;          ///< Arnoldi basis size ncv; 0: max(3 search, search + 30), <= N d
  double tolerance = 1e-12;  ///< ARPACK's relative Ritz tolerance, > 0
  int max_restarts = 300;    ///< ARPACK update iterations, >= 1
  int max_shifts = 2;        ///< shift-invert runs at most (see "Shifts" above), >= 1
  std::optional<std::complex<double>> shift;  ///< unset: chosen from the tuned eigenvalues
  /// The Arnoldi start vector (length N d, blade s's DOF j at s d + j, the operator's order,
  /// mistuned_eigen_operator.hpp), e.g. modes of a nearby k for a continuation; empty: a fixed
  /// pseudo-random vector. Must be finite and non-zero.
  Eigen::VectorXcd start;
  KrylovOptions krylov = eigen_krylov_defaults();
  /// Of the shift solves (mistuned_eigen_operator.hpp).
  ShiftPreconditioner preconditioner = ShiftPreconditioner::Auto;
  int coarse_waves = kDefaultCoarseWaves;  ///< of the circulant preconditioner, >= 0

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct LeastStableSummary {
  LeastStableMethod method = LeastStableMethod::ShiftInvertArnoldi;
  std::complex<double> shift;  ///< the first shift
  int requested = 0;           ///< count
  int found = 0;               ///< converged eigenvalues near the shift
  int operator_solves = 0;     ///< GMRES solves (Arnoldi operator applications)
  int gmres_iterations = 0;    ///< in total
  int arnoldi_restarts = 0;
  int shifts = 0;                   ///< shift-invert runs
  int circulant_shifts = 0;         ///< of them, run with the circulant preconditioner
  int reduced_shifts = 0;           ///< of them, run with the reduced one (torsion shifts)
  int sweeps = 0;                   ///< continuation: Rayleigh-Ritz sweeps after the first
  double max_residual = 0.0;        ///< worst ||Z(gamma) x|| / (||Z||_est ||x||) of those returned
  double max_inner_residual = 0.0;  ///< worst relative residual of the shift-invert solves
  double search_radius = 0.0;       ///< max |gamma - sigma| over the found eigenvalues
  double inclusion_radius = 0.0;    ///< Bauer-Fike rho (+inf when not available)
  double mu_bar_bound = 0.0;        ///< bound on mu_bar outside the search disc (+inf: none)
  bool certified = false;

  std::string BriefReport() const;
};

/// The eigenpairs of one solve kept for a continuation at a nearby k (least_stable_continue):
/// the 2 count least stable of those found (fewer if fewer were found), least stable first,
/// columns of unit norm in the operator's order, and the preconditioner each one's shift solve
/// used (Truncated or Circulant).
struct LeastStablePool {
  Eigen::VectorXcd gamma;
  Eigen::MatrixXcd vectors;
  std::vector<ShiftPreconditioner> preconditioner;

  int size() const { return static_cast<int>(gamma.size()); }
};

/// The count least stable modes (normalised as eigenmode.hpp states), least stable first.
/// With `pool`, also the pairs for a continuation (above).
EigenResult least_stable_eigen(const BladeRow& row, const AeroTable& table,
                               const LeastStableOptions& options = {},
                               LeastStableSummary* summary = nullptr,
                               LeastStablePool* pool = nullptr);

/// Continuation (issue 11): the pool of a nearby k refined at this table's k instead of a new
/// Arnoldi search. Rayleigh-Ritz of H on the span of the pool's vectors gives each pair's
/// predicted eigenvalue theta_j; then, while some Ritz pair's residual
/// ||H x_j - theta_j x_j|| exceeds options.tolerance |theta_j|, each such x_j is replaced by
/// (H - theta_j I)^{-1} x_j (one GMRES solve with its own shift, i.e. Rayleigh-quotient
/// iteration, the pair's preconditioner) and Rayleigh-Ritz runs again on the new span (which
/// keeps the pairs distinct). At most 4 sweeps. Returns the count least stable pairs of the
/// converged pool (summary: method Continuation, certified = false: nothing is proven about
/// eigenvalues outside the pool) and the refined pool; std::nullopt when some pair did not
/// converge, a shift solve failed or the span lost rank (the caller then solves in full).
/// What it cannot see: an eigenvalue that was not in the pool and became less stable than the
/// count-th pair. The caller decides how far to trust it (dense_spectrum.cpp: a full solve
/// every few k and when the pool's margin is used up).
std::optional<EigenResult> least_stable_continue(const BladeRow& row, const AeroTable& table,
                                                 const LeastStablePool& previous,
                                                 const LeastStableOptions& options,
                                                 LeastStableSummary* summary,
                                                 LeastStablePool* pool);

}  // namespace bladerow
