#pragma once
// detail: the unsteady cascade pressure problem, solved on the collocation grid.
//
// Acceleration-potential formulation (docs/aero.md). The pressure jump p = (p_lower - p_upper)
// / (rho V^2) of all blades (blade n: e^{i n beta} p) has the pressure field of a *steady*
// vortex row of strength p, whose normal velocity on y = 0 we call v_s = S[p]. Linearised
// momentum along the streamline y = 0, (ik + d/dx) v = d v_s/dx, integrated from far upstream
// (where v = 0) gives on the reference blade the exact equivalent of "v = w" (w the required
// upwash):
//
//   S[p](x) - i k e^{ik} U[p] = w~(x),    w~(x) = w(x) + i k int_{-1}^{x} w,
//   U[p] = int_{-inf}^{-1} e^{ikx} S[p](x) dx  (Abel-summed).
//
// So the unsteady cascade is the steady row operator plus one rank-one term; the shed wakes
// never appear explicitly. S = isolated part (Glauert, exact) + regular part (other blades,
// midpoint rule in theta); U = isolated part (contour integral) + regular part (composite
// Gauss-Legendre near the leading edge + exponential series of the row and E1 tail far
// upstream). Kutta: p vanishes at the trailing edge by construction of the basis.
#include <Eigen/Dense>

#include "aero/collocation_grid.hpp"
#include "aero/row_kernel.hpp"

namespace bladerow::detail {

/// Steady row operator on the grid: nodal q -> v_s at the nodes (isolated + regular part).
Eigen::MatrixXcd steady_row_operator(const CollocationGrid& grid, const RowKernel& kernel);

/// Nodal weights u with U[p] = u^T q (k > 0).
Eigen::VectorXcd upstream_functional(const CollocationGrid& grid, const RowKernel& kernel,
                                     double k);

/// Solve for the nodal pressure of the three canonical problems, columns:
///   0: heave h/b = 1 (positive down),  1: pitch alpha = 1 about mid-chord,  2: unit gust w/V = 1.
Eigen::MatrixXcd solve_cascade_pressure(const CollocationGrid& grid, const RowKernel& kernel,
                                        double k);

}  // namespace bladerow::detail
