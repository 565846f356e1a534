#pragma once
// detail: the kernel of the subsonic cascade (docs/compressible.md, subsonic_cascade.hpp).
//
// Transformed problem. With B = sqrt(1 - M^2) and the pressure P = e^{i mu x} Q(x, y_hat),
// mu = M^2 k / B^2, y_hat = B y, the convected wave equation M^2 (ik + d/dx)^2 P = lap P
// becomes the Helmholtz equation Q_xx + Q_yy + kappa^2 Q = 0, kappa = M k / B^2 (semichords,
// V = 1). Blade n sits at n d'' = n (s sin xi, B s cos xi): gap s'' = s sqrt(sin^2 xi +
// B^2 cos^2 xi), stagger xi'' = atan2(sin xi, B cos xi); the jump of Q across blade 0 is
// p~ = e^{-i mu x} p, and blade n carries e^{i n beta'} p~ with beta' = beta - mu s sin xi.
//
// The normal pressure gradient on blade 0's chord line, g = -dP/dy, is
//   g(x) = e^{i mu x} [ B d/dx S''[p~](x) + int p~(x') r(x - x') dx' ],
// S'' the steady (Laplace) vortex-row operator of the lattice d'' (row_kernel.hpp), and r the
// difference of the Helmholtz and the Laplace doublet rows (both of phase beta'):
//   r(t) = B sum_n e^{i n beta'} [F_H - F_L](t - X_n, Y_n),
//   F_H = -(n.grad)^2 G_H, G_H = -(i/4) H0^(2)(kappa R) (outgoing for e^{i omega t}),
//   F_L = (X^2 - Y^2) / (2 pi R^4), n = the blade normal.
// Blade 0's own term is r_iso(t) = B D0(|t|), D0(R) = -(i/4) kappa H1^(2)(kappa R)/R
// - 1/(2 pi R^2) = a(R) ln R + e(R) with a, e even and entire:
//   a(R) = -(kappa^2/(2 pi)) J1(z)/z,  z = kappa R,
//   e(R) = a(R) ln(kappa/2) - (i kappa^2/4) J1(z)/z - (kappa^2/4) Y1reg(z)/z,
//   Y1reg(z) = Y1(z) + 2/(pi z) - (2/pi) ln(z/2) J1(z)   (A&S 9.1.11, odd and entire).
// The other blades, r_oth = r_row - r_iso, are analytic on the chord (nearest singularities at
// the neighbours, |Im t| = B s cos xi away). The row is summed by modes along the cascade line
// (Poisson): with sigma_m = (beta' + 2 pi m)/s'', Gamma = sqrt(sigma^2 - kappa^2) (Re >= 0;
// i sqrt(kappa^2 - sigma^2) when cut on: e^{-Gamma |zeta|} outgoing), c = cos xi'',
// n = sin xi'', on the chord point t (zeta = t c, eta = t n):
//   sum_n e^{i n beta'} F(t - X_n, Y_n) = -(1/(2 s'')) sum_m e^{i sigma t n''} e^{-Gamma |t| c}
//                                          (i sigma c + Gamma sgn(t) n'')^2 / Gamma,
// Laplace: Gamma = |sigma|. A mode with Gamma = 0 is an acoustic resonance.
#include <complex>
#include <vector>

#include "aero/subsonic_chebyshev.hpp"

namespace bladerow::detail {

/// The beta-independent transformed problem.
struct SubsonicFrame {
  double mach = 0.0, B = 1.0;
  double k = 0.0, mu = 0.0, kappa = 0.0, khat = 0.0;  ///< khat = k + mu = k / B^2
  double s = 0.0, stagger = 0.0;                      ///< physical gap (semichords), stagger
  double s2 = 0.0, xi2 = 0.0;                         ///< transformed lattice
  /// beta' = beta - mu s sin(xi), in [0, 2 pi).
  double transformed_phase(double beta) const;
};

SubsonicFrame subsonic_frame(double gap_semichords, double stagger, double k, double mach);

/// Blade 0's own Helmholtz - Laplace difference and the antiderivatives the collocation needs,
/// as Chebyshev series on [-2, 2] (k and M only).
struct IsolatedDifference {
  ChebSeries A;      ///< int_0^t a(|u|) du (odd, A(0) = 0): the coefficient of ln|t| in rho_iso/B
  ChebSeries Sm;     ///< int_0^t e(|u|) du - int_0^t A(u)/u du: rho_iso/B = A ln|t| + Sm
  ChebSeries Atil;   ///< int_0^t B e^{i khat u} a(|u|) du
  ChebSeries Calli;  ///< int_0^t Atil(u)/u du
  ChebSeries Giso;   ///< int_0^t B e^{i khat u} e(|u|) du
};

IsolatedDifference isolated_difference(const SubsonicFrame& frame);

/// a(R) and e(R) of D0 = a ln R + e (R >= 0).
void isolated_split(double kappa, double R, double& a, std::complex<double>& e);

/// The row of phase beta': r_row(t) (t != 0) and Psi(-2) = int_{-inf}^{-2} e^{i khat t} r_row.
class RowDifference {
 public:
  RowDifference(const SubsonicFrame& frame, double beta_transformed);
  std::complex<double> operator()(double t) const;
  std::complex<double> upstream_tail() const;  ///< Psi(-2)
  /// min_m |Gamma_m| / kappa: 0 at an acoustic resonance.
  double resonance_distance() const { return resonance_; }

 private:
  // count far modes m_far_[side] + (first + i) step, step = +1 (side 0) or -1 (side 1).
  // r = e^{i sigma-step t n'' - |sigma-step| z}, the ratio of consecutive modes on that side;
  // E0 = e^{i sigma t n'' - |sigma| z} of the first.
  std::complex<double> far_modes(int side, long first, long count, double t, std::complex<double> r,
                                 std::complex<double> E0) const;
  // The t-independent part of the far modes (|sigma| > 2 kappa): delta = kappa^2 / (|sigma| +
  // Gamma), dN, P = dN + |sigma| (n''^2 - c''^2), Q = 2 |sigma| sgn(sigma) n'' c'' (far_modes), by
  // side and |m - m_far_[side]|, in separate arrays; extended on demand (every chord point of one
  // phase reuses them: the square root and the division once per mode).
  struct FarModes {
    std::vector<double> delta, dN, P, Q;
  };
  void extend_far(int side, long count) const;
  // The closed-form tail (lerch_tail.hpp) of the far modes i >= tail_i_[side] (|sigma| >=
  // tail_floor_) at the chord points near blade 0 (closed_form_side); zeta_ the Z_m(a) tables
  // by side, m = -tail_neg_ .. kTailTerms, built on first use.
  bool closed_form_side(int side, double t) const;
  std::complex<double> closed_far(int side, double t, std::complex<double> r, long count,
                                  std::complex<double> E0) const;
  SubsonicFrame f_;
  double ds_ = 0.0, tail_floor_ = 0.0;
  long tail_i_[2] = {0, 0};
  double tail_a_[2] = {1.0, 1.0};
  int tail_neg_ = 0;
  mutable std::vector<double> zeta_[2];
  double beta_, c_, n_;  // beta', cos(xi''), sin(xi'')
  double resonance_ = 1.0;
  long m_far_[2] = {0, 0};  // the first far mode upward (side 0) and downward (side 1)
  mutable FarModes far_[2];
};

/// Bernstein-ellipse parameter of the point X + iY for the interval [-L, L].
double bernstein_rho(double X, double Y, double L);

}  // namespace bladerow::detail
