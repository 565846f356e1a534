#pragma once
// Which solver path serves each analysis of a run, and the memory a dense one needs: the rules
// `bladerow validate` applies (case_schema.cpp) and docs/app.md "Solvers" states.
//
//  * A forced library path (solver.method = tuned, woodbury, krylov, schur, truncated) must
//    serve every analysis of the case: tuned needs a tuned row, woodbury one elastic axis; the
//    flutter search, root locus and sweeps take only automatic, e-matrix, physical, dense or
//    tuned (their eigen-solver); [modes] takes no response path (schur, truncated), and krylov
//    only with modes.count (it finds the least stable modes, not all of them).
//  * Dense analyses hold O((N d)^2) complex numbers: the eigen-solve of an assembled system
//    (matrix, Hessenberg and Schur forms, Schur vectors, eigenvectors), a dense LU per response
//    frequency, or the shapes of all N d modes (N blades each). Their estimate is compared with
//    solver.memory_limit_gib before anything is computed, so a case that cannot run is refused
//    by validate rather than killed by the system hours later.
#include <string>
#include <vector>

#include "bladerow/structure/blade_row.hpp"
#include "case.hpp"

namespace bladerow::cli {

/// One analysis the case's solver.method cannot serve, or one that would not fit in memory.
struct PathProblem {
  std::string key;   ///< where the message points: "solver.method", "modes", "response", ...
  std::string what;  ///< the message (without the FILE:LINE: FIELD: prefix)
};

/// Every problem of `run`, whose row is `row` (build_row(run)).
std::vector<PathProblem> check_paths(const RunSpec& run, const BladeRow& row);

/// Memory estimates in bytes for N = `blades` blades of `dof` (n = N d unknowns).
/// All eigenpairs of a dense n x n system (assembly and Eigen's ComplexEigenSolver).
double dense_eigen_bytes(int blades, DofModel dof);
/// A dense response: the assembled system and its LU (one frequency at a time).
double dense_response_bytes(int blades, DofModel dof);
/// The Schur-form sweep (fast/schur_sweep.hpp): H, T, U and the batched right-hand sides.
double schur_sweep_bytes(int blades, DofModel dof);
/// `modes` modes with their blade and wave amplitudes (solvers/eigenmode.hpp).
double modes_bytes(int blades, double modes);

/// "2.1 GiB", "340 MiB".
std::string format_bytes(double bytes);

}  // namespace bladerow::cli
