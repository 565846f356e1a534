#pragma once
// Vortex-lattice solution of the cascade problem (kernel and wake: vlm_kernel.hpp), with
// Richardson extrapolation over the number of panels.
//
// Lattice: n equal panels of width h = 2/n on [-1, 1]; a point vortex Gamma_j at each panel's
// quarter point x_j = -1 + (j + 1/4) h, collocation at its three-quarter point
// c_i = -1 + (i + 3/4) h (Kutta condition implicit: no vortex at the trailing edge, the last
// collocation point lies between the last bound vortex and the first wake vortex).
// The near wake x' in [1, 1 + l] is lumped the same way (its panels continue the lattice:
// vortices at 1 + (m + 1/4) h carrying -i k Gamma_b int_panel e^{-ik(x'-1)} dx'), the far wake
// x' > 1 + l is the continuous sheet of vlm_kernel.hpp (l = 1 by default). With the continuous
// sheet right from the trailing edge the error goes like h^{1/2} (measured); with the lumped
// near wake it goes like c1 h + c2 h^2 + ..., which Richardson removes column by column.
// Uniform rather than cosine spacing, on purpose: the matrix is Toeplitz (2n + l n/2 kernel
// values), the error expansion is in integer powers of h (RichardsonConvergenceStudy in
// test_vlm_closed_forms.cpp), and the method is as unlike the default's Chebyshev collocation
// as possible.
//
// Equations at each collocation point (Gamma_b = sum_j Gamma_j):
//   sum_j K(c_i - x_j) Gamma_j - i k Gamma_b [ sum_m K(c_i - x^w_m) s_m + W(c_i; 1 + l) ] = w(c_i),
//   s_m = e^{-ik m h} (1 - e^{-ik h}) / (ik)  (the panel integral of e^{-ik(x'-1)}),
//   w = -i k (bending h/b = 1, down), -(1 + i k (x - a)) (pitch alpha = 1 about a, nose up),
//   w = -e^{-ikx} (gust of unit upwash, phase at mid-chord: the blade cancels it).
// Loads from the same point vortices: p = gamma + i k Gamma(x), Gamma(x) = sum_{x_j < x} Gamma_j:
//   int p dx       = sum_j Gamma_j [1 + i k (1 - x_j)],
//   int p (x-a) dx = sum_j Gamma_j [(x_j - a) + (i k / 2)((1 - a)^2 - (x_j - a)^2)],
//   l_hX = -(1/(pi k^2)) int p_X dx,   l_aX = -(1/(pi k^2)) int p_X (x - a) dx
// (L = rho V^2 b int p dx up, M = -rho V^2 b^2 int p (x - a) dx nose up, as in
// bladerow/aero/coefficients.hpp eq. (8)).
#include <array>
#include <vector>

#include "vlm_kernel.hpp"

namespace vlm {

/// The six coefficients in the order l_hh, l_ha, l_ah, l_aa, l_wh, l_wa.
using Coefficients = std::array<cplx, 6>;

/// One lattice of n panels (n even), lumped near wake of length near_wake (n * near_wake / 2
/// must be an integer), coefficients for each elastic axis in `axes`.
std::vector<Coefficients> solve_lattice(const CascadeKernel& kernel, const WakeIntegral& far_wake,
                                        double k, int n, double near_wake,
                                        const std::vector<double>& axes);

struct VlmOptions {
  int coarsest = 8;                 ///< panels on the coarsest lattice
  int levels = 6;                   ///< lattices coarsest * 2^l, l = 0 .. levels-1 (8 .. 256)
  double near_wake = 1.0;           ///< length (semichords) of the lumped near wake
  Blades blades = Blades::cascade;  ///< Blades::isolated drops the other blades
};

struct VlmResult {
  std::vector<Coefficients> coefficients;  ///< per elastic axis, extrapolated
  /// max over axes and coefficients of |T_L,L - T_L,L-1| / |T_L,L|: the size of the last
  /// Richardson correction, a (pessimistic) estimate of the extrapolated error.
  double error_estimate = 0.0;
};

/// Richardson extrapolation (error ~ c1 h + c2 h^2 + ...; column j removes h^j) of the
/// lattices of VlmOptions.
VlmResult vlm_coefficients(double gap_chord, double stagger, double k, double beta,
                           const std::vector<double>& axes, const VlmOptions& options = {});

}  // namespace vlm
