#pragma once
// detail: the far modes' tail of the subsonic row kernel in closed form (docs/compressible.md
// §5, subsonic_kernel.hpp).
//
// On one side of the far modes, |sigma_i| = ds (a + i), i >= 0 (ds = 2 pi / s''), the modes at
// the chord point t are E_i X(u_i, z), E_i = e^{(a + i) w}, u = 1/|sigma|, z = |t| cos xi'',
// w = ds (-z + i sg t sin xi''), sg = sgn sigma, and the mode factor
//   X(u, z) = dN + (e^{delta z} - 1)(P + i st Q),  delta = (1 - sqrt(1 - kappa^2 u^2))/u,
//   dN = -delta (c^2/sqrt(1 - kappa^2 u^2) + n^2),  P + i st Q = dN + omega/u,
//   omega = (n^2 - c^2) + 2 i st sg n c
// is analytic in u for |u| < 1/kappa: X = sum_j X_j(z) u^j. With b_j = X_j ds^{-j},
//   sum_i E_i X_i = sum_j b_j F_j(w),  F_j(w) = sum_{i >= 0} e^{(a + i) w} / (a + i)^j,
// and for |w| < 2 pi (Lerch's transcendent, F_j = e^{a w} Phi(e^w, j, a)):
//   F_j(w) = sum_{n >= 0, n != j - 1} zeta(j - n, a) w^n/n!
//            + [psi(j) - psi(a) - ln(-w)] w^{j-1}/(j-1)!   (j >= 1),
//   F_0(w) = -1/w + sum_{n >= 0} zeta(-n, a) w^n/n!,
// zeta the Hurwitz zeta function, zeta(-k, a) = -B_{k+1}(a)/(k+1) (tested against the direct
// sums, test_subsonic_cascade.cpp). Collecting by m = j - n:
//   sum_i E_i X_i = sum_{m = m_lo}^{J} Z_m(a) c_m(t) + Lambda(t),
//   c_m = sum_{j >= max(m, 0)} b_j w^{j-m}/(j-m)!,  Z_m = zeta(m, a) (m != 1), Z_1 = -psi(a),
//   Lambda = -b_0/w + sum_{j >= 1} b_j [psi(j) - ln(-w)] w^{j-1}/(j-1)!.
// c_m and Lambda depend on the chord point and the lattice (not on beta), Z_m on a only (one
// table per phase and side): per chord point and phase the tail is one dot product.
#include <complex>
#include <vector>

namespace bladerow::detail {

/// The chord point's part of the closed-form tail: c_m for m = m_lo .. m_lo + cr.size() - 1
/// (real and imaginary parts apart: lerch_tail_value is a vectorised dot product) and Lambda.
struct LerchTail {
  int m_lo = 0;
  std::vector<double> cr, ci;
  std::complex<double> lambda;
};

/// X_j(z), j = 0 .. J, of the mode factor above; ssg = st sg.
void far_factor_series(double kappa, double c, double n, double z, double ssg, int J,
                       std::complex<double>* X);

/// The chord point's tail coefficients from b_j = X_j ds^{-j} (j = 0 .. J) and w, with
/// m_lo = -n_neg.
LerchTail lerch_tail(const std::complex<double>* b, int J, std::complex<double> w, int n_neg);

/// Z_m(a) for m = m_lo .. m_hi (m_lo <= 0 < 1 < m_hi), out[m - m_lo]; a > 0.
void lerch_zeta_table(double a, int m_lo, int m_hi, double* out);

/// Hurwitz zeta(s, a), integer s >= 2, a > 0 (Euler-Maclaurin), and the digamma function.
double hurwitz_zeta(int s, double a);
double digamma(double a);

/// sum_m Z[m - m_lo] tail.c[m - tail.m_lo] + Lambda (tail.m_lo >= m_lo of the table).
std::complex<double> lerch_tail_value(const LerchTail& tail, const double* Z, int m_lo);

}  // namespace bladerow::detail
