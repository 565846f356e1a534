#include "aero/subsonic_chebyshev.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "aero/simd_clones.hpp"

namespace bladerow::detail {

using cdouble = std::complex<double>;

std::vector<double> ChebSeries::nodes(int n, double L) {
  if (n < 2) throw std::invalid_argument("ChebSeries: n >= 2");
  std::vector<double> t(n);
  for (int j = 0; j < n; ++j) t[j] = L * std::cos((j + 0.5) * M_PI / n);
  return t;
}

namespace {

// The interpolation matrix of n Chebyshev-Gauss points: c = D f, D(k, j) = (2/n) cos(k theta_j)
// (row 0: 1/n), theta_j = (j + 1/2) pi / n (discrete orthogonality of T_k at the Gauss
// points). Per thread and n (a row's phases reuse the few panel sizes of one layout).
const std::vector<double>& interpolation_matrix(int n) {
  thread_local std::map<int, std::vector<double>> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  if (cache.size() >= 64) cache.clear();                   // bounded memory
  std::vector<double> D(static_cast<std::size_t>(n) * n);  // column j at D[j n]
  for (int j = 0; j < n; ++j) {
    const double th = (j + 0.5) * M_PI / n;
    for (int k = 0; k < n; ++k) {
      D[static_cast<std::size_t>(j) * n + k] = (k == 0 ? 1.0 / n : 2.0 / n) * std::cos(k * th);
    }
  }
  return cache.emplace(n, std::move(D)).first->second;
}

}  // namespace

ChebSeries::ChebSeries(const std::vector<cdouble>& values, double L) : L_(L) {
  const int n = static_cast<int>(values.size());
  if (n < 2) throw std::invalid_argument("ChebSeries: n >= 2");
  const std::vector<double>& D = interpolation_matrix(n);
  // c = D f column by column (independent lanes over k: the loop vectorises).
  std::vector<double> re(n, 0.0), im(n, 0.0);
  for (int j = 0; j < n; ++j) {
    const double* col = D.data() + static_cast<std::size_t>(j) * n;
    const double vr = values[j].real(), vi = values[j].imag();
    for (int k = 0; k < n; ++k) {
      re[k] += col[k] * vr;
      im[k] += col[k] * vi;
    }
  }
  c_.resize(n);
  for (int k = 0; k < n; ++k) c_[k] = cdouble(re[k], im[k]);
}

cdouble ChebSeries::operator()(double t) const {
  const double u = t / L_;
  cdouble b1(0.0), b2(0.0);
  for (int k = static_cast<int>(c_.size()) - 1; k >= 1; --k) {
    const cdouble b0 = 2.0 * u * b1 - b2 + c_[k];
    b2 = b1;
    b1 = b0;
  }
  return u * b1 - b2 + c_[0];
}

void ChebSeries::chop(double tol) {
  double big = 0.0;
  for (const cdouble& c : c_) big = std::max(big, std::abs(c));
  std::size_t n = c_.size();
  while (n > 2 && std::abs(c_[n - 1]) <= tol * big) --n;
  c_.resize(n);
}

ChebSeries ChebSeries::integral(double t0) const {
  // int T_0 = T_1, int T_1 = T_2 / 4 (+ const), int T_k = T_{k+1}/(2(k+1)) - T_{k-1}/(2(k-1)),
  // in u = t / L (hence the factor L).
  const int n = static_cast<int>(c_.size());
  ChebSeries out;
  out.L_ = L_;
  out.c_.assign(n + 1, cdouble(0.0));
  out.c_[1] += c_[0];
  if (n > 1) out.c_[2] += c_[1] / 4.0;
  for (int k = 2; k < n; ++k) {
    out.c_[k + 1] += c_[k] / (2.0 * (k + 1));
    out.c_[k - 1] -= c_[k] / (2.0 * (k - 1));
  }
  for (auto& c : out.c_) c *= L_;
  out.c_[0] -= out(t0);
  return out;
}

}  // namespace bladerow::detail

namespace bladerow::detail {

std::vector<double> PanelSeries::nodes(const std::vector<int>& counts, double L) {
  const int panels = static_cast<int>(counts.size());
  if (panels < 1 || panels % 2 == 0) throw std::invalid_argument("PanelSeries: odd panels");
  const double h = L / panels;
  std::vector<double> t;
  for (int p = 0; p < panels; ++p) {
    const double centre = -L + h * (2 * p + 1);
    for (double u : ChebSeries::nodes(counts[p], h)) t.push_back(centre + u);
  }
  return t;
}

PanelSeries::PanelSeries(const std::vector<cdouble>& values, const std::vector<int>& counts,
                         double L)
    : L_(L), h_(L / static_cast<double>(counts.size())) {
  std::size_t at = 0;
  for (int n : counts) {
    if (at + n > values.size()) throw std::invalid_argument("PanelSeries: too few values");
    const std::vector<cdouble> v(values.begin() + at, values.begin() + at + n);
    series_.emplace_back(v, h_);
    at += n;
  }
  if (at != values.size()) throw std::invalid_argument("PanelSeries: too many values");
  offset_.assign(counts.size(), cdouble(0.0));
}

int PanelSeries::panel_of(double t) const {
  const int P = static_cast<int>(series_.size());
  return std::clamp(static_cast<int>(std::floor((t + L_) / (2.0 * h_))), 0, P - 1);
}

cdouble PanelSeries::operator()(double t) const {
  const int p = panel_of(t);
  return series_[p](local(t, p)) + offset_[p];
}

PanelSeries PanelSeries::integral() const {
  PanelSeries out;
  out.L_ = L_;
  out.h_ = h_;
  cdouble carry(0.0);
  for (std::size_t p = 0; p < series_.size(); ++p) {
    out.series_.push_back(series_[p].integral(-h_));  // vanishes at the panel's left end
    out.offset_.push_back(carry);
    carry += out.series_.back()(h_);
  }
  return out;
}

#if defined(__GNUC__)
// Four doubles as one value (GCC/Clang vector extension: one AVX register in the FMA clone, two
// SSE2 registers in the baseline one); kChebBlock = 3 of them: enough independent recurrences
// to hide the FMA latency, few enough that the state (T_{k-1}, T_k, 2u and the two sums per
// lane) stays in registers (measured: 2 or 4 per block are 1.3-1.6x slower).
typedef double Lanes4 __attribute__((vector_size(32)));
constexpr int kLanes = kChebBlock / 4;
static_assert(kChebBlock % 4 == 0, "whole Lanes4 per block");

BLADEROW_SIMD_CLONES
void chebyshev_sums(const double* u, int count, const double* cr, const double* ci, int n,
                    double* sr, double* si) {
  for (int q0 = 0; q0 < count; q0 += kChebBlock) {
    // T_0 = 1, T_1 = u, T_{k+1} = 2 u T_k - T_{k-1}; s += c_k T_k as T_k is formed.
    Lanes4 x[kLanes], u2[kLanes], tm[kLanes], tk[kLanes], vr[kLanes], vi[kLanes];
    for (int v = 0; v < kLanes; ++v) {
      __builtin_memcpy(&x[v], u + q0 + 4 * v, sizeof(Lanes4));
      u2[v] = 2.0 * x[v];
      tm[v] = x[v] - x[v] + 1.0;
      tk[v] = x[v];
      vr[v] = tm[v] * cr[0];
      vi[v] = tm[v] * ci[0];
      if (n > 1) vr[v] += x[v] * cr[1], vi[v] += x[v] * ci[1];
    }
    for (int k = 2; k < n; ++k) {
      const double a = cr[k], c = ci[k];
      for (int v = 0; v < kLanes; ++v) {
        const Lanes4 tn = u2[v] * tk[v] - tm[v];
        tm[v] = tk[v];
        tk[v] = tn;
        vr[v] += tn * a;
        vi[v] += tn * c;
      }
    }
    for (int v = 0; v < kLanes; ++v) {
      __builtin_memcpy(sr + q0 + 4 * v, &vr[v], sizeof(Lanes4));
      __builtin_memcpy(si + q0 + 4 * v, &vi[v], sizeof(Lanes4));
    }
  }
}
#else
void chebyshev_sums(const double* u, int count, const double* cr, const double* ci, int n,
                    double* sr, double* si) {
  for (int q = 0; q < count; ++q) {
    const double x = u[q];
    double tm = 1.0, tk = x, vr = cr[0], vi = ci[0];
    if (n > 1) vr += x * cr[1], vi += x * ci[1];
    for (int k = 2; k < n; ++k) {
      const double tn = 2.0 * x * tk - tm;
      tm = tk, tk = tn;
      vr += tn * cr[k], vi += tn * ci[k];
    }
    sr[q] = vr, si[q] = vi;
  }
}
#endif

namespace {

// The antiderivative's coefficients c~ = Q f of the interpolant of n values on [-1, 1]
// (ChebSeries(values, 1).integral(-1)): Q = (the constant that makes it vanish at u = -1, from
// T_k(-1) = (-1)^k) x (term-by-term integration: int T_0 = T_1, int T_1 = T_2/4,
// int T_k = T_{k+1}/(2(k+1)) - T_{k-1}/(2(k-1))) x D. Column-major (n + 1) x n, per thread and
// n (a layout's few panel sizes).
const std::vector<double>& integral_matrix(int n) {
  thread_local std::map<int, std::vector<double>> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  if (cache.size() >= 64) cache.clear();  // bounded memory
  const std::vector<double>& D = interpolation_matrix(n);
  std::vector<double> Q(static_cast<std::size_t>(n + 1) * n, 0.0);
  for (int j = 0; j < n; ++j) {
    const double* c = D.data() + static_cast<std::size_t>(j) * n;
    double* q = Q.data() + static_cast<std::size_t>(j) * (n + 1);
    q[1] += c[0];
    if (n > 1) q[2] += c[1] / 4.0;
    for (int k = 2; k < n; ++k) {
      q[k + 1] += c[k] / (2.0 * (k + 1));
      q[k - 1] -= c[k] / (2.0 * (k - 1));
    }
    double left = 0.0;
    for (int k = 0; k <= n; ++k) left += (k % 2 == 0 ? 1.0 : -1.0) * q[k];
    q[0] -= left;
  }
  return cache.emplace(n, std::move(Q)).first->second;
}

// c = h Q f for a real column-major Q (rows x n) and complex f: independent lanes over rows.
BLADEROW_SIMD_CLONES
void apply_real(const double* Q, int rows, int n, const cdouble* f, double h, double* __restrict cr,
                double* __restrict ci) {
  for (int k = 0; k < rows; ++k) cr[k] = 0.0, ci[k] = 0.0;
  for (int j = 0; j < n; ++j) {
    const double* col = Q + static_cast<std::size_t>(j) * rows;
    const double vr = f[j].real(), vi = f[j].imag();
    for (int k = 0; k < rows; ++k) cr[k] += col[k] * vr, ci[k] += col[k] * vi;
  }
  for (int k = 0; k < rows; ++k) cr[k] *= h, ci[k] *= h;
}

}  // namespace

void PanelIntegral::assign(const cdouble* values, const std::vector<int>& counts, double L) {
  const int P = static_cast<int>(counts.size());
  const double h = L / P;
  start.resize(P);
  offset.resize(P);
  int total = 0;
  for (int p = 0; p < P; ++p) start[p] = total, total += counts[p] + 1;
  re.resize(total);
  im.resize(total);
  cdouble carry(0.0);
  const cdouble* f = values;
  for (int p = 0; p < P; ++p) {
    // Panel p's antiderivative in u = (t - centre) / h, vanishing at u = -1; its value at u = 1
    // (T_k(1) = 1) carries into the next panel's offset.
    const int n = counts[p];
    double* cr = re.data() + start[p];
    double* ci = im.data() + start[p];
    apply_real(integral_matrix(n).data(), n + 1, n, f, h, cr, ci);
    double rr = 0.0, ri = 0.0;
    for (int k = 0; k <= n; ++k) rr += cr[k], ri += ci[k];
    offset[p] = carry;
    carry += cdouble(rr, ri);
    f += n;
  }
}

PanelPoints::PanelPoints(const std::vector<int>& counts, double L,
                         const std::vector<double>& points)
    : counts_(counts), points_(points.size()) {
  const int P = static_cast<int>(counts.size());
  if (P < 1 || P % 2 == 0) throw std::invalid_argument("PanelPoints: odd panels");
  const double h = L / static_cast<double>(P);  // as PanelSeries
  std::vector<std::vector<int>> index(P);
  std::vector<std::vector<double>> u(P);
  for (std::size_t q = 0; q < points.size(); ++q) {
    const double t = points[q];
    const int p = std::clamp(static_cast<int>(std::floor((t + L) / (2.0 * h))), 0, P - 1);
    index[p].push_back(static_cast<int>(q));
    u[p].push_back((t + L - h * (2 * p + 1)) / h);
  }
  begin_.assign(P + 1, 0);
  for (int p = 0; p < P; ++p) {
    while (u[p].size() % kChebBlock != 0) u[p].push_back(0.0), index[p].push_back(-1);
    begin_[p + 1] = begin_[p] + static_cast<int>(u[p].size());
    u_.insert(u_.end(), u[p].begin(), u[p].end());
    index_.insert(index_.end(), index[p].begin(), index[p].end());
  }
}

void PanelPoints::values(const PanelIntegral& rho, cdouble* out) const {
  const int P = static_cast<int>(counts_.size());
  if (static_cast<int>(rho.start.size()) != P ||
      rho.re.size() != static_cast<std::size_t>(rho.start[P - 1] + counts_[P - 1] + 1)) {
    throw std::logic_error("PanelPoints: series of another layout");
  }
  thread_local std::vector<double> sr, si;
  sr.resize(u_.size());
  si.resize(u_.size());
  for (int p = 0; p < P; ++p) {
    const int b = begin_[p], rows = begin_[p + 1] - b;
    if (rows == 0) continue;
    chebyshev_sums(u_.data() + b, rows, rho.re.data() + rho.start[p], rho.im.data() + rho.start[p],
                   counts_[p] + 1, sr.data() + b, si.data() + b);
    const cdouble off = rho.offset[p];
    for (int q = b; q < b + rows; ++q) {
      if (index_[q] >= 0) out[index_[q]] = cdouble(sr[q], si[q]) + off;
    }
  }
}

}  // namespace bladerow::detail
