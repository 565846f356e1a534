#pragma once
// The tests' second, independent method for the subsonic cascade (issue 16): a frequency-domain
// compressible doublet lattice in the *physical* frame, written without the library's
// transformation, kernels or collocation.
//
// Kernel. A unit pressure jump at the origin of every blade (blade n: e^{i n beta}) gives, on
// blade 0's chord line, the normal pressure gradient -dP/dy = sum_m g_m e^{i lambda_m x} with,
// per pitchwise mode sigma = (beta + 2 pi m)/s of the convected wave equation
// M^2 (ik + d/dx)^2 P = lap P (Omega = k + sigma sin xi, A = 1 - M^2 cos^2 xi,
// D = M^2 Omega^2 - A sigma^2):
//   gamma_d, gamma_u = (M^2 Omega cos xi -+ sgn(Omega) sqrt(D)) / A   (D > 0),
//                      (M^2 Omega cos xi +- i sqrt(-D)) / A            (D < 0),
// (causality, k -> k - i eps: gamma_d decays or travels downstream of the cascade line),
//   g = (i/s) (sigma cos xi - gamma sin xi)^2 / (A (gamma_d - gamma_u)),
//   lambda = sigma sin xi + gamma cos xi  (gamma_d for x > 0, gamma_u for x < 0).
// The upwash follows from the y-momentum equation integrated along the streamline from far
// upstream, v(x) = int_{-inf}^{x} e^{-ik(x - x')} (-dP/dy)(x') dx':
//   K(x < 0) = sum_m v_u e^{i lambda_u x},
//   K(x > 0) = sum_m v_d e^{i lambda_d x} + e^{-ikx} W,   v = g / (i (k + lambda)),
// W = sum_m (v_u - v_d - W_inf) (the m-independent limit W_inf is the modes' image of the
// doublet's own delta at x = 0, which the finite-part integral does not contain; the sum is
// Richardson-extrapolated in the truncation).
// Lattice. n equal panels, the load L_j = int p over panel j concentrated at its quarter point,
// the upwash imposed at the three-quarter points; forces F = sum L_j, X = sum L_j x_j; the
// answers are Richardson-extrapolated over n = n0, 2 n0, ... (error ~ h, h^2, ...).
#include <complex>
#include <vector>

#include "aero/cascade_phase.hpp"

namespace bladerow::test {

/// The two axial wavenumbers of the physical mode sigma of the convected wave equation above,
/// chosen by causality (k -> k - i eps): `down` decays or travels downstream of the cascade
/// line, `up` upstream; A = 1 - M^2 cos^2 xi. Shared by the lattice and the kernel test
/// (tests/aero/test_subsonic_cascade.cpp).
struct AxialRoots {
  std::complex<double> down, up;
  double A = 1.0;
};
AxialRoots axial_roots(double stagger, double k, double mach, double sigma);

struct LatticeCase {
  double s = 2.0;  ///< gap, semichords
  double stagger = 0.0;
  double k = 0.5, mach = 0.5, beta = 1.0;
};

/// Canonical forces (heave, pitch about mid-chord, unit gust) of the lattice with `levels`
/// Richardson levels from n0 panels; err receives the last Richardson correction's size
/// (largest over the six force integrals, relative to the largest of them).
detail::CanonicalForces lattice_forces(const LatticeCase& c, int n0, int levels, double* err);

}  // namespace bladerow::test
