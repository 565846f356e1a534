#pragma once
// Which fast path serves a request, picked from N, d, the number m of mistuned blades, the
// elastic axes and the request (Auto), or forced by the user.
//
//   Tuned      m = 0 on a common axis: the per-r symbol (tuned_symbol.hpp).           exact
//   Woodbury   m mistuned blades on a common axis: Woodbury identity for responses
//              (woodbury_solver.hpp), secular equation for eigenvalues
//              (secular_eigen.hpp).                                                  exact
//   Krylov     any row: GMRES on the FFT operator with the KLU preconditioner
//              (krylov_solver.hpp); least stable eigenvalues by shift-invert Arnoldi
//              (least_stable_eigen.hpp).                              exact to its tolerance
//   Schur      sweeps of any row: one Schur decomposition, a triangular solve per
//              frequency (schur_sweep.hpp).                                          exact
//   Truncated  responses only: the sparse matrix with q neighbours, no Krylov
//              (krylov_solver.hpp); an APPROXIMATION with its residual reported.
//   Dense      the reference solvers of solvers/ (physical formulation: dense LU, LAPACK
//              eigen-solve).
//
// Auto's rules (crossovers measured in bench/RESULTS.md, "Fast solvers"):
//   Tuned if m = 0 on a common axis; else Woodbury if the axis is common and m d <= 64
//   (responses, sweeps) or m d <= 48 (eigenvalues); else
//   response:        Dense if N d <= 16, else Krylov;
//   sweep (F pts):   Schur if N d <= 512, F >= 4 and the measured cost model says it is
//                    cheaper (one O((N d)^3) Schur form plus O((N d)^2) per frequency against
//                    O(N) per frequency and thread for GMRES + KLU; constants and crossovers
//                    in solver_choice.cpp), else Dense if N d <= 16, else Krylov;
//   all eigenvalues: Dense;
//   least stable:    Dense if N d <= 400, else Krylov.
#include <optional>
#include <string>

#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

enum class SolverChoice { Auto, Dense, Tuned, Woodbury, Krylov, Schur, Truncated };
/// "auto", "dense", "tuned", "woodbury", "krylov", "schur", "truncated".
std::string ToString(SolverChoice choice);
/// Inverse of ToString; throws std::invalid_argument listing the admissible names.
SolverChoice SolverChoiceFromString(const std::string& name);

enum class SolveRequest { Response, Sweep, AllEigenvalues, LeastStable };
/// "response", "sweep", "all-eigenvalues", "least-stable".
std::string ToString(SolveRequest request);
SolveRequest SolveRequestFromString(const std::string& name);

struct SolverPlan {
  SolverChoice solver = SolverChoice::Dense;
  int mistuned = 0;  ///< m relative to the reference (N when the axes differ)
  bool common_axis = true;
  std::string reason;  ///< why Auto chose it (or "forced")
};

/// Auto's choice for `request` (`frequencies` points for a sweep). `reference`: the tuned
/// blade m is counted against (unset: the most common blade). `threads`: those a Krylov sweep
/// would use (KrylovOptions::threads), which divide its cost in the sweep's cost model.
SolverPlan choose_solver(const BladeRow& row, SolveRequest request, int frequencies = 1,
                         const std::optional<BladeProperties>& reference = std::nullopt,
                         int threads = 1);

}  // namespace bladerow
