#include "fast/secular_function.hpp"

#include <Eigen/LU>
#include <cmath>

#include "bladerow/operators/dft_matrix.hpp"

namespace bladerow::detail {

namespace {

using RowMap = Eigen::Map<const Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

}  // namespace

SecularFunction::SecularFunction(const WoodburySolver& ws, std::vector<cd> poles,
                                 std::vector<std::pair<cd, int>> defl)
    : ws_(ws),
      n_(ws.model().blades()),
      d_(ws.model().dofs()),
      m_(ws.mistuned_count()),
      poles_(std::move(poles)),
      deflated_(std::move(defl)) {
  // Distinct differences s_i - s_j (mod N) and their index.
  diff_index_.assign(static_cast<std::size_t>(m_) * m_, 0);
  std::vector<int> where(static_cast<std::size_t>(n_), -1);
  const std::vector<int>& set = ws.mistuned();
  for (int i = 0; i < m_; ++i) {
    for (int j = 0; j < m_; ++j) {
      const int diff = ((set[i] - set[j]) % n_ + n_) % n_;
      if (where[diff] < 0) {
        where[diff] = static_cast<int>(diffs_.size());
        diffs_.push_back(diff);
      }
      diff_index_[i * m_ + j] = where[diff];
    }
  }
  use_fft_ = static_cast<double>(diffs_.size()) > 2.0 * std::log2(static_cast<double>(n_)) + 2;
  if (use_fft_) fft_ = std::make_unique<FftEngine>(n_, d_ * d_);
  twiddle_.resize(static_cast<std::size_t>(n_));
  for (int k = 0; k < n_; ++k) twiddle_[k] = dft_phase(k, 1, n_);
}

bool SecularFunction::log_derivative(cd gamma, cd* out) {
  if (!evaluate(gamma)) return false;
  cd sum = 0.0;
  for (cd l : poles_) sum += 1.0 / (gamma - l);
  for (const auto& [l, count] : deflated_) sum -= static_cast<double>(count) / (gamma - l);
  if (m_ == 0) {
    *out = sum;
    return true;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(s_);
  const cd tr = lu.solve(ds_).trace();
  *out = sum + tr;
  return std::isfinite(out->real()) && std::isfinite(out->imag());
}

bool SecularFunction::evaluate(cd gamma) {
  const std::vector<cd> t = ws_.tuned().impedance_flat(gamma);
  tinv_.resize(t.size());
  if (invert_blocks(n_, d_, t.data(), 0.0, tinv_.data()) == 0.0) return false;
  if (m_ == 0) return true;
  // Symbol of T^{-1} K_0 T^{-1} (derivative of T^{-1}).
  const Eigen::VectorXcd& k0 = ws_.tuned().reference().stiffness;
  dtinv_.resize(t.size());
  const int dd = d_ * d_;
  for (int r = 0; r < n_; ++r) {
    const RowMap a(tinv_.data() + static_cast<std::size_t>(r) * dd, d_, d_);
    Eigen::Map<Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> b(
        dtinv_.data() + static_cast<std::size_t>(r) * dd, d_, d_);
    b = a * k0.asDiagonal() * a;
  }
  green_at_differences(tinv_, g_);
  green_at_differences(dtinv_, dg_);
  const int md = m_ * d_;
  Eigen::MatrixXcd g(md, md), dg(md, md);
  for (int i = 0; i < m_; ++i) {
    for (int j = 0; j < m_; ++j) {
      const int k = diff_index_[i * m_ + j];
      g.block(i * d_, j * d_, d_, d_) =
          RowMap(g_.data() + static_cast<std::size_t>(k) * dd, d_, d_);
      dg.block(i * d_, j * d_, d_, d_) =
          RowMap(dg_.data() + static_cast<std::size_t>(k) * dd, d_, d_);
    }
  }
  s_ = Eigen::MatrixXcd::Identity(md, md);
  ds_.resize(md, md);
  for (int i = 0; i < m_; ++i) {
    Eigen::MatrixXcd c = ws_.mass_deviation(i);
    c.diagonal() -= gamma * ws_.stiffness_deviation(i);
    s_.middleRows(i * d_, d_) += c * g.middleRows(i * d_, d_);
    ds_.middleRows(i * d_, d_) = c * dg.middleRows(i * d_, d_) -
                                 ws_.stiffness_deviation(i).asDiagonal() * g.middleRows(i * d_, d_);
  }
  return true;
}

void SecularFunction::green_at_differences(const std::vector<cd>& sym, std::vector<cd>& out) {
  const int dd = d_ * d_;
  out.assign(diffs_.size() * dd, 0.0);
  if (use_fft_) {
    full_.resize(sym.size());
    fft_->backward(sym.data(), full_.data());
    for (std::size_t k = 0; k < diffs_.size(); ++k) {
      for (int e = 0; e < dd; ++e) {
        out[k * dd + e] = full_[static_cast<std::size_t>(diffs_[k]) * dd + e] / double(n_);
      }
    }
    return;
  }
  for (std::size_t k = 0; k < diffs_.size(); ++k) {
    const int step = diffs_[k];
    int idx = 0;
    cd* o = out.data() + k * dd;
    for (int r = 0; r < n_; ++r) {
      const cd w = twiddle_[idx];
      const cd* sr = sym.data() + static_cast<std::size_t>(r) * dd;
      for (int e = 0; e < dd; ++e) o[e] += sr[e] * w;
      idx += step;
      if (idx >= n_) idx -= n_;
    }
    for (int e = 0; e < dd; ++e) o[e] /= double(n_);
  }
}

}  // namespace bladerow::detail
