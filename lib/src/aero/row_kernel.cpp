#include "aero/row_kernel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "aero/exp_integral.hpp"
#include "aero/simd_clones.hpp"

namespace bladerow::detail {

namespace {
constexpr double kPi = M_PI;
const cdouble kI(0.0, 1.0);
// |z| below which f(z) - 1/z is summed from its Taylor series (radius of convergence 1).
constexpr double kTaylorRadius = 0.1;
// Terms of the series used there: 0.1^20 = 1e-20.
constexpr int kTaylorUsed = 20;
}  // namespace

namespace {

// Coefficients of z^n in B(2 pi i z), B(t) = t/(e^t - 1) = sum_n B_n t^n / n! (Bernoulli
// numbers): B_n (2 pi i)^n / n!. For n = 2m >= 2 Euler's formula
// B_2m = (-1)^{m+1} 2 (2m)! zeta(2m) / (2 pi)^{2m} makes it exactly -2 zeta(2m) (the i^{2m}
// cancels the sign); for n = 1 it is -pi i, for odd n >= 3 zero. (The textbook recurrence for
// B_n is numerically unstable; this is not.)
std::array<cdouble, 35> make_bernoulli_series() {
  std::array<cdouble, 35> bt{};
  bt[0] = 1.0;
  bt[1] = cdouble(0.0, -kPi);
  for (int n = 2; n < 35; n += 2) {
    // zeta(n): pi^2/6 for n = 2, else the sum to J plus its Euler-Maclaurin tail
    // J^{1-n}/(n-1) - J^{-n}/2 (error ~ n J^{-n-1}/12, below 1e-22 for n >= 4).
    double zeta = kPi * kPi / 6.0;
    if (n > 2) {
      constexpr int J = 2000;
      zeta = std::pow(static_cast<double>(J), 1 - n) / (n - 1) -
             0.5 * std::pow(static_cast<double>(J), -n);
      for (int j = J; j >= 1; --j) zeta += std::pow(static_cast<double>(j), -n);
    }
    bt[n] = -2.0 * zeta;
  }
  return bt;
}

}  // namespace

const std::array<cdouble, RowKernel::kTaylorTerms + 1>& RowKernel::bernoulli_series() {
  static const std::array<cdouble, kTaylorTerms + 1> series = make_bernoulli_series();
  return series;
}

RowKernel::RowKernel(double gap_semichords, double stagger, double beta)
    : gap_(gap_semichords), stagger_(stagger) {
  beta_ = std::fmod(beta, 2.0 * kPi);
  if (beta_ < 0.0) beta_ += 2.0 * kPi;
  if (beta_ >= 2.0 * kPi) beta_ = 0.0;
  d_ = gap_ * cdouble(std::sin(stagger_), std::cos(stagger_));
  dbar_ = std::conj(d_);
  // The exponential series of f converges like e^{-2 pi m |Delta| cos(xi)/s}: one gap's worth of
  // normal distance makes each term e^{-2 pi} smaller than the last.
  far_distance_ = gap_ / std::cos(stagger_);

  // Taylor coefficients of f(z) - 1/z = (e^{i beta z} B(2 pi i z) - 1)/z: the convolution of
  // e^{i beta z}'s coefficients with bernoulli_series() (beta-independent, computed once).
  constexpr int n_terms = kTaylorTerms + 1;
  const std::array<cdouble, kTaylorTerms + 1>& bt = bernoulli_series();
  // e^{i beta z} = sum_j i^j e_j z^j, e_j = beta^j/j!, and bt[n] is real for even n, -pi i for
  // n = 1, 0 for odd n >= 3: with i^j = i^n (-1)^{(n-j)/2} the coefficient
  // sum_j i^j e_j bt[n-j] is i^n r_n with the real r_n = sum_{j = n, n-2, ...}
  // (-1)^{(n-j)/2} e_j bt[n-j] - pi e_{n-1} (a quarter of the complex convolution's work).
  std::array<double, n_terms> e{};
  double power = 1.0;
  for (int j = 0; j < n_terms; ++j) {
    e[j] = power;
    power *= beta_ / (j + 1);
  }
  for (int n = 1; n < n_terms; ++n) {
    double r = -kPi * e[n - 1];
    double sign = 1.0;
    for (int j = n; j >= 0; j -= 2, sign = -sign) r += sign * e[j] * bt[n - j].real();
    const int q = n % 4;  // i^n r, exactly
    taylor_[n - 1] = q == 0   ? cdouble(r, 0.0)
                     : q == 1 ? cdouble(0.0, r)
                     : q == 2 ? cdouble(-r, 0.0)
                              : cdouble(0.0, -r);
  }
  const cdouble inv_d = 1.0 / d_;
  cdouble inv_power = inv_d;  // d^{-(n+1)}
  for (int n = 0; n < kTaylorTerms; ++n) {
    regular_taylor_[n] = -taylor_[n] * (inv_power.real() / (2.0 * kPi));
    inv_power *= inv_d;
  }
}

cdouble RowKernel::f(cdouble z) const {
  // For Im z > 0: f = -2 pi i e^{i beta z}/(1 - e^{2 pi i z});
  // for Im z < 0: f = 2 pi i e^{i (beta - 2 pi) z}/(1 - e^{-2 pi i z}). Both forms only ever
  // exponentiate decaying quantities.
  if (z.imag() >= 0.0) {
    return -2.0 * kPi * kI * std::exp(kI * beta_ * z) / (1.0 - std::exp(2.0 * kPi * kI * z));
  }
  return 2.0 * kPi * kI * std::exp(kI * (beta_ - 2.0 * kPi) * z) /
         (1.0 - std::exp(-2.0 * kPi * kI * z));
}

cdouble RowKernel::taylor(cdouble z) const {
  return taylor(z, kTaylorUsed);
}

cdouble RowKernel::taylor(cdouble z, int terms) const {
  cdouble s = 0.0;
  for (int n = terms - 1; n >= 0; --n) s = s * z + taylor_[n];
  return s;
}

cdouble RowKernel::f_minus_pole(cdouble z) const {
  if (std::abs(z) < kTaylorRadius) return taylor(z);
  return f(z) - 1.0 / z;
}

namespace {

// Terms of the Taylor series of f(z) - 1/z needed at |z| = r so that r^n <= kTaylorRadius^
// kTaylorUsed (the truncation of the full series at the edge of its disc): the smallest n with
// r^2 <= 10^{-2 kTaylorUsed / n}.
struct TaylorTermCount {
  std::array<double, kTaylorUsed + 1> r2_max{};  // r2_max[n]: largest r^2 served by n terms
  TaylorTermCount() {
    for (int n = 1; n <= kTaylorUsed; ++n) {
      r2_max[n] = std::pow(kTaylorRadius, 2.0 * kTaylorUsed / n);
    }
  }
  int operator()(double r2) const {
    int n = 1;
    while (n < kTaylorUsed && r2 > r2_max[n]) ++n;
    return n;
  }
};

}  // namespace

int RowKernel::regular_near_terms(double delta) const {
  // |delta/d| = |delta|/s for both row directions: one real-argument series serves both.
  static const TaylorTermCount taylor_terms;
  return taylor_terms(delta * delta / (gap_ * gap_));
}

cdouble RowKernel::regular_near(double delta) const {
  const int n = regular_near_terms(delta);
  cdouble sum = 0.0;
  for (int m = n - 1; m >= 0; --m) sum = sum * delta + regular_taylor_[m];
  return sum;
}

void RowKernel::regular_block(const double* targets, int n_targets, const double* sources,
                              int n_sources, Eigen::MatrixXcd& out) const {
  // f(z) = -2 pi i e^{i beta z} / (1 - e^{2 pi i z}), z = (x_t - x_s)/d, written with
  // A(x) = e^{i beta x/d}, B(x) = e^{2 pi i x/d} as  f = -2 pi i (A_t/A_s) B_s / (B_s - B_t).
  // One expression serves both signs of Im z: the per-point factors stay O(e^{2 pi |x|/s}).
  // With 1/d = (sin xi - i cos xi)/s, i beta x/d = (beta x/s)(cos xi + i sin xi) and
  // i beta x/conj(d) = (beta x/s)(-cos xi + i sin xi): the factors of d and conj(d) (C, D) share
  // their phase and have reciprocal moduli.
  out.resize(n_targets, n_sources);
  const cdouble inv_d = 1.0 / d_, inv_dbar = 1.0 / dbar_;
  const double cx = std::cos(stagger_) / gap_, sx = std::sin(stagger_) / gap_;
  const cdouble c1 = -2.0 * kPi * kI * inv_d * (-1.0 / (4.0 * kPi));
  const cdouble c2 = -2.0 * kPi * kI * inv_dbar * (-1.0 / (4.0 * kPi));
  // Per target: c1 A, c2 C and B, D; per source: B/A, D/C and B, D; split into real and
  // imaginary parts so that the pair loop below is plain real arithmetic over targets.
  Eigen::ArrayXd tAr(n_targets), tAi(n_targets), tCr(n_targets), tCi(n_targets), tBr(n_targets),
      tBi(n_targets), tDr(n_targets), tDi(n_targets);
  for (int i = 0; i < n_targets; ++i) {
    const double x = targets[i];
    const double ea = std::exp(beta_ * x * cx), eb = std::exp(2.0 * kPi * x * cx);
    const cdouble pa = std::polar(1.0, beta_ * x * sx), pb = std::polar(1.0, 2.0 * kPi * x * sx);
    const cdouble a = c1 * (ea * pa), c = c2 * (pa / ea), b = eb * pb, d = pb / eb;
    tAr(i) = a.real(), tAi(i) = a.imag(), tCr(i) = c.real(), tCi(i) = c.imag();
    tBr(i) = b.real(), tBi(i) = b.imag(), tDr(i) = d.real(), tDi(i) = d.imag();
  }
  const double near = kTaylorRadius * gap_;
  const double inv_2pi = 1.0 / (2.0 * kPi);
  Eigen::ArrayXd re(n_targets), im(n_targets);
  for (int j = 0; j < n_sources; ++j) {
    const double xs = sources[j];
    const double eb = std::exp(2.0 * kPi * xs * cx);
    const double ee = std::exp((2.0 * kPi - beta_) * xs * cx);  // |B/A|
    const cdouble pb = std::polar(1.0, 2.0 * kPi * xs * sx);
    const cdouble pe = std::polar(1.0, (2.0 * kPi - beta_) * xs * sx);
    const cdouble sB = eb * pb, sD = pb / eb, sE = ee * pe, sG = pe / ee;  // sE = B/A, sG = D/C
    const double sBr = sB.real(), sBi = sB.imag(), sDr = sD.real(), sDi = sD.imag();
    const double sEr = sE.real(), sEi = sE.imag(), sGr = sG.real(), sGi = sG.imag();
    const double* __restrict xt = targets;
    const double* __restrict Ar = tAr.data();
    const double* __restrict Ai = tAi.data();
    const double* __restrict Cr = tCr.data();
    const double* __restrict Ci = tCi.data();
    const double* __restrict Br = tBr.data();
    const double* __restrict Bi = tBi.data();
    const double* __restrict Dr = tDr.data();
    const double* __restrict Di = tDi.data();
    double* __restrict o_re = re.data();
    double* __restrict o_im = im.data();
    // Closed form: out = c1 A_t (B_s/A_s)/(B_s - B_t) + c2 C_t (D_s/C_s)/(D_s - D_t)
    // + 1/(2 pi delta), the three reciprocals from one division. Pairs nearer than `near` get
    // placeholder operands here and their Taylor value below.
    for (int i = 0; i < n_targets; ++i) {
      const double delta = xt[i] - xs;
      // 1 for a far pair, 0 for a near one (a blend, not a branch: the loop vectorises).
      // (copysign: a comparison would be control flow to the vectoriser under trapping math.)
      const double far = 0.5 + 0.5 * std::copysign(1.0, std::abs(delta) - near), nf = 1.0 - far;
      const double z1r = sBr - Br[i], z1i = sBi - Bi[i];
      const double z2r = sDr - Dr[i], z2i = sDi - Di[i];
      const double n1 = far * (z1r * z1r + z1i * z1i) + nf;
      const double n2 = far * (z2r * z2r + z2i * z2i) + nf;
      const double dd = far * delta + nf;
      const double n12 = n1 * n2;
      const double inv = 1.0 / (n12 * dd);
      const double s1 = n2 * dd * inv, s2 = n1 * dd * inv;
      const double r1r = z1r * s1, r1i = -z1i * s1, r2r = z2r * s2, r2i = -z2i * s2;
      const double p1r = Ar[i] * sEr - Ai[i] * sEi, p1i = Ar[i] * sEi + Ai[i] * sEr;
      const double p2r = Cr[i] * sGr - Ci[i] * sGi, p2i = Cr[i] * sGi + Ci[i] * sGr;
      o_re[i] = p1r * r1r - p1i * r1i + p2r * r2r - p2i * r2i + n12 * inv * inv_2pi;
      o_im[i] = p1r * r1i + p1i * r1r + p2r * r2i + p2i * r2r;
    }
    for (int i = 0; i < n_targets; ++i) {
      const double delta = targets[i] - xs;
      if (std::abs(delta) < near) {
        out(i, j) = regular_near(delta);
      } else if (std::isfinite(re(i)) && std::isfinite(im(i))) {
        out(i, j) = cdouble(re(i), im(i));
      } else {
        // n1 n2 delta out of range (only for gaps far below a chord): one division each.
        const cdouble z1 = sB - cdouble(tBr(i), tBi(i)), z2 = sD - cdouble(tDr(i), tDi(i));
        out(i, j) = cdouble(tAr(i), tAi(i)) * sE * (std::conj(z1) / std::norm(z1)) +
                    cdouble(tCr(i), tCi(i)) * sG * (std::conj(z2) / std::norm(z2)) +
                    inv_2pi / delta;
      }
    }
  }
}

cdouble RowKernel::full(double delta) const {
  return -(f(delta / d_) / d_ + f(delta / dbar_) / dbar_) / (4.0 * kPi);
}

cdouble RowKernel::regular(double delta) const {
  // 1/(z d) = 1/Delta for both terms, so K + 1/(2 pi Delta) = -(1/4pi)[g(Delta/d)/d + g(.)/dbar].
  return -(f_minus_pole(delta / d_) / d_ + f_minus_pole(delta / dbar_) / dbar_) / (4.0 * kPi);
}

cdouble RowKernel::far_upstream_integral(double X, double x_source, double k) const {
  // For Delta < 0 (cos xi > 0):
  //   K(Delta) = (i/2) [ sum_{m>=0} e^{lambda_m Delta}/d - sum_{m>=1} e^{mu_m Delta}/conj d ],
  //   lambda_m = i (beta + 2 pi m)/d,  mu_m = i (beta - 2 pi m)/conj d,  Re lambda, Re mu >= 0,
  // and int_{-inf}^{X} e^{ikx} e^{lambda (x - x')} dx = e^{ikX + lambda (X - x')}/(ik + lambda).
  const double D = X - x_source;  // < 0
  const cdouble ik(0.0, k);
  const cdouble eikx = std::exp(ik * X);
  cdouble series = 0.0;
  for (int m = 0; m < 100000; ++m) {
    const cdouble lam = kI * (beta_ + 2.0 * kPi * m) / d_;
    const cdouble t1 = std::exp(lam * D) / ((ik + lam) * d_);
    cdouble t2 = 0.0;
    if (m >= 1) {
      const cdouble mu = kI * (beta_ - 2.0 * kPi * m) / dbar_;
      t2 = std::exp(mu * D) / ((ik + mu) * dbar_);
    }
    series += t1 - t2;
    if (m >= 1 && (std::abs(t1) + std::abs(t2) < 1e-17 * std::abs(series) ||
                   std::exp(lam.real() * D) < 1e-18))
      break;
  }
  series *= 0.5 * kI * eikx;
  const cdouble tail =
      std::exp(ik * x_source) * exp_integral_e1_imag(k * (x_source - X)) / (2.0 * kPi);
  return series - tail;
}

}  // namespace bladerow::detail

namespace bladerow::detail {

PhasePoints::PhasePoints(const RowKernel& kernel, const double* x, int n)
    : PhasePoints(kernel.beta(), kernel.gap(), kernel.stagger(), x, n) {}

PhasePoints::PhasePoints(double beta, double gap, double stagger, const double* x, int n)
    : m(n), inv_m(n), ph_re(n), ph_im(n) {
  const double bc = beta * std::cos(stagger) / gap;
  const double bs = beta * std::sin(stagger) / gap;
  for (int i = 0; i < n; ++i) {
    m(i) = std::exp(bc * x[i]);
    inv_m(i) = 1.0 / m(i);
    ph_re(i) = std::cos(bs * x[i]);
    ph_im(i) = std::sin(bs * x[i]);
  }
}

RowKernelPairs::RowKernelPairs(const RowKernel& kernel, const double* targets, int n_targets,
                               const double* sources, int n_sources)
    : rho1_re_(n_targets, n_sources),
      rho1_im_(n_targets, n_sources),
      rho2_re_(n_targets, n_sources),
      rho2_im_(n_targets, n_sources),
      pole_(n_targets, n_sources) {
  const double s = kernel.gap(), xi = kernel.stagger();
  const cdouble d = kernel.offset(), dbar = std::conj(d);
  const cdouble c1 = kI / (2.0 * d), c2 = kI / (2.0 * dbar);
  const double near = kTaylorRadius * s;
  // B(x) = e^{2 pi i x/d} = e^{2 pi x cx} e^{2 pi i x sx}, D(x) = e^{2 pi i x/conj d} = the
  // same phase over the same magnitude.
  const double cx = std::cos(xi) / s, sx = std::sin(xi) / s;
  auto factors = [&](double x, cdouble& b, cdouble& dd) {
    const double e = std::exp(2.0 * kPi * x * cx);
    const cdouble p = std::polar(1.0, 2.0 * kPi * x * sx);
    b = e * p;
    dd = p / e;
  };
  struct Near {
    Eigen::Index index;
    double delta;
    int terms;
  };
  std::vector<Near> near_pairs;
  std::vector<cdouble> tb(n_targets), td(n_targets);
  for (int i = 0; i < n_targets; ++i) factors(targets[i], tb[i], td[i]);
  for (int j = 0; j < n_sources; ++j) {
    cdouble sb, sd;
    factors(sources[j], sb, sd);
    for (int i = 0; i < n_targets; ++i) {
      const double delta = targets[i] - sources[j];
      if (std::abs(delta) < near) {
        near_pairs.push_back({static_cast<Eigen::Index>(j) * n_targets + i, delta,
                              kernel.regular_near_terms(delta)});
        rho1_re_(i, j) = rho1_im_(i, j) = rho2_re_(i, j) = rho2_im_(i, j) = pole_(i, j) = 0.0;
        continue;
      }
      // c1 sb/(sb - tb) as c1 sb conj(w)/|w|^2, without the run-time library's scaled division:
      // |sb|, |tb| <= e^{2 pi |x| cx} with |x| cx <= 1 + cx <= 26 in the admissible domain
      // (s/c >= 0.02, near region L <= s/c), so |w|^2 < 1e143 cannot overflow.
      const cdouble w1 = sb - tb[i], w2 = sd - td[i];
      const cdouble r1 = (c1 * sb) * (std::conj(w1) / std::norm(w1));
      const cdouble r2 = (c2 * sd) * (std::conj(w2) / std::norm(w2));
      rho1_re_(i, j) = r1.real(), rho1_im_(i, j) = r1.imag();
      rho2_re_(i, j) = r2.real(), rho2_im_(i, j) = r2.imag();
      pole_(i, j) = 1.0 / (2.0 * kPi * delta);
    }
  }
  std::stable_sort(near_pairs.begin(), near_pairs.end(),
                   [](const Near& a, const Near& b) { return a.terms > b.terms; });
  const int most = near_pairs.empty() ? 0 : near_pairs.front().terms;
  near_count_.assign(most, 0);
  for (const Near& p : near_pairs) {
    near_index_.push_back(p.index);
    near_delta_.push_back(p.delta);
    for (int n = 0; n < p.terms; ++n) ++near_count_[n];
  }
}

namespace {

// One source's column of the kept closed form (RowKernelPairs::column). The pointers are
// parameters so that __restrict holds for the vectoriser (GCC gives up on runtime alias checks
// of eleven pointers, and restrict on local pointers is not used: the loop ran scalar).
BLADEROW_SIMD_CLONES
void kept_pairs_column(int nt, double sr, double si, double sm, double sim,
                       const double* __restrict tr, const double* __restrict ti,
                       const double* __restrict tm, const double* __restrict tim,
                       const double* __restrict a_re, const double* __restrict a_im,
                       const double* __restrict b_re, const double* __restrict b_im,
                       const double* __restrict p, double* __restrict o_re,
                       double* __restrict o_im) {
  // e^{i beta Delta sx} = ph_t conj(ph_s), e^{beta Delta cx} = m_t / m_s.
  for (int i = 0; i < nt; ++i) {
    const double phr = tr[i] * sr + ti[i] * si, phi = ti[i] * sr - tr[i] * si;
    const double up = tm[i] * sim, down = tim[i] * sm;
    const double vr = up * a_re[i] + down * b_re[i], vi = up * a_im[i] + down * b_im[i];
    o_re[i] = phr * vr - phi * vi + p[i];
    o_im[i] = phr * vi + phi * vr;
  }
}

// kept_pairs_column fused with acc_c += K z_c for three columns (RowKernelPairs::apply): the
// kernel values stay in registers (each accumulator its own parameter, for __restrict).
BLADEROW_SIMD_CLONES
void kept_pairs_apply3(int nt, double sr, double si, double sm, double sim,
                       const double* __restrict tr, const double* __restrict ti,
                       const double* __restrict tm, const double* __restrict tim,
                       const double* __restrict a_re, const double* __restrict a_im,
                       const double* __restrict b_re, const double* __restrict b_im,
                       const double* __restrict p, const double* __restrict zr,
                       const double* __restrict zi, double* __restrict a0r, double* __restrict a0i,
                       double* __restrict a1r, double* __restrict a1i, double* __restrict a2r,
                       double* __restrict a2i) {
  const double z0r = zr[0], z0i = zi[0], z1r = zr[1], z1i = zi[1], z2r = zr[2], z2i = zi[2];
  for (int i = 0; i < nt; ++i) {
    const double phr = tr[i] * sr + ti[i] * si, phi = ti[i] * sr - tr[i] * si;
    const double up = tm[i] * sim, down = tim[i] * sm;
    const double vr = up * a_re[i] + down * b_re[i], vi = up * a_im[i] + down * b_im[i];
    const double kr = phr * vr - phi * vi + p[i], ki = phr * vi + phi * vr;
    a0r[i] += kr * z0r - ki * z0i;
    a0i[i] += kr * z0i + ki * z0r;
    a1r[i] += kr * z1r - ki * z1i;
    a1i[i] += kr * z1i + ki * z1r;
    a2r[i] += kr * z2r - ki * z2i;
    a2i[i] += kr * z2i + ki * z2r;
  }
}

}  // namespace

void RowKernelPairs::column(int j, const PhasePoints& targets, const PhasePoints& sources,
                            double* re, double* im) const {
  kept_pairs_column(this->targets(), sources.ph_re(j), sources.ph_im(j), sources.m(j),
                    sources.inv_m(j), targets.ph_re.data(), targets.ph_im.data(), targets.m.data(),
                    targets.inv_m.data(), &rho1_re_(0, j), &rho1_im_(0, j), &rho2_re_(0, j),
                    &rho2_im_(0, j), &pole_(0, j), re, im);
}

void RowKernelPairs::near_values(const RowKernel& kernel, std::vector<double>& re,
                                 std::vector<double>& im) const {
  // regular_near's Horner recurrence for all near pairs at once (a pair joins at its own
  // number of terms with sum 0, so 0 * delta + c = c as there), vectorised.
  const std::size_t np = near_delta_.size();
  re.assign(np, 0.0);
  im.assign(np, 0.0);
  const std::array<cdouble, RowKernel::kTaylorTerms>& c = kernel.regular_series();
  for (int n = static_cast<int>(near_count_.size()) - 1; n >= 0; --n) {
    const int count = near_count_[n];
    const double cr = c[n].real(), ci = c[n].imag();
    const double* __restrict dl = near_delta_.data();
    double* __restrict pr = re.data();
    double* __restrict pi = im.data();
    for (int p = 0; p < count; ++p) {
      pr[p] = pr[p] * dl[p] + cr;
      pi[p] = pi[p] * dl[p] + ci;
    }
  }
}

void RowKernelPairs::evaluate(const RowKernel& kernel, const PhasePoints& targets,
                              const PhasePoints& sources, Eigen::MatrixXcd& out) const {
  const int nt = this->targets(), ns = this->sources();
  out.resize(nt, ns);
  std::vector<double> re(nt), im(nt);
  for (int j = 0; j < ns; ++j) {
    column(j, targets, sources, re.data(), im.data());
    for (int i = 0; i < nt; ++i) out(i, j) = cdouble(re[i], im[i]);
  }
  std::vector<double> nr, ni;
  near_values(kernel, nr, ni);
  cdouble* o = out.data();
  for (std::size_t p = 0; p < nr.size(); ++p) o[near_index_[p]] = cdouble(nr[p], ni[p]);
}

void RowKernelPairs::apply(const RowKernel& kernel, const PhasePoints& targets,
                           const PhasePoints& sources, const Eigen::MatrixXcd& z,
                           Eigen::MatrixXcd& out) const {
  const int nt = this->targets(), ns = this->sources(), cols = static_cast<int>(z.cols());
  if (z.rows() != ns || cols > 3) throw std::logic_error("RowKernelPairs::apply: shapes");
  // Three accumulated columns always (those past z.cols() with z = 0, never read).
  std::vector<double> acc(static_cast<std::size_t>(6) * nt, 0.0);
  double zr[3] = {}, zi[3] = {};
  for (int j = 0; j < ns; ++j) {
    for (int c = 0; c < cols; ++c) zr[c] = z(j, c).real(), zi[c] = z(j, c).imag();
    kept_pairs_apply3(nt, sources.ph_re(j), sources.ph_im(j), sources.m(j), sources.inv_m(j),
                      targets.ph_re.data(), targets.ph_im.data(), targets.m.data(),
                      targets.inv_m.data(), &rho1_re_(0, j), &rho1_im_(0, j), &rho2_re_(0, j),
                      &rho2_im_(0, j), &pole_(0, j), zr, zi, acc.data(), acc.data() + nt,
                      acc.data() + 2 * nt, acc.data() + 3 * nt, acc.data() + 4 * nt,
                      acc.data() + 5 * nt);
  }
  out.resize(nt, cols);
  for (int c = 0; c < cols; ++c) {
    for (int i = 0; i < nt; ++i)
      out(i, c) = cdouble(acc[2 * c * nt + i], acc[(2 * c + 1) * nt + i]);
  }
  // The near pairs (0 in the columns above).
  std::vector<double> nr, ni;
  near_values(kernel, nr, ni);
  for (std::size_t p = 0; p < nr.size(); ++p) {
    const Eigen::Index i = near_index_[p] % nt, j = near_index_[p] / nt;
    out.row(i) += cdouble(nr[p], ni[p]) * z.row(j);
  }
}

}  // namespace bladerow::detail
