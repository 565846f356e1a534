#include "aero/subsonic_kernel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "aero/lerch_tail.hpp"
#include "aero/simd_clones.hpp"

namespace bladerow::detail {

using cdouble = std::complex<double>;

namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kEulerGamma = 0.57721566490153286061;
// Modes kept until e^{-|sigma| |t| cos xi''} < e^{-36} = 2.3e-16: the far sum is ~X e^{-s0 z}/
// (1 - e^{-ds z}) with a slowly varying mode factor X, so the relative truncation is ~e^{-36}
// (session 8: 40; the two agree to ~1e-15, test RowDifferenceEqualsDirectModeSum).
constexpr double kDecay = 36.0;
constexpr long kMaxModes = 400000;
// The closed-form tail of the far modes (lerch_tail.hpp): from |sigma| >= max(8 kappa, ds/4)
// on (kappa u <= 1/8: the u-series of the mode factor, radius 1/kappa, truncated after
// kTailTerms = 20 terms leaves ~(1/7)^20 = 2e-17 of it; a >= 1/4 keeps zeta(m, a) <= 4^m), on
// a side whose tail starts at |sigma_I| with |sigma_I| |t| <= kTailTau (the w-series' terms
// reach ~e^{a |w| (1 + cos xi'')} of their sum: <= e^6 ulps) and ds |t| <= kTailW (the
// w-series converges like (|w|/(2 pi))^n: ~36 negative orders), and only where the direct sum
// would need more than kTailMinModes modes beyond the tail's start (below, it is cheaper).
constexpr double kTailRho = 8.0, kTailTau = 3.0, kTailW = 2.0, kTailMinModes = 24.0;
constexpr int kTailTerms = 20;

// The negative orders the w-series needs at |w| with a |w| <= x: its terms fall like
// (|w|/(2 pi))^N (the Bernoulli polynomials) and x^N/N! (their growth in a).
int tail_negative_orders(double w_abs, double x) {
  double p = 1.0, q = 1.0;
  int N = 0;
  while ((p > 1e-18 || q > 1e-18) && N < 58) {
    ++N;
    p *= w_abs / kTwoPi;
    q *= x / N;
  }
  return N + 2;
}

// The chord point's tail coefficients of both sides (lerch_tail), kept per thread for the
// last transformed problem (kappa, lattice) and chord point: every phase of a row reuses them.
struct TailPoints {
  double kappa = -1.0, s2 = 0.0, xi2 = 0.0;
  std::unordered_map<double, std::array<LerchTail, 2>> points;
};

const std::array<LerchTail, 2>& tail_point(const SubsonicFrame& f, double as_max, double t) {
  thread_local TailPoints cache;
  if (cache.kappa != f.kappa || cache.s2 != f.s2 || cache.xi2 != f.xi2 ||
      cache.points.size() > 4096) {
    cache.points.clear();
    cache.kappa = f.kappa;
    cache.s2 = f.s2;
    cache.xi2 = f.xi2;
  }
  auto it = cache.points.find(t);
  if (it != cache.points.end()) return it->second;
  const double c = std::cos(f.xi2), n = std::sin(f.xi2), ds = kTwoPi / f.s2;
  const double z = std::abs(t) * c, st = t > 0.0 ? 1.0 : -1.0;
  const int n_neg =
      tail_negative_orders(ds * std::abs(t), std::min(kTailTau, as_max * std::abs(t)));
  std::array<LerchTail, 2> tails;
  cdouble b[kTailTerms + 1];
  for (int side = 0; side < 2; ++side) {
    const double sg = side == 0 ? 1.0 : -1.0;
    far_factor_series(f.kappa, c, n, z, st * sg, kTailTerms, b);
    double scale = 1.0;
    for (int j = 0; j <= kTailTerms; ++j, scale /= ds) b[j] *= scale;
    tails[side] = lerch_tail(b, kTailTerms, ds * cdouble(-z, sg * t * n), n_neg);
  }
  return cache.points.emplace(t, std::move(tails)).first->second;
}

// Gamma = sqrt(sigma^2 - kappa^2), Re >= 0; i sqrt(kappa^2 - sigma^2) on the cut-on side.
cdouble helmholtz_gamma(double sigma, double kappa) {
  const double as = std::abs(sigma);
  if (as >= kappa) return {std::sqrt((as - kappa) * (as + kappa)), 0.0};
  return {0.0, std::sqrt((kappa - as) * (kappa + as))};
}

// N(G) = (i sigma c + G st n)^2 / G.
cdouble mode_factor(double sigma, cdouble G, double c, double n, double st) {
  const cdouble v = cdouble(0.0, sigma * c) + G * (st * n);
  return v * v / G;
}

// One mode with |sigma| <= 2 kappa of sum_n e^{i n beta'} [F_H - F_L] on the chord point t
// (without -1/(2 s'')): e^{i sigma t n''} [e^{-Gamma z} N(Gamma) - e^{-|sigma| z} N(|sigma|)],
// z = |t| c'', given L = e^{i sigma t n'' - |sigma| z} (from the far chains' starts). Cut off
// (|sigma| > kappa): e^{i sigma t n'' - Gamma z} = L e^{(|sigma| - Gamma) z}, |sigma| - Gamma =
// kappa^2/(|sigma| + Gamma); cut on: a unit phasor.
cdouble near_mode(double sigma, double kappa, double t, double c, double n, cdouble L) {
  const double st = t > 0.0 ? 1.0 : -1.0, z = std::abs(t) * c, as = std::abs(sigma);
  const cdouble G = helmholtz_gamma(sigma, kappa);
  const cdouble H = as > kappa ? L * std::exp(kappa * kappa / (as + G.real()) * z)
                               : std::polar(1.0, sigma * t * n - G.imag() * z);
  cdouble d = H * mode_factor(sigma, G, c, n, st);
  if (as > 0.0) d -= L * mode_factor(sigma, cdouble(as, 0.0), c, n, st);
  return d;
}

// 1/x as conj(x)/|x|^2 (no overflow guard: |x| within e^{-300} .. e^{300} here; std::complex
// division goes through libgcc's scaled __divdc3).
cdouble reciprocal(cdouble x) {
  const double q = 1.0 / std::norm(x);
  return {x.real() * q, -x.imag() * q};
}

// base^p, p >= 0, by squaring.
cdouble power(cdouble base, long p) {
  cdouble out(1.0);
  for (; p > 0; p >>= 1, base *= base) {
    if (p & 1) out *= base;
  }
  return out;
}

// int_{-inf}^{-2} e^{i khat t} (mode, t < 0) dt for one mode (without -1/(2 s'')).
cdouble mode_upstream(double sigma, double kappa, double khat, double c, double n) {
  const double as = std::abs(sigma);
  auto piece = [&](cdouble G) {
    const cdouble lam = sigma * n - cdouble(0.0, 1.0) * G * c;  // e^{i lam t}, t < 0
    const cdouble q = khat + lam;
    return mode_factor(sigma, G, c, n, -1.0) * std::exp(cdouble(0.0, -2.0) * q) /
           (cdouble(0.0, 1.0) * q);
  };
  cdouble out = piece(helmholtz_gamma(sigma, kappa));
  if (as > 0.0) out -= piece(cdouble(as, 0.0));
  return out;
}

// The mode numbers m with |sigma_m| <= sigma_max, sigma_m = (beta + 2 pi m)/s.
void mode_range(double beta, double s, double sigma_max, long& m_lo, long& m_hi) {
  m_lo = static_cast<long>(std::floor((-sigma_max * s - beta) / kTwoPi));
  m_hi = static_cast<long>(std::ceil((sigma_max * s - beta) / kTwoPi));
  if (m_hi - m_lo > kMaxModes) {
    // Inside check_subsonic_domain's limits, but only at gaps of ~10^3 chords and more
    // (docs/compressible.md §8): an input error naming the field, not a failure.
    throw std::invalid_argument("gap_chord: the subsonic cascade's modal sum needs " +
                                std::to_string(m_hi - m_lo) + " modes (more than " +
                                std::to_string(kMaxModes) +
                                ") at this gap, k and M (transformed "
                                "gap " +
                                std::to_string(s) +
                                " semichords); use a smaller gap_chord (an isolated "
                                "aerofoil is the large-gap limit, docs/compressible.md §8)");
  }
}

}  // namespace

double SubsonicFrame::transformed_phase(double beta) const {
  const double b = std::fmod(beta - mu * s * std::sin(stagger), kTwoPi);
  return b < 0.0 ? b + kTwoPi : b;
}

SubsonicFrame subsonic_frame(double gap_semichords, double stagger, double k, double mach) {
  SubsonicFrame f;
  f.mach = mach;
  f.B = std::sqrt((1.0 - mach) * (1.0 + mach));
  const double B2 = f.B * f.B;
  f.k = k;
  f.mu = mach * mach * k / B2;
  f.kappa = mach * k / B2;
  f.khat = k / B2;
  f.s = gap_semichords;
  f.stagger = stagger;
  const double sx = std::sin(stagger), cy = f.B * std::cos(stagger);
  f.s2 = gap_semichords * std::hypot(sx, cy);
  f.xi2 = std::atan2(sx, cy);
  return f;
}

void isolated_split(double kappa, double R, double& a, cdouble& e) {
  if (kappa == 0.0) {
    a = 0.0;
    e = 0.0;
    return;
  }
  const double z = kappa * R;
  double j = 0.0, y = 0.0;  // J1(z)/z and Y1reg(z)/z
  if (z <= 5.0) {
    // J1(z)/z = (1/2) sum (-1)^k (z/2)^{2k} / (k! (k+1)!),
    // Y1reg(z)/z = -(1/(2 pi)) sum (-1)^k (psi(k+1) + psi(k+2)) (z/2)^{2k} / (k! (k+1)!).
    const double q = -0.25 * z * z;
    double term = 1.0, psi1 = -kEulerGamma, psi2 = 1.0 - kEulerGamma;
    for (int k = 0; k < 60; ++k) {
      if (k > 0) {
        term *= q / (static_cast<double>(k) * (k + 1));
        psi1 += 1.0 / k;
        psi2 += 1.0 / (k + 1);
      }
      j += 0.5 * term;
      y += -(psi1 + psi2) * term / kTwoPi;
      if (std::abs(term) < 1e-18 && k > 2) break;
    }
  } else {
    const double J1 = std::cyl_bessel_j(1.0, z), Y1 = std::cyl_neumann(1.0, z);
    j = J1 / z;
    y = (Y1 + 2.0 / (M_PI * z) - (2.0 / M_PI) * std::log(0.5 * z) * J1) / z;
  }
  const double k2 = kappa * kappa;
  a = -(k2 / kTwoPi) * j;
  e = a * std::log(0.5 * kappa) - cdouble(0.0, 0.25 * k2 * j) - 0.25 * k2 * y;
}

IsolatedDifference isolated_difference(const SubsonicFrame& frame) {
  const double L = 2.0;
  int n = static_cast<int>(std::ceil(48.0 + 5.0 * (frame.kappa + frame.khat)));
  n += n % 2;
  const std::vector<double> t = ChebSeries::nodes(n, L);
  std::vector<cdouble> av(n), ev(n), at(n), et(n);
  for (int j = 0; j < n; ++j) {
    double a;
    cdouble e;
    isolated_split(frame.kappa, std::abs(t[j]), a, e);
    const cdouble ph = frame.B * std::exp(cdouble(0.0, frame.khat * t[j]));
    av[j] = a;
    ev[j] = e;
    at[j] = ph * a;
    et[j] = ph * e;
  }
  IsolatedDifference out;
  out.A = ChebSeries(av, L).integral(0.0);
  const ChebSeries E = ChebSeries(ev, L).integral(0.0);
  std::vector<cdouble> aq(n);
  for (int j = 0; j < n; ++j) aq[j] = out.A(t[j]) / t[j];
  const ChebSeries Aq = ChebSeries(aq, L).integral(0.0);
  std::vector<cdouble> sm(n);
  for (int j = 0; j < n; ++j) sm[j] = E(t[j]) - Aq(t[j]);
  out.Sm = ChebSeries(sm, L);
  out.Atil = ChebSeries(at, L).integral(0.0);
  std::vector<cdouble> atq(n);
  for (int j = 0; j < n; ++j) atq[j] = out.Atil(t[j]) / t[j];
  out.Calli = ChebSeries(atq, L).integral(0.0);
  out.Giso = ChebSeries(et, L).integral(0.0);
  return out;
}

RowDifference::RowDifference(const SubsonicFrame& frame, double beta_transformed)
    : f_(frame), beta_(beta_transformed), c_(std::cos(frame.xi2)), n_(std::sin(frame.xi2)) {
  resonance_ = std::numeric_limits<double>::infinity();
  if (f_.kappa > 0.0) {
    long lo, hi;
    mode_range(beta_, f_.s2, f_.kappa + kTwoPi / f_.s2, lo, hi);
    for (long m = lo; m <= hi; ++m) {
      const double sigma = (beta_ + kTwoPi * m) / f_.s2;
      resonance_ = std::min(resonance_, std::abs(helmholtz_gamma(sigma, f_.kappa)) / f_.kappa);
    }
  }
  // The far modes |sigma| > 2 kappa: m >= m_far_[0] and m <= m_far_[1].
  m_far_[0] = static_cast<long>(std::floor((2.0 * f_.kappa * f_.s2 - beta_) / kTwoPi)) + 1;
  m_far_[1] = static_cast<long>(std::ceil((-2.0 * f_.kappa * f_.s2 - beta_) / kTwoPi)) - 1;
  // The closed-form tails start at the first far mode with |sigma| >= tail_floor_ (a side's
  // |sigma_i| = |sigma_0| + i ds).
  ds_ = kTwoPi / f_.s2;
  tail_floor_ = std::max(kTailRho * f_.kappa, 0.25 * ds_);
  for (int side = 0; side < 2; ++side) {
    const long step = side == 0 ? 1 : -1;
    auto as_of = [&](long i) {
      return std::abs((beta_ + kTwoPi * (m_far_[side] + i * step)) / f_.s2);
    };
    long i = std::max(0L, static_cast<long>(std::ceil((tail_floor_ - as_of(0)) / ds_)));
    if (as_of(i) < tail_floor_) ++i;  // rounding
    tail_i_[side] = i;
    tail_a_[side] = as_of(i) / ds_;
  }
  tail_neg_ = tail_negative_orders(kTailW, kTailTau);
}

// Near blade 0 (few (mode, point) pairs of the far sum are elsewhere): side's tail there.
bool RowDifference::closed_form_side(int side, double t) const {
  const double at = std::abs(t), as = tail_a_[side] * ds_;
  return f_.kappa > 0.0 && at * as <= kTailTau && at * ds_ <= kTailW &&
         kDecay / (at * c_) >= as + kTailMinModes * ds_;
}

// The far modes of one side at t: the first tail_i_ directly (far_modes), the rest in closed
// form; count = the direct sum's modes on this side (more than tail_i_ at a closed-form point).
cdouble RowDifference::closed_far(int side, double t, cdouble r, long count, cdouble E0) const {
  const long head = std::min(count, tail_i_[side]);
  cdouble sum = head > 0 ? far_modes(side, 0, head, t, r, E0) : cdouble(0.0);
  std::vector<double>& Z = zeta_[side];
  if (Z.empty()) {
    Z.resize(tail_neg_ + kTailTerms + 1);
    lerch_zeta_table(tail_a_[side], -tail_neg_, kTailTerms, Z.data());
  }
  const std::array<LerchTail, 2>& tails = tail_point(f_, tail_floor_ + ds_, t);
  return sum + lerch_tail_value(tails[side], Z.data(), -tail_neg_);
}

cdouble RowDifference::operator()(double t) const {
  if (f_.kappa == 0.0) return 0.0;
  const double c = c_, n = n_, z = std::abs(t) * c;
  const double sigma_max = std::max(f_.kappa * 1.5 + kTwoPi / f_.s2, kDecay / z);
  long lo, hi;
  mode_range(beta_, f_.s2, sigma_max, lo, hi);
  const long m_up = m_far_[0], m_dn = m_far_[1];
  // Side 0: m = up0 .. hi (sigma > 2 kappa); side 1: m = dn0 down to lo (sigma < -2 kappa).
  const long up0 = std::max(lo, m_up), dn0 = std::min(hi, m_dn);
  // E = e^{i sigma t n'' - |sigma| z} = e^{sigma v} (sigma > 0), conj(e^{|sigma| v})
  // (sigma < 0), v = -z + i t n''; the step of side 0 r = e^{ds v}, side 1's its conjugate
  // (ds = 2 pi / s''). Side 1's start from side 0's: |sigma_dn0| = K ds - sigma_up0, K = up0 -
  // dn0, so e^{|sigma_dn0| v} = r^K / E_up (one complex exponential per point, not two).
  const double ds = ds_, s_up = (beta_ + kTwoPi * up0) / f_.s2;
  const cdouble v(-z, t * n), r = std::exp(ds * v), E_up = std::exp(s_up * v);
  const cdouble E_dn = s_up * z < 300.0
                           ? std::conj(power(r, up0 - dn0) * reciprocal(E_up))
                           : std::conj(std::exp(-((beta_ + kTwoPi * dn0) / f_.s2) * v));
  // The modes with |sigma| <= 2 kappa (m_dn < m < m_up), their e^{i sigma t n'' - |sigma| z}
  // stepped from the chains' starts by 1/r (sigma > 0) and 1/conj(r) (sigma <= 0).
  cdouble sum(0.0);
  const long m_a = std::max(lo, m_dn + 1), m_b = std::min(hi, m_up - 1);
  if (m_a <= m_b) {  // then up0 = m_up and dn0 = m_dn
    const cdouble rinv = reciprocal(r);
    cdouble L = E_up;
    for (long m = m_up - 1; m >= m_a; --m) {
      L *= rinv;
      const double sigma = (beta_ + kTwoPi * m) / f_.s2;
      if (sigma <= 0.0) break;
      if (m <= m_b) sum += near_mode(sigma, f_.kappa, t, c, n, L);
    }
    L = E_dn;
    for (long m = m_dn + 1; m <= m_b; ++m) {
      L *= std::conj(rinv);
      const double sigma = (beta_ + kTwoPi * m) / f_.s2;
      if (sigma > 0.0) break;
      if (m >= m_a) sum += near_mode(sigma, f_.kappa, t, c, n, L);
    }
  }
  const long count0 = hi - up0 + 1, count1 = dn0 - lo + 1;
  if (count0 > 0) {
    sum += up0 == m_up && count0 > tail_i_[0] && closed_form_side(0, t)
               ? closed_far(0, t, r, count0, E_up)
               : far_modes(0, up0 - m_up, count0, t, r, E_up);
  }
  if (count1 > 0) {
    sum += dn0 == m_dn && count1 > tail_i_[1] && closed_form_side(1, t)
               ? closed_far(1, t, std::conj(r), count1, E_dn)
               : far_modes(1, m_dn - dn0, count1, t, std::conj(r), E_dn);
  }
  return -f_.B / (2.0 * f_.s2) * sum;
}

void RowDifference::extend_far(int side, long count) const {
  FarModes& v = far_[side];
  const long have = static_cast<long>(v.delta.size());
  if (have >= count) return;
  const double c2 = c_ * c_, n2 = n_ * n_, kap = f_.kappa, k2 = kap * kap;
  const long step = side == 0 ? 1 : -1, m0 = m_far_[side];
  const double wr = n2 - c2, wq = 2.0 * (step > 0 ? 1.0 : -1.0) * n_ * c_;
  const std::size_t cap = static_cast<std::size_t>(std::max(count, 2 * have));
  v.delta.reserve(cap);
  v.dN.reserve(cap);
  v.P.reserve(cap);
  v.Q.reserve(cap);
  for (long i = have; i < count; ++i) {
    const double as = std::abs((beta_ + kTwoPi * (m0 + i * step)) / f_.s2);
    const double g = std::sqrt((as - kap) * (as + kap)), ag = as + g;
    const double inv = 1.0 / (g * ag), delta = k2 * g * inv;
    const double dN = -delta * (c2 * as * ag * inv + n2);
    v.delta.push_back(delta);
    v.dN.push_back(dN);
    v.P.push_back(dN + as * wr);
    v.Q.push_back(as * wq);
  }
}

namespace {

// sum_i E_i X_i over the far modes i = 0 .. count - 1 of one side at one chord point, in real
// arithmetic: X_i = dN_i + em1_i (P_i + i st Q_i) (extend_far), em1_i = e^{delta_i z} - 1,
// E_i = E_0 r^i. Every |delta_i z| < 0.03 (the caller takes the others): em1 by its Taylor
// polynomial of degree 8 (relative error < 2e-18), or 5 when every delta_i z < 2e-3. Four
// interleaved chains E_{i+4} = E_i r^4, a branch-free loop the compiler vectorises (the FMA clone:
// four modes per instruction).
BLADEROW_SIMD_CLONES
void far_sum(const double* delta, const double* dN, const double* P, const double* Q, long count,
             double z, double st, cdouble E0, cdouble r, double& out_re, double& out_im) {
  constexpr double c2 = 1.0 / 2, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720,
                   c7 = 1.0 / 5040, c8 = 1.0 / 40320;
  const cdouble r2 = r * r, r4 = r2 * r2;
  const cdouble E1 = E0 * r, E2 = E0 * r2, E3 = E1 * r2;
  double er[4] = {E0.real(), E1.real(), E2.real(), E3.real()};
  double ei[4] = {E0.imag(), E1.imag(), E2.imag(), E3.imag()};
  double sr[4] = {0.0, 0.0, 0.0, 0.0}, si[4] = {0.0, 0.0, 0.0, 0.0};
  const double r4r = r4.real(), r4i = r4.imag();
  // delta falls along the run, so x = delta z <= delta_0 z: below 2e-3 the degree-5 polynomial
  // is enough (truncation x^5/6! < 5e-17 relative); the flag is loop-invariant (the compiler
  // unswitches the loop).
  const bool short_series = count > 0 && delta[0] * z < 2e-3;
  auto expm1_series = [&](double x) {
    if (short_series) return x * (1.0 + x * (c2 + x * (c3 + x * (c4 + x * c5))));
    return x * (1.0 + x * (c2 + x * (c3 + x * (c4 + x * (c5 + x * (c6 + x * (c7 + x * c8)))))));
  };
  long i = 0;
  for (; i + 4 <= count; i += 4) {
    for (int l = 0; l < 4; ++l) {
      const double x = delta[i + l] * z;
      const double em1 = expm1_series(x);
      const double xr = dN[i + l] + em1 * P[i + l], xi = st * (em1 * Q[i + l]);
      sr[l] += er[l] * xr - ei[l] * xi;
      si[l] += er[l] * xi + ei[l] * xr;
      const double t0 = er[l] * r4r - ei[l] * r4i;
      ei[l] = er[l] * r4i + ei[l] * r4r;
      er[l] = t0;
    }
  }
  for (int l = 0; i + l < count; ++l) {  // the last count % 4 modes, chain l holds E_{i + l}
    const double x = delta[i + l] * z;
    const double em1 = expm1_series(x);
    const double xr = dN[i + l] + em1 * P[i + l], xi = st * (em1 * Q[i + l]);
    sr[l] += er[l] * xr - ei[l] * xi;
    si[l] += er[l] * xi + ei[l] * xr;
  }
  out_re = (sr[0] + sr[1]) + (sr[2] + sr[3]);
  out_im = (si[0] + si[1]) + (si[2] + si[3]);
}

}  // namespace

// count far modes m0 + i step (m0 = m_far_[side] + first step; all on one side: sgn sigma =
// step, |sigma| > 2 kappa) at the chord point t, in real arithmetic. With delta = kappa^2/(|sigma|
// + g), g = Gamma: the mode is E [(1 + em1) dN + NL em1], em1 = e^{delta z} - 1, dN = -delta
// (c^2 |sigma|/g + n^2), NL = (i sigma c + |sigma| st n)^2/|sigma| = |sigma| omega with the
// constant omega = (n^2 - c^2) + 2 i st sgn(sigma) n c, and E = e^{i sigma t n - |sigma| z} by
// recurrence in m (r the step of this side). delta, dN, P = dN + |sigma| (n^2 - c^2) and Q =
// 2 |sigma| sgn(sigma) n c do not depend on t (extend_far keeps them per phase), so the mode is
// E [dN + em1 (P + i st Q)]; delta falls with |sigma|, so the modes with delta z >= 0.03
// (std::expm1) come first and the rest go to far_sum.
cdouble RowDifference::far_modes(int side, long first, long count, double t, cdouble r,
                                 cdouble E0) const {
  extend_far(side, first + count);
  const double* delta = far_[side].delta.data() + first;
  const double* dN = far_[side].dN.data() + first;
  const double* P = far_[side].P.data() + first;
  const double* Q = far_[side].Q.data() + first;
  const double z = std::abs(t) * c_;
  const double st = t > 0.0 ? 1.0 : -1.0;
  cdouble E = E0;
  double sr = 0.0, si = 0.0;
  long i = 0;
  for (; i < count && delta[i] * z >= 0.03; ++i) {
    const double em1 = std::expm1(delta[i] * z);
    const double xr = dN[i] + em1 * P[i], xi = st * (em1 * Q[i]);
    sr += E.real() * xr - E.imag() * xi;
    si += E.real() * xi + E.imag() * xr;
    E *= r;
  }
  double tr = 0.0, ti = 0.0;
  if (i < count) far_sum(delta + i, dN + i, P + i, Q + i, count - i, z, st, E, r, tr, ti);
  return {sr + tr, si + ti};
}

cdouble RowDifference::upstream_tail() const {
  if (f_.kappa == 0.0) return 0.0;
  const double c = std::cos(f_.xi2), n = std::sin(f_.xi2);
  const double sigma_max = std::max(f_.kappa * 1.5 + kTwoPi / f_.s2, kDecay / (2.0 * c));
  long lo, hi;
  mode_range(beta_, f_.s2, sigma_max, lo, hi);
  cdouble sum(0.0);
  for (long m = lo; m <= hi; ++m) {
    sum += mode_upstream((beta_ + kTwoPi * m) / f_.s2, f_.kappa, f_.khat, c, n);
  }
  return -f_.B / (2.0 * f_.s2) * sum;
}

double bernstein_rho(double X, double Y, double L) {
  const cdouble z(X / L, Y / L);
  cdouble w = z + std::sqrt(z - 1.0) * std::sqrt(z + 1.0);
  return std::max(std::abs(w), 1.0 / std::abs(w));
}

}  // namespace bladerow::detail
