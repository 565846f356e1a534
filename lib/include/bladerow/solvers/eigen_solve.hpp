#pragma once
// Dense aeroelastic eigen-analysis: every eigenvalue gamma of P (eq. 10-11) with its mode,
// O((N d)^3): the reference against which the structured solvers are checked. Two independent
// eigen-solvers: the E-matrix form (the paper's eq. 10-12) by Eigen::ComplexEigenSolver (complex
// Schur, then triangular back-substitution), the physical form by LAPACK's zgeev (OpenBLAS,
// faster; a private dependency), so that comparing the formulations also cross-checks them.
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/aeroelastic_system.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// Eigenvalues and normalised modes (eigenmode.hpp) of an assembled system.
/// The solver follows system.formulation (above). Throws std::runtime_error if the eigen-solver
/// does not converge.
EigenResult solve_eigen(const AeroelasticSystem& system);

/// Formulation 1: the paper's E-matrix form, eq. (10)-(12).
EigenResult eigen_e_matrix(const BladeRow& row, const AeroTable& table);
/// Formulation 2: physical blade coordinates with the block-circulant aerodynamic matrix.
EigenResult eigen_physical(const BladeRow& row, const AeroTable& table);

}  // namespace bladerow
