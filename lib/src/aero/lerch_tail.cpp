#include "aero/lerch_tail.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aero/simd_clones.hpp"

namespace bladerow::detail {

using cdouble = std::complex<double>;

namespace {

constexpr double kEulerGamma = 0.57721566490153286061;
constexpr int kBernoulliEven = 33;  // B_0, B_2, ..., B_64
// B_{2k}, k = 0 .. 32 (exact rationals rounded to double).
constexpr double kB2k[kBernoulliEven] = {1,
                                         0.16666666666666666,
                                         -0.033333333333333333,
                                         0.023809523809523808,
                                         -0.033333333333333333,
                                         0.07575757575757576,
                                         -0.2531135531135531,
                                         1.1666666666666667,
                                         -7.0921568627450977,
                                         54.971177944862156,
                                         -529.12424242424242,
                                         6192.123188405797,
                                         -86580.253113553117,
                                         1425517.1666666667,
                                         -27298231.067816094,
                                         601580873.9006424,
                                         -15116315767.092157,
                                         429614643061.16669,
                                         -13711655205088.332,
                                         488332318973593.19,
                                         -19296579341940068,
                                         8.4169304757368256e+17,
                                         -4.0338071854059454e+19,
                                         2.1150748638081993e+21,
                                         -1.2086626522296526e+23,
                                         7.5008667460769642e+24,
                                         -5.0387781014810688e+26,
                                         3.6528776484818122e+28,
                                         -2.8498769302450882e+30,
                                         2.3865427499683627e+32,
                                         -2.1399949257225335e+34,
                                         2.0500975723478097e+36,
                                         -2.0938005911346379e+38};

// zeta(s, a) for s = 2 .. s_max into out[s - 2]: Euler-Maclaurin after the direct terms
// i < N, x0 = a + N >= s_max + 20, ten correction terms: the ratio of consecutive terms is
// ~((s + 2k)/(2 pi x0))^2 < 1/(2 pi)^2, so the remainder is < 1e-16 of the first correction.
void hurwitz_batch(double a, int s_max, double* out) {
  const int N = std::max(0, static_cast<int>(std::ceil(s_max + 20.0 - a)));
  for (int s = 2; s <= s_max; ++s) out[s - 2] = 0.0;
  for (int i = 0; i < N; ++i) {
    const double inv = 1.0 / (a + i);
    double p = inv * inv;
    for (int s = 2; s <= s_max; ++s, p *= inv) out[s - 2] += p;
  }
  const double x0 = a + N, ix = 1.0 / x0, ix2 = ix * ix;
  double xs = ix;  // x0^{1-s}
  for (int s = 2; s <= s_max; ++s) {
    xs *= ix;
    const double lead = xs * x0;  // x0^{1-s}
    double sum = lead / (s - 1) + 0.5 * xs;
    // B_{2k}/(2k)! s (s+1) ... (s+2k-2) x0^{-s-2k+1}
    double term = xs * ix * s;  // k = 1: s x0^{-s-1}, times B_2/2!
    double fact = 2.0;
    for (int k = 1; k <= 10; ++k) {
      sum += kB2k[k] / fact * term;
      term *= (s + 2.0 * k - 1.0) * (s + 2.0 * k) * ix2;
      fact *= (2.0 * k + 1.0) * (2.0 * k + 2.0);
    }
    out[s - 2] += sum;
  }
}

// B_p(x), p = 1 .. P, into out[p - 1], for 0 < x <= 1, from the expansion about 1/2
// (B_p(x) = sum_i C(p, i) B_i(1/2) (x - 1/2)^{p-i}, B_i(1/2) = (2^{1-i} - 1) B_i, odd i
// vanish): |x - 1/2| <= 1/2 keeps the terms within a few units of the result.
void bernoulli_polynomials(double x, int P, double* out) {
  if (P > 2 * (kBernoulliEven - 1)) throw std::invalid_argument("bernoulli_polynomials: order");
  const double y = x - 0.5;
  std::vector<double> h(P + 1, 0.0), ypow(P + 1, 1.0), row(P + 1, 0.0);
  for (int i = 0; i <= P; i += 2) h[i] = (std::ldexp(1.0, 1 - i) - 1.0) * kB2k[i / 2];
  for (int i = 1; i <= P; ++i) ypow[i] = ypow[i - 1] * y;
  row[0] = 1.0;  // Pascal's row C(p, .)
  for (int p = 1; p <= P; ++p) {
    for (int i = p; i > 0; --i) row[i] += row[i - 1];
    double s = 0.0;
    for (int i = 0; i <= p; i += 2) s += row[i] * h[i] * ypow[p - i];
    out[p - 1] = s;
  }
}

}  // namespace

double hurwitz_zeta(int s, double a) {
  if (s < 2 || !(a > 0.0)) throw std::invalid_argument("hurwitz_zeta: s >= 2, a > 0");
  std::vector<double> out(s - 1);
  hurwitz_batch(a, s, out.data());
  return out[s - 2];
}

// psi(a) = psi(a + N) - sum_{i < N} 1/(a + i), x = a + N >= 12, the asymptotic series
// ln x - 1/(2x) - sum_k B_{2k}/(2k x^{2k}) (8 terms: < 1e-17 at x >= 12).
double digamma(double a) {
  if (!(a > 0.0)) throw std::invalid_argument("digamma: a > 0");
  double shift = 0.0, x = a;
  while (x < 12.0) shift += 1.0 / x++;
  const double ix2 = 1.0 / (x * x);
  double s = 0.0, p = ix2;
  for (int k = 1; k <= 8; ++k, p *= ix2) s += kB2k[k] / (2.0 * k) * p;
  return std::log(x) - 0.5 / x - s - shift;
}

void lerch_zeta_table(double a, int m_lo, int m_hi, double* out) {
  if (m_lo > 0 || m_hi < 2 || !(a > 0.0)) throw std::invalid_argument("lerch_zeta_table");
  // m <= 0: zeta(-k, a) = zeta(-k, a') - sum_{i < N0} (a' + i)^k, a = a' + N0, 0 < a' <= 1.
  const int K = -m_lo, N0 = std::max(0, static_cast<int>(std::ceil(a)) - 1);
  const double a1 = a - N0;
  std::vector<double> B(K + 1);
  bernoulli_polynomials(a1, K + 1, B.data());
  for (int k = 0; k <= K; ++k) out[-k - m_lo] = -B[k] / (k + 1);
  for (int i = 0; i < N0; ++i) {
    const double x = a1 + i;
    double p = 1.0;
    for (int k = 0; k <= K; ++k, p *= x) out[-k - m_lo] -= p;
  }
  out[1 - m_lo] = -digamma(a);
  hurwitz_batch(a, m_hi, out + (2 - m_lo));
}

void far_factor_series(double kappa, double c, double n, double z, double ssg, int J, cdouble* X) {
  const int L = J + 2;  // delta, em1 to u^{J+1} (omega/u shifts em1 by one)
  const double k2 = kappa * kappa;
  std::vector<double> delta(L, 0.0), isq(L, 0.0), dN(L, 0.0), E(L, 0.0);
  // sqrt(1 - v) = sum C(1/2, k) (-v)^k, 1/sqrt(1 - v) = sum C(-1/2, k) (-v)^k, v = kappa^2 u^2;
  // delta = (1 - sqrt(1 - v))/u: the coefficient of u^{2k-1} is -C(1/2, k) (-kappa^2)^k.
  double ch = 1.0, cm = 1.0, pk = 1.0;  // C(1/2, k), C(-1/2, k), (-kappa^2)^k
  for (int k = 0; 2 * k <= L; ++k) {
    if (2 * k < L) isq[2 * k] = cm * pk;
    if (k > 0 && 2 * k - 1 < L) delta[2 * k - 1] = -ch * pk;
    ch *= (0.5 - k) / (k + 1);
    cm *= (-0.5 - k) / (k + 1);
    pk *= -k2;
  }
  // dN = -delta (c^2 / sqrt(1 - v) + n^2)
  for (int j = 0; j < L; ++j) {
    double s = n * n * delta[j];
    for (int i = 0; i <= j; ++i) s += delta[i] * c * c * isq[j - i];
    dN[j] = -s;
  }
  // E = e^{delta z}: E_m = (1/m) sum_{k=1}^{m} k S_k E_{m-k}, S = delta z (S_0 = 0).
  E[0] = 1.0;
  for (int m = 1; m < L; ++m) {
    double s = 0.0;
    for (int k = 1; k <= m; ++k) s += k * delta[k] * z * E[m - k];
    E[m] = s / m;
  }
  const double wr = n * n - c * c, wi = 2.0 * ssg * n * c;  // omega
  for (int j = 0; j <= J; ++j) {
    double s = dN[j];  // dN + em1 dN, em1 = E - 1 (em1_0 = 0)
    for (int i = 1; i <= j; ++i) s += E[i] * dN[j - i];
    X[j] = cdouble(s + wr * E[j + 1], wi * E[j + 1]);
  }
}

LerchTail lerch_tail(const cdouble* b, int J, cdouble w, int n_neg) {
  LerchTail out;
  out.m_lo = -n_neg;
  std::vector<cdouble> W(J + n_neg + 1);  // w^k / k!
  W[0] = 1.0;
  for (std::size_t k = 1; k < W.size(); ++k) W[k] = W[k - 1] * w / static_cast<double>(k);
  out.cr.assign(J + n_neg + 1, 0.0);
  out.ci.assign(J + n_neg + 1, 0.0);
  for (int m = -n_neg; m <= J; ++m) {
    cdouble s(0.0);
    for (int j = std::max(m, 0); j <= J; ++j) s += b[j] * W[j - m];
    out.cr[m + n_neg] = s.real();
    out.ci[m + n_neg] = s.imag();
  }
  const cdouble lw = std::log(-w);
  cdouble lam = -b[0] / w;
  double psi = -kEulerGamma;  // psi(j)
  for (int j = 1; j <= J; ++j) {
    lam += b[j] * (psi - lw) * W[j - 1];
    psi += 1.0 / j;
  }
  out.lambda = lam;
  return out;
}

namespace {

// sum z_i a_i and sum z_i b_i in four interleaved partial sums (a loop the compiler
// vectorises without reassociating).
BLADEROW_SIMD_CLONES
void dot2(const double* z, const double* a, const double* b, std::size_t n, double& ra,
          double& rb) {
  double sa[4] = {0.0, 0.0, 0.0, 0.0}, sb[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (int l = 0; l < 4; ++l) {
      sa[l] += z[i + l] * a[i + l];
      sb[l] += z[i + l] * b[i + l];
    }
  }
  for (int l = 0; i + l < n; ++l) {
    sa[l] += z[i + l] * a[i + l];
    sb[l] += z[i + l] * b[i + l];
  }
  ra = (sa[0] + sa[1]) + (sa[2] + sa[3]);
  rb = (sb[0] + sb[1]) + (sb[2] + sb[3]);
}

}  // namespace

cdouble lerch_tail_value(const LerchTail& tail, const double* Z, int m_lo) {
  double re, im;
  dot2(Z + (tail.m_lo - m_lo), tail.cr.data(), tail.ci.data(), tail.cr.size(), re, im);
  return tail.lambda + cdouble(re, im);
}

}  // namespace bladerow::detail
