#pragma once
// Dense aeroelastic eigen-analysis: every eigenvalue gamma of P (eq. 10-11) with its mode.
// Dense complex Schur (Eigen::ComplexEigenSolver), O((N d)^3): the reference against which
// the structured solvers are checked.
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/aeroelastic_system.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// Eigenvalues and normalised modes (eigenmode.hpp) of an assembled system.
/// Throws std::runtime_error if the eigen-solver does not converge.
EigenResult solve_eigen(const AeroelasticSystem& system);

/// Formulation 1: the paper's E-matrix form, eq. (10)-(12).
EigenResult eigen_e_matrix(const BladeRow& row, const AeroTable& table);
/// Formulation 2: physical blade coordinates with the block-circulant aerodynamic matrix.
EigenResult eigen_physical(const BladeRow& row, const AeroTable& table);

}  // namespace bladerow
