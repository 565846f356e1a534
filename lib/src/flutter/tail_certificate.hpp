#pragma once
// Internal: the critical scan's stopping certificate (critical_scan.hpp, docs/flutter.md 3b).
//
// Claim. For k in [k_reach, k_s], no eigenvalue gamma of H(k) = D + G A_phys(k) (eq. 10') is
// real with gamma > 1 / (V k)^2 or real with gamma <= 0. A crossing of mu_bar = 0 is a real
// gamma > 0 (mu_bar and Im gamma have the same sign for nu_bar > 0, complex_frequency.hpp), at
// the speed V/(b omega0) = nu_bar / k = 1 / (k sqrt(gamma)) (eq. 13): so no crossing in
// [k_reach, k_s] is slower than V, and no eigenvalue passes through the negative real axis
// (where mu_bar jumps without crossing zero).
//
// Proof. With H(k_s) = W Lambda W^{-1} (the solve's right eigenvectors),
//   W^{-1} H(k) W = Lambda + F(k),  F(k) = (W^{-1} G E) blockdiag(A_r(k) - A_r(k_s)) (E^{-1} W)
// (A_phys = E blockdiag(A_r) E^{-1}, eq. 3-4). F is evaluated at samples k_j = k_s / 1.05^j.
// The certificate's one assumption: between two consecutive samples the real and the
// imaginary part of every entry of F move monotonically (the tables are smooth in ln k,
// aero_interpolant.hpp). Where they are not — a subsonic source's acoustic resonances, where
// a coefficient has a square-root cusp (docs/compressible.md §3) — the caller passes the
// breakpoints and the samples include the point b (1 - 1e-6) beside each (k_grid.hpp), so that
// a sub-interval holds a cusp only at its lower end, its tip within O(|C| sqrt(1e-6)) of that
// sample (C the cusp's coefficient) and one monotone side above it. On the
// sub-interval [k_{j+1}, k_j] each centre c_i(k) = Lambda_i + F_ii(k) then lies in the box B_i
// spanned by its two sample values, and |F_ij(k)| <= u_ij = |max|Re F_ij| + i max|Im F_ij|| over
// the two samples (i != j). Write Lambda + F = C + O (C the diagonal). For real z with delta_i =
// dist(z, B_i) > 0, zI - C - O = (zI - C)(I - K), |K| <= P = diag(1 / delta) u entrywise, so rho(K)
// <= rho(P) <= max_i (P w)_i / w_i for any weights w > 0 (Collatz-Wielandt): when that is below 1,
// I - K is invertible and z is no eigenvalue. (Weights 1 give Gershgorin's discs; weights that
// follow P's Perron vector shrink the discs of a well-damped cluster, the bending modes, by the
// distance to the other cluster: the minimal Gershgorin set.) The same w with delta_i = dist(S,
// B_i) clears a whole real segment S. The forbidden set (-inf, 0] and [1 / (V k_j)^2, inf) (the
// threshold of the sub-interval's largest k, the strictest) is cleared by bisection into segments;
// beyond max_i(|B_i| + sum_j u_ij) weights 1 clear it. The weights come from a power iteration on
// P, warm-started from the last segment's; only the bound max_i (P w)_i / w_i < 0.999 (a margin for
// rounding and the eigen-solve's residual, ~1e-15 |H| times cond(W) = 1e2-3e3 on the N = 56 row)
// enters the proof. A sub-interval fails when a segment cannot be cleared (a box meets it, or 400
// checks are spent).
//
// Cost: one eigen-solve with vectors at k_s (the caller's, or one it already has), an LU of W,
// and per sample one (N d)^3 product plus O((N d)^2) per segment check and weight iteration.
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow::detail {

/// The lowest k_reach in [k_min, k_s] for which the claim holds (k_s itself when the first
/// sample already fails), for the row's eigenvalues `gamma` and unit right eigenvectors `w`
/// (columns, in H's blade-major order) at k_s. The row must have a common elastic axis.
/// Tables for the samples come from aero.evaluate (not cached). `breakpoints`: the k where
/// the tables are not smooth (RootLocusOptions::breakpoints), sampled beside.
double certified_down_to(const BladeRow& row, const std::vector<std::complex<double>>& gamma,
                         const Eigen::MatrixXcd& w, double k_s, double k_min, double speed,
                         AeroCache& aero, const std::vector<double>& breakpoints = {});

}  // namespace bladerow::detail
