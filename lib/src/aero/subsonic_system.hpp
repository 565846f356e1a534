#pragma once
// detail: the collocation system of the subsonic cascade (subsonic_cascade.hpp,
// docs/compressible.md eq. (C7)) on the Chebyshev grid of collocation_grid.hpp.
//
// Unknowns: q~_j = p~(x_j) sin(theta_j), p~ = e^{-i mu x} p (Glauert basis: inverse square-root
// leading edge, Kutta condition at the trailing edge). Rows: the integrated momentum equation
// at the nodes x_i. Operators:
//   S'' , U''   steady_row_operator / upstream_functional of the lattice d'' at khat = k/B^2;
//   R[p~](x)  = int p~(x') [rho(x - x') - rho(-1 - x')] dx',  rho' = r (subsonic_kernel.hpp),
//               rho = B (A ln|t| + Sm) + rho_oth: the A ln|t| part by product integration
//               (log_weights), the rest by the midpoint rule in theta;
//   V[p~]     = int p~(x') nu(x') dx', nu(x') = e^{i khat x'} Psi(-1 - x'),
//               Psi(T) = int_{-inf}^{T} e^{i khat t} r(t) dt.
#include <vector>

#include <Eigen/Dense>

#include "aero/cascade_phase.hpp"
#include "aero/collocation_grid.hpp"
#include "aero/row_kernel.hpp"
#include "aero/subsonic_kernel.hpp"
#include "bladerow/aero/subsonic_cascade.hpp"

namespace bladerow::detail {

/// w(theta_t)_j with int_0^pi ln|cos(theta_t) - cos(phi)| q(phi) dphi = sum_j w_j q(phi_j) for
/// the cosine interpolant of degree < M of q on the nodes phi_j = (j + 1/2) pi / M:
///   int_0^pi ln|cos t - cos phi| cos(n phi) dphi = -pi ln 2 (n = 0), -pi cos(n t)/n (n >= 1).
Eigen::VectorXd log_weights(int M, double theta_t);

/// Canonical force integrals F = int p dx, X = int p x dx of heave h/b = 1, pitch alpha = 1
/// about mid-chord and the unit gust (columns), at one transformed phase beta'.
/// iso: isolated_difference(frame) (unused at M = 0). Throws std::runtime_error if the system
/// is singular.
CanonicalForces subsonic_forces(const SubsonicFrame& frame, const IsolatedDifference& iso,
                                double beta_transformed, int terms);

/// Pressure modes of one frame: options.terms if set, else the default resolution of
/// docs/compressible.md §4 (Whitehead's default on the transformed lattice at k/B^2, plus
/// 1.5 kappa; at most 256). Non-decreasing in k at fixed M and geometry.
int subsonic_terms(const SubsonicOptions& options, const SubsonicFrame& frame);

/// The piecewise Chebyshev layout (PanelSeries) of the other blades' smooth kernel on [-2, 2].
struct PanelLayout {
  std::vector<int> nodes;  ///< per panel (an odd number of panels), each even
};
PanelLayout other_blades_layout(const SubsonicFrame& frame);

/// C(i, j) += w (rho(x_i - x_j) - rho0(j)) on the collocation grid, for rho the PanelIntegral of
/// a series on `layout`, by chebyshev_sums at the pairs i + j <= M - 1 (kept per thread for
/// the last layout and grid; (M-1-j, M-1-i) takes the value of (i, j): the same difference to
/// rounding): equal to evaluating rho at each pair, to rounding.
void add_pair_values(const PanelIntegral& rho, const PanelLayout& layout,
                     const CollocationGrid& grid, const Eigen::VectorXcd& rho0, double w,
                     Eigen::MatrixXcd& C);

/// rho at T_j = -1 - x_j (out[j], j < M) and at -2 (out[M]), by the same kept points.
void end_values(const PanelIntegral& rho, const PanelLayout& layout, const CollocationGrid& grid,
                std::vector<std::complex<double>>& out);

/// upstream_functional(grid, kernel, k) (cascade_pressure.hpp; the same terms and near rule)
/// with its beta-independent parts kept per thread for the last (k, lattice, grid): equal to
/// rounding.
Eigen::VectorXcd subsonic_upstream(const CollocationGrid& grid, const RowKernel& kernel, double k);

/// steady_row_operator(grid, kernel) (cascade_pressure.hpp) with the kernel block from
/// RowKernelPairs (kept per thread for the last gap, stagger and grid): equal to rounding.
Eigen::MatrixXcd steady_operator(const CollocationGrid& grid, const RowKernel& kernel);

}  // namespace bladerow::detail
