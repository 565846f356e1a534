#include "bladerow/fast/truncated_impedance.hpp"

#include <klu.h>

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bladerow/operators/singular_system_error.hpp"
#include "fast/klu_lu.hpp"

namespace bladerow {

using cd = std::complex<double>;

namespace detail {

// The CSC pattern, the gamma-independent values and KLU's symbolic analysis.
struct KluPattern {
  int n = 0;                       // N d
  std::vector<int> ap, ai;         // CSC
  std::vector<cd> base;            // M + A_q entries
  std::vector<int> diag_pos;       // position of each diagonal entry (N d of them)
  std::vector<cd> diag_stiffness;  // K at that position
  klu_symbolic* symbolic = nullptr;
  mutable klu_common common;  // for klu_free_symbolic only
  KluPattern() { klu_defaults(&common); }
  ~KluPattern() {
    if (symbolic != nullptr) klu_free_symbolic(&symbolic, &common);
  }
  KluPattern(const KluPattern&) = delete;
  KluPattern& operator=(const KluPattern&) = delete;

  std::vector<cd> values(cd gamma) const {
    std::vector<cd> v = base;
    for (std::size_t i = 0; i < diag_pos.size(); ++i) v[diag_pos[i]] -= gamma * diag_stiffness[i];
    return v;
  }
};

struct KluNumeric {
  klu_numeric* numeric = nullptr;
  klu_common common;
  KluNumeric() { klu_defaults(&common); }
  ~KluNumeric() {
    if (numeric != nullptr) klu_z_free_numeric(&numeric, &common);
  }
};

}  // namespace detail

TruncatedImpedance::TruncatedImpedance(const RowImpedance& model, int neighbours) : q_(neighbours) {
  if (neighbours < 0) {
    throw std::invalid_argument("TruncatedImpedance: neighbours q must be >= 0 (got " +
                                std::to_string(neighbours) + ")");
  }
  const int nb = model.blades(), d = model.dofs();
  const long long n_ll = static_cast<long long>(nb) * d;
  const int width = std::min(2 * neighbours + 1, nb);
  const long long nnz_ll = n_ll * width * d;
  if (nnz_ll > std::numeric_limits<int>::max()) {
    throw std::invalid_argument("TruncatedImpedance: N (2q + 1) d^2 = " + std::to_string(nnz_ll) +
                                " non-zeros exceeds KLU's 32-bit index range; reduce q");
  }
  auto p = std::make_shared<detail::KluPattern>();
  p->n = static_cast<int>(n_ll);
  p->ap.reserve(static_cast<std::size_t>(p->n) + 1);
  p->ai.reserve(static_cast<std::size_t>(nnz_ll));
  p->base.reserve(static_cast<std::size_t>(nnz_ll));
  p->diag_pos.resize(static_cast<std::size_t>(p->n));
  p->diag_stiffness.resize(static_cast<std::size_t>(p->n));
  p->ap.push_back(0);
  std::vector<int> rows;
  for (int t = 0; t < nb; ++t) {
    detail::circular_neighbours(t, neighbours, nb, rows);
    std::vector<Eigen::MatrixXcd> blocks;
    blocks.reserve(rows.size());
    for (int s : rows) {
      Eigen::MatrixXcd b = model.influence(s, t);
      if (s == t) b += model.blade(s).mass;
      blocks.push_back(std::move(b));
    }
    for (int jj = 0; jj < d; ++jj) {
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const int s = rows[k];
        for (int ii = 0; ii < d; ++ii) {
          if (s == t && ii == jj) {
            p->diag_pos[t * d + jj] = static_cast<int>(p->ai.size());
            p->diag_stiffness[t * d + jj] = model.blade(t).stiffness(jj);
          }
          p->ai.push_back(s * d + ii);
          p->base.push_back(blocks[k](ii, jj));
        }
      }
      p->ap.push_back(static_cast<int>(p->ai.size()));
    }
  }
  // COLAMD ordering: on the circular band it gives the same fill as AMD but factors and
  // refactors about 35 % faster (better locality), measured at N = 2^20 (bench/RESULTS.md).
  p->common.ordering = 1;
  p->symbolic = klu_analyze(p->n, p->ap.data(), p->ai.data(), &p->common);
  if (p->symbolic == nullptr) {
    throw std::runtime_error("TruncatedImpedance: KLU symbolic analysis failed (status " +
                             std::to_string(p->common.status) + ")");
  }
  pattern_ = std::move(p);
}

Eigen::Index TruncatedImpedance::size() const {
  return pattern_->n;
}
Eigen::Index TruncatedImpedance::nonzeros() const {
  return static_cast<Eigen::Index>(pattern_->ai.size());
}

TruncatedLU TruncatedImpedance::factorize(std::complex<double> gamma) const {
  return TruncatedLU(pattern_, gamma);
}

Eigen::SparseMatrix<std::complex<double>> TruncatedImpedance::matrix(
    std::complex<double> gamma) const {
  const std::vector<cd> v = pattern_->values(gamma);
  std::vector<Eigen::Triplet<cd>> triplets;
  triplets.reserve(v.size());
  for (int j = 0; j < pattern_->n; ++j) {
    for (int k = pattern_->ap[j]; k < pattern_->ap[j + 1]; ++k) {
      triplets.emplace_back(pattern_->ai[k], j, v[k]);
    }
  }
  Eigen::SparseMatrix<cd> m(pattern_->n, pattern_->n);
  m.setFromTriplets(triplets.begin(), triplets.end());
  return m;
}

namespace {
[[noreturn]] void throw_singular(std::complex<double> gamma, int status, double ratio) {
  std::ostringstream os;
  os.precision(17);
  os << "singular system: the truncated impedance Z_q(gamma) is singular to working "
        "precision at gamma = "
     << gamma.real() << (gamma.imag() < 0 ? " - " : " + ") << std::abs(gamma.imag())
     << "i (KLU status " << status << ", pivot ratio " << ratio << ")";
  throw SingularSystemError(os.str());
}

void check_gamma(std::complex<double> gamma) {
  if (!std::isfinite(gamma.real()) || !std::isfinite(gamma.imag())) {
    throw std::invalid_argument("TruncatedImpedance::factorize: gamma must be finite");
  }
}
}  // namespace

TruncatedLU::TruncatedLU(std::shared_ptr<const detail::KluPattern> pattern,
                         std::complex<double> gamma)
    : pattern_(std::move(pattern)),
      numeric_(std::make_unique<detail::KluNumeric>()),
      gamma_(gamma) {
  check_gamma(gamma);
  factor_fresh();
}

void TruncatedLU::factor_fresh() {
  if (numeric_->numeric != nullptr) klu_z_free_numeric(&numeric_->numeric, &numeric_->common);
  std::vector<cd> values = pattern_->values(gamma_);
  // KLU reads the interleaved (re, im) doubles of std::complex<double> (layout guaranteed).
  numeric_->numeric =
      klu_z_factor(const_cast<int*>(pattern_->ap.data()), const_cast<int*>(pattern_->ai.data()),
                   reinterpret_cast<double*>(values.data()), pattern_->symbolic, &numeric_->common);
  bool singular = numeric_->numeric == nullptr || numeric_->common.status == KLU_SINGULAR;
  if (!singular) {
    klu_z_rcond(pattern_->symbolic, numeric_->numeric, &numeric_->common);
    pivot_ratio_ = numeric_->common.rcond;
    singular = !(pivot_ratio_ > pattern_->n * std::numeric_limits<double>::epsilon());
  }
  if (singular) throw_singular(gamma_, numeric_->common.status, pivot_ratio_);
}

void TruncatedLU::refactor(std::complex<double> gamma) {
  check_gamma(gamma);
  gamma_ = gamma;
  const double previous = pivot_ratio_;
  std::vector<cd> values = pattern_->values(gamma);
  const int ok =
      klu_z_refactor(const_cast<int*>(pattern_->ap.data()), const_cast<int*>(pattern_->ai.data()),
                     reinterpret_cast<double*>(values.data()), pattern_->symbolic,
                     numeric_->numeric, &numeric_->common);
  if (ok) {
    klu_z_rcond(pattern_->symbolic, numeric_->numeric, &numeric_->common);
    pivot_ratio_ = numeric_->common.rcond;
    if (numeric_->common.status == KLU_OK && pivot_ratio_ >= 1e-3 * previous &&
        pivot_ratio_ > pattern_->n * std::numeric_limits<double>::epsilon()) {
      return;
    }
  }
  factor_fresh();  // the old pivot order no longer suits this gamma
}

TruncatedLU::TruncatedLU(TruncatedLU&&) noexcept = default;
TruncatedLU& TruncatedLU::operator=(TruncatedLU&&) noexcept = default;
TruncatedLU::~TruncatedLU() = default;

void TruncatedLU::solve(Eigen::Ref<Eigen::VectorXcd> x) const {
  if (x.size() != pattern_->n) {
    throw std::invalid_argument("TruncatedLU::solve: vector has length " +
                                std::to_string(x.size()) + ", expected " +
                                std::to_string(pattern_->n));
  }
  klu_z_solve(pattern_->symbolic, numeric_->numeric, pattern_->n, 1,
              reinterpret_cast<double*>(x.data()), &numeric_->common);
}

namespace detail {

struct KluLU::State {
  std::vector<int> ap, ai;
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  State() { klu_defaults(&common); }
  ~State() {
    if (numeric != nullptr) klu_z_free_numeric(&numeric, &common);
    if (symbolic != nullptr) klu_free_symbolic(&symbolic, &common);
  }
};

KluLU::KluLU(int n, std::vector<int> ap, std::vector<int> ai, const std::vector<cd>& values,
             const std::string& what)
    : n_(n), state_(std::make_unique<State>()) {
  if (n < 1 || ap.size() != static_cast<std::size_t>(n) + 1 ||
      ai.size() != static_cast<std::size_t>(ap.back()) || values.size() != ai.size()) {
    throw std::invalid_argument("KluLU (" + what + "): inconsistent CSC arrays");
  }
  State& st = *state_;
  st.ap = std::move(ap);
  st.ai = std::move(ai);
  st.common.ordering = 1;  // COLAMD, as the truncated impedance's (above)
  st.symbolic = klu_analyze(n, st.ap.data(), st.ai.data(), &st.common);
  if (st.symbolic == nullptr) {
    throw std::runtime_error("KluLU (" + what + "): KLU symbolic analysis failed (status " +
                             std::to_string(st.common.status) + ")");
  }
  std::vector<cd> v = values;
  st.numeric = klu_z_factor(st.ap.data(), st.ai.data(), reinterpret_cast<double*>(v.data()),
                            st.symbolic, &st.common);
  double ratio = 0.0;
  bool singular = st.numeric == nullptr || st.common.status == KLU_SINGULAR;
  if (!singular) {
    klu_z_rcond(st.symbolic, st.numeric, &st.common);
    ratio = st.common.rcond;
    singular = !(ratio > n * std::numeric_limits<double>::epsilon());
  }
  if (singular) {
    std::ostringstream os;
    os << "singular system: " << what << " is singular to working precision (KLU status "
       << st.common.status << ", pivot ratio " << ratio << ")";
    throw SingularSystemError(os.str());
  }
}

KluLU::~KluLU() = default;

void KluLU::solve(cd* x) const {
  klu_z_solve(state_->symbolic, state_->numeric, n_, 1, reinterpret_cast<double*>(x),
              &state_->common);
}

long long KluLU::factor_nonzeros() const {
  return static_cast<long long>(state_->numeric->lnz) + state_->numeric->unz;
}

}  // namespace detail

}  // namespace bladerow
