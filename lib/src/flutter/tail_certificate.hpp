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
// (A_phys = E blockdiag(A_r) E^{-1}, eq. 3-4), and by Gershgorin's theorem every eigenvalue of
// H(k) lies in a disc |z - Lambda_i - F_ii| <= sum_{j != i} |F_ij|. The check is made at
// samples k_j = k_s / 1.05^j; between two samples each disc is widened by the change of its row
// of F from one sample to the next (sum_j |F_ij(k_{j+1}) - F_ij(k_j)|), which bounds the
// in-between values when F moves monotonically between samples 5 % apart in k (the tables are
// smooth in ln k, aero_interpolant.hpp): this sampling assumption is the certificate's only
// one. The bound on a sub-interval uses the threshold of its largest k (the strictest).
//
// Cost: one eigen-solve with vectors at k_s (the caller's), an LU of W, and one
// (N d)^3 product per sample: ~1/10 of a dense eigen-solve each.
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow::detail {

/// The lowest k_reach in [k_min, k_s] for which the claim holds (k_s itself when the first
/// sample already fails), for the row's eigenvalues `gamma` and unit right eigenvectors `w`
/// (columns, in H's blade-major order) at k_s. The row must have a common elastic axis.
/// Tables for the samples come from aero.evaluate (not cached).
double certified_down_to(const BladeRow& row, const std::vector<std::complex<double>>& gamma,
                         const Eigen::MatrixXcd& w, double k_s, double k_min, double speed,
                         AeroCache& aero);

}  // namespace bladerow::detail
