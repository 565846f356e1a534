#pragma once
// An independent solution of Possio's integral equation (Possio 1938; Bisplinghoff, Ashley &
// Halfman, Aeroelasticity, ch. 5) for the ISOLATED flat plate in subsonic compressible flow:
// the reference of issue 16's isolated-aerofoil limit (docs/compressible.md §8).
//
// Conventions (those of bladerow/aero/coefficients.hpp and docs/compressible.md §1): semichord
// b = 1, V = 1, time factor e^{ikt}, M = V/a, B = sqrt(1 - M^2); chord -1 <= x <= 1; the unknown
// is the pressure jump p = (p_lower - p_upper)/(rho V^2) (lift up); the required upwash w(x)
// (positive +y) of heave h (down) w = -ik, of pitch alpha (nose up) about x = a
// w = -(1 + ik(x - a)), of the convected gust w = -e^{-ikx}; F = int p, X = int p x and
//   l_.h or l_.a or l_w. (lift row) = -F / (pi k^2),   (moment row, nose up about a) = (a F - X) /
//   (pi k^2)
// (Kaza & Kielb eq. (8a)/(8b) with L = rho V^2 b F, M_a = rho V^2 b^2 (a F - X)).
//
// Derivation (no transformation of the equation, no cascade: the physical frame). The
// perturbation pressure P obeys M^2 (ik + d_x)^2 P = P_xx + P_yy, the normal velocity
// (ik + d_x) v = -P_y. In Fourier space (P = int P^(alpha, y) e^{i alpha x} d alpha) a jump
// P(x, 0+) - P(x, 0-) = -p gives P^ = -sgn(y) (p^/2) e^{-gamma |y|},
// gamma = sqrt(alpha^2 - M^2 (k + alpha)^2) = B sqrt((alpha - mu)^2 - kappa^2) (Re >= 0 with
// k -> k - i0, the causal branch for e^{ikt}), mu = M^2 k / B^2, kappa = M k / B^2. Then
//   P_y(x, 0) = B e^{i mu x} d_yy G(x, 0),   G = -(i/4) H0^(2)(kappa R) (the outgoing Green
// function of the Helmholtz operator, (lap + kappa^2) G = -delta), and with v -> 0 upstream
//   v(x) = int_{-1}^{1} p(xi) K(x - xi) d xi,   K(x) = -B e^{-ikx} int_{-inf}^{x} e^{ikhat t} D(t)
//   dt,
// D = d_yy G|_{y=0} = -g'' - kappa^2 g, g(t) = -(i/4) H0^(2)(kappa |t|), khat = k / B^2
// (e^{ikt} e^{i mu t} = e^{i khat t}). Two integrations by parts (khat^2 - kappa^2 = k^2/B^2):
//   (P1)  K(x) = B e^{i mu x} (g'(x) - i khat g(x)) - (k^2 / B) e^{-ikx} J(x),
//         J(x) = int_{-inf}^{x} e^{i khat t} g(t) dt = J(0) + int_0^x e^{i khat t} g(t) dt,
//   (P2)  J(0) = -(i/4) int_0^inf e^{-i khat u} H0^(2)(kappa u) du = -(i B / (2 pi k)) ln((1 +
//   B)/M)
// (the Laplace transforms of J0 and Y0, Gradshteyn & Ryzhik 6.611.1 and 6.611.2, at
// p = i khat + 0: sqrt(p^2 + kappa^2) = i k / B, arsinh(p / kappa) = ln((1 + B)/M) + i pi/2).
// At M = 0, K = -(1/2 pi x) + ..., the incompressible kernel (Theodorsen; checked by the tests).
//
// Singular structure. With Y0(z) = (2/pi) ln(z/2) J0(z) + Y0r(z) and
// Y1(z) = (2/pi) ln(z/2) J1(z) - 2/(pi z) + Y1r(z) (A&S 9.1.13, 9.1.11; Y0r even and Y1r odd
// entire),
//   (P3)  K(x) = -B e^{i mu x} / (2 pi x) + L(x) ln|x| + E(x),   L, E entire:
//   L(x) = B e^{i mu x} (kappa J1(kappa x) + i khat J0(kappa x)) / (2 pi) - (k^2/B) e^{-ikx}
//   Phi(x), E(x) = B e^{i mu x} (gr'(x) - i khat gr(x)) - (k^2/B) e^{-ikx} (J(0) + R(x)), gr  =
//   -(i/4) J0(kappa x) - ln(kappa/2) J0(kappa x) / (2 pi) - Y0r(kappa x) / 4, gr' =  (i kappa/4)
//   J1(kappa x) + kappa ln(kappa/2) J1(kappa x) / (2 pi) + kappa Y1r(kappa x) / 4, phi(t) = -e^{i
//   khat t} J0(kappa t) / (2 pi),  Phi(x) = x int_0^1 phi(x s) ds, R(x) = x int_0^1 [e^{i khat x s}
//   gr(x s) + phi(x s) ln s] ds
// (int_0^x phi ln|t| dt = Phi(x) ln|x| + x int_0^1 phi(xs) ln s ds, valid for both signs of x).
// The s-integrals: Gauss-Legendre on [0, 1] and its log-weighted companion (exact for
// polynomials of degree < n times ln s: int_0^1 P_m(2s - 1) ln s ds = -1 (m = 0),
// (-1)^{m+1} / (m (m + 1)) (m >= 1)).
//
// Discretisation (Glauert modes, collocation, product integration). xi = -cos(theta),
//   p = c_0 cot(theta/2) + sum_{n=1}^{N-1} c_n sin(n theta)  (Kutta: p(1) = 0),
// collocation at x_i = -cos(phi_i), phi_i = (i - 1/2) pi / N; each integral
// int_0^pi f(theta) {1/(cos theta - cos phi), ln|cos theta - cos phi|, 1} d theta of the smooth
// f = p sin(theta) x (entire factor) by its cosine interpolant on Q points theta_j =
// (j - 1/2) pi / Q and the exact integrals pi sin(m phi)/sin(phi), -pi cos(m phi)/m (-pi ln 2 for
// m = 0), pi delta_m0. Forces: F = pi (c_0 + c_1/2), X = -pi (c_0/2 + c_2/4).
// Everything converges spectrally in N (the tests measure it). Cost ~ N Q n_s Bessel sets.
#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <vector>

#include "bladerow/aero/coefficients.hpp"

namespace bladerow::test {

using cplx = std::complex<double>;

/// J0, J1 and the entire parts Y0r, Y1r of Y0, Y1 (definitions above) at real z (any sign).
struct BesselParts {
  double j0, j1, y0r, y1r;
};

inline BesselParts bessel_parts(double z) {
  const double az = std::abs(z), sg = z < 0.0 ? -1.0 : 1.0;
  const double euler = 0.57721566490153286061;
  BesselParts b{};
  if (az <= 8.0) {
    // Power series (terms up to ~e^8 / ... : ~3 digits of cancellation at az = 8).
    const double q = -az * az / 4.0;
    double t0 = 1.0, t1 = 1.0, h = 0.0, s0 = 0.0, s1 = 0.0, sy0 = 0.0, sy1 = 0.0;
    for (int m = 0; m < 80; ++m) {
      // t0 = q^m / (m!)^2, t1 = q^m / (m! (m+1)!), h = H_m
      const double hn = h + 1.0 / (m + 1);
      s0 += t0;
      s1 += t1;
      sy0 -= h * t0;  // sum_{m>=1} (-1)^{m+1} H_m (z^2/4)^m/(m!)^2 = -sum H_m q^m/(m!)^2
      sy1 += (h + hn - 2.0 * euler) * t1;
      if (std::abs(t0) < 1e-18 * std::abs(s0) && m > 4) break;
      t0 *= q / ((m + 1.0) * (m + 1.0));
      t1 *= q / ((m + 1.0) * (m + 2.0));
      h = hn;
    }
    b.j0 = s0;
    b.j1 = az / 2.0 * s1;
    b.y0r = 2.0 / M_PI * (euler * s0 + sy0);
    b.y1r = -az / (2.0 * M_PI) * sy1;
  } else {
    b.j0 = std::cyl_bessel_j(0.0, az);
    b.j1 = std::cyl_bessel_j(1.0, az);
    const double l = 2.0 / M_PI * std::log(az / 2.0);
    b.y0r = std::cyl_neumann(0.0, az) - l * b.j0;
    b.y1r = std::cyl_neumann(1.0, az) + 2.0 / (M_PI * az) - l * b.j1;
  }
  b.j1 *= sg;  // odd
  b.y1r *= sg;
  return b;
}

/// Gauss-Legendre nodes and weights on [0, 1], and the weights of int_0^1 f(s) ln(s) ds.
struct LogGauss {
  std::vector<double> s, w, wlog;
};

inline LogGauss log_gauss(int n) {
  LogGauss g;
  g.s.resize(n);
  g.w.resize(n);
  g.wlog.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int m = 2; m <= n; ++m) {
        const double p2 = ((2.0 * m - 1.0) * x * p1 - (m - 1.0) * p0) / m;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    g.s[i] = (1.0 - x) / 2.0;
    g.w[i] = 1.0 / ((1.0 - x * x) * dp * dp);  // = 2/((1-x^2) P'^2) / 2
    // Log weights: sum_m (2m+1) P~_m(s_i) w_i mu_m (discrete orthogonality of degree < 2n).
    const double y = 2.0 * g.s[i] - 1.0;
    double p0 = 1.0, p1 = y;
    for (int m = 0; m < n; ++m) {
      const double pm = m == 0 ? 1.0 : p1;
      const double mu = m == 0 ? -1.0 : ((m % 2 == 1) ? 1.0 : -1.0) / (m * (m + 1.0));
      g.wlog[i] += (2.0 * m + 1.0) * pm * g.w[i] * mu;
      if (m >= 1) {
        const double p2 = ((2.0 * m + 1.0) * y * p1 - m * p0) / (m + 1.0);
        p0 = p1;
        p1 = p2;
      }
    }
  }
  return g;
}

/// The entire parts L and E of Possio's kernel (P3) at one (M, k), 0 < M < 1, k > 0.
class PossioKernel {
 public:
  PossioKernel(double mach, double k, int s_nodes)
      : M_(mach), k_(k), B_(std::sqrt(1.0 - mach * mach)), quad_(log_gauss(s_nodes)) {
    kappa_ = M_ * k_ / (B_ * B_);
    mu_ = M_ * kappa_;
    khat_ = k_ / (B_ * B_);
    lnk_ = std::log(kappa_ / 2.0);
    J0c_ = cplx(0.0, -B_ / (2.0 * M_PI * k_)) * std::log((1.0 + B_) / M_);  // (P2)
  }
  double B() const { return B_; }
  double mu() const { return mu_; }

  /// gr and gr' of (P3) at t.
  void g_regular(double t, cplx* gr, cplx* grp) const {
    const BesselParts b = bessel_parts(kappa_ * t);
    *gr = cplx(-b.y0r / 4.0 - lnk_ * b.j0 / (2.0 * M_PI), -b.j0 / 4.0);
    *grp = cplx(kappa_ * (lnk_ * b.j1 / (2.0 * M_PI) + b.y1r / 4.0), kappa_ * b.j1 / 4.0);
  }

  /// L(x) and E(x) of (P3).
  void parts(double x, cplx* L, cplx* E) const {
    const cplx I(0.0, 1.0);
    cplx Phi = 0.0, R = 0.0;
    for (std::size_t j = 0; j < quad_.s.size(); ++j) {
      const double t = x * quad_.s[j];
      const BesselParts b = bessel_parts(kappa_ * t);
      const cplx e = std::exp(I * (khat_ * t));
      const cplx phi = -e * b.j0 / (2.0 * M_PI);
      const cplx gr(-b.y0r / 4.0 - lnk_ * b.j0 / (2.0 * M_PI), -b.j0 / 4.0);
      Phi += quad_.w[j] * phi;
      R += quad_.w[j] * e * gr + quad_.wlog[j] * phi;
    }
    Phi *= x;
    R *= x;
    const BesselParts b = bessel_parts(kappa_ * x);
    cplx gr, grp;
    g_regular(x, &gr, &grp);
    const cplx emu = std::exp(I * (mu_ * x)), ek = std::exp(-I * (k_ * x));
    const double c = k_ * k_ / B_;
    *L = B_ * emu * (kappa_ * b.j1 + I * khat_ * b.j0) / (2.0 * M_PI) - c * ek * Phi;
    *E = B_ * emu * (grp - I * khat_ * gr) - c * ek * (J0c_ + R);
  }

 private:
  double M_, k_, B_, kappa_ = 0.0, mu_ = 0.0, khat_ = 0.0, lnk_ = 0.0;
  cplx J0c_;
  LogGauss quad_;
};

/// The six coefficients (coefficients.hpp) of the isolated plate about axis a, N Glauert modes,
/// Q = quadrature points (>= N + 2), s_nodes = Gauss points of the s-integrals of (P3).
inline AeroCoefficients possio_coefficients(double mach, double k, double a, int N, int Q,
                                            int s_nodes) {
  const cplx I(0.0, 1.0);
  const PossioKernel K(mach, k, s_nodes);
  const double B = K.B(), mu = K.mu();
  std::vector<double> th(Q), xi(Q);
  for (int j = 0; j < Q; ++j) {
    th[j] = (j + 0.5) * M_PI / Q;
    xi[j] = -std::cos(th[j]);
  }
  Eigen::MatrixXcd W(N, N);
  Eigen::MatrixXcd rhs(N, 3);
  std::vector<cplx> F(Q);
  for (int i = 0; i < N; ++i) {
    const double ph = (i + 0.5) * M_PI / N, x = -std::cos(ph);
    // Product-integration weights of the Cauchy, logarithmic and plain parts at phi_i.
    std::vector<double> wc(Q, 0.0), wl(Q, -M_PI * std::log(2.0) / Q);
    for (int j = 0; j < Q; ++j) {
      for (int m = 1; m < Q; ++m) {
        const double c = 2.0 / Q * std::cos(m * th[j]);
        wc[j] += c * M_PI * std::sin(m * ph) / std::sin(ph);
        wl[j] -= c * M_PI * std::cos(m * ph) / m;
      }
    }
    for (int j = 0; j < Q; ++j) {
      cplx L, E;
      K.parts(x - xi[j], &L, &E);
      F[j] =
          -B / (2.0 * M_PI) * std::exp(I * (mu * (x - xi[j]))) * wc[j] + L * wl[j] + E * (M_PI / Q);
    }
    for (int n = 0; n < N; ++n) {
      cplx s = 0.0;
      for (int j = 0; j < Q; ++j) {
        const double fn = n == 0 ? 1.0 + std::cos(th[j]) : std::sin(n * th[j]) * std::sin(th[j]);
        s += fn * F[j];
      }
      W(i, n) = s;
    }
    rhs(i, 0) = -I * k;                    // heave h = 1 (down)
    rhs(i, 1) = -(1.0 + I * k * (x - a));  // pitch alpha = 1 (nose up) about a
    rhs(i, 2) = -std::exp(-I * (k * x));   // gust, unit upwash at mid-chord
  }
  const Eigen::MatrixXcd c = W.partialPivLu().solve(rhs);
  AeroCoefficients out;
  const double s = M_PI * k * k;
  for (int r = 0; r < 3; ++r) {
    const cplx Fr = M_PI * (c(0, r) + (N > 1 ? c(1, r) / 2.0 : 0.0));
    const cplx Xr = -M_PI * (c(0, r) / 2.0 + (N > 2 ? c(2, r) / 4.0 : 0.0));
    const cplx lift = -Fr / s, moment = (a * Fr - Xr) / s;
    if (r < 2) {
      out.motion(0, r) = lift;
      out.motion(1, r) = moment;
    } else {
      out.wake(0) = lift;
      out.wake(1) = moment;
    }
  }
  return out;
}

}  // namespace bladerow::test
