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

namespace {

// v = T c for a real column-major T (rows x n) and complex c (re, im apart), one pass over T
// for both parts (T is the larger operand: a row's pair bases are ~0.5 MB).
BLADEROW_SIMD_CLONES
void panel_values(const double* T, int rows, int n, const double* cr, const double* ci,
                  double* __restrict vr, double* __restrict vi) {
  for (int q = 0; q < rows; ++q) vr[q] = 0.0, vi[q] = 0.0;
  for (int k = 0; k < n; ++k) {
    const double* col = T + static_cast<std::size_t>(k) * rows;
    const double a = cr[k], b = ci[k];
    for (int q = 0; q < rows; ++q) {
      vr[q] += col[q] * a;
      vi[q] += col[q] * b;
    }
  }
}

}  // namespace

PanelBasis::PanelBasis(const std::vector<int>& counts, double L, const std::vector<double>& points)
    : points_(points.size()) {
  const int P = static_cast<int>(counts.size());
  if (P < 1 || P % 2 == 0) throw std::invalid_argument("PanelBasis: odd panels");
  const double h = L / static_cast<double>(P);  // as PanelSeries
  index_.assign(P, {});
  std::vector<std::vector<double>> u(P);
  for (std::size_t q = 0; q < points.size(); ++q) {
    const double t = points[q];
    const int p = std::clamp(static_cast<int>(std::floor((t + L) / (2.0 * h))), 0, P - 1);
    index_[p].push_back(static_cast<int>(q));
    u[p].push_back((t + L - h * (2 * p + 1)) / h);
  }
  rows_.assign(P, 0);
  T_.assign(P, {});
  for (int p = 0; p < P; ++p) {
    const int n = counts[p] + 1, rows = static_cast<int>(u[p].size());
    rows_[p] = rows;
    std::vector<double>& T = T_[p];
    T.assign(static_cast<std::size_t>(rows) * n, 0.0);
    for (int q = 0; q < rows; ++q) {
      double tm = 1.0, tk = u[p][q];
      T[q] = 1.0;
      if (n > 1) T[static_cast<std::size_t>(rows) + q] = tk;
      for (int k = 2; k < n; ++k) {
        const double tn = 2.0 * u[p][q] * tk - tm;
        tm = tk;
        tk = tn;
        T[static_cast<std::size_t>(k) * rows + q] = tn;
      }
    }
  }
}

void PanelBasis::values(const PanelSeries& rho, std::vector<cdouble>& out) const {
  if (rho.panels() != static_cast<int>(T_.size())) {
    throw std::logic_error("PanelBasis: series of another layout");
  }
  out.resize(points_);
  std::vector<double> cr, ci, vr, vi;
  for (int p = 0; p < rho.panels(); ++p) {
    const std::vector<cdouble>& c = rho.series(p).coefficients();
    const int rows = rows_[p], n = static_cast<int>(c.size());
    if (static_cast<std::size_t>(rows) * n != T_[p].size()) {
      throw std::logic_error("PanelBasis: series length");
    }
    cr.resize(n);
    ci.resize(n);
    for (int k = 0; k < n; ++k) cr[k] = c[k].real(), ci[k] = c[k].imag();
    vr.resize(rows);
    vi.resize(rows);
    panel_values(T_[p].data(), rows, n, cr.data(), ci.data(), vr.data(), vi.data());
    const cdouble off = rho.offset(p);
    const std::vector<int>& idx = index_[p];
    for (int q = 0; q < rows; ++q) out[idx[q]] = cdouble(vr[q], vi[q]) + off;
  }
}

}  // namespace bladerow::detail
