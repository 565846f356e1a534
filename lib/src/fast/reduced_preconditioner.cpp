// The reduced shift preconditioner (fast/reduced_preconditioner.hpp): the tuned DOF eliminated
// per travelling wave, KLU of the q-neighbour truncation of the N x N Schur complement.
#include "fast/reduced_preconditioner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fast/block_kernels.hpp"
#include "fast/circulant_symbol.hpp"
#include "fast/fft_engine.hpp"
#include "fast/klu_lu.hpp"

namespace bladerow {

namespace detail {

namespace {

using RowMajor = Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// DOF j is tuned when K_s(j) and row j and column j of M_s are the same on every blade.
std::vector<bool> tuned_dof_flags(const RowImpedance& model) {
  const int n = model.blades(), d = model.dofs();
  std::vector<bool> tuned(static_cast<std::size_t>(d), true);
  const ImpedanceBlocks& b0 = model.blade(0);
  for (int s = 1; s < n; ++s) {
    const ImpedanceBlocks& b = model.blade(s);
    for (int j = 0; j < d; ++j) {
      bool same = b.stiffness(j) == b0.stiffness(j);
      for (int i = 0; i < d; ++i) {
        same = same && b.mass(i, j) == b0.mass(i, j) && b.mass(j, i) == b0.mass(j, i);
      }
      if (!same) tuned[static_cast<std::size_t>(j)] = false;
    }
  }
  return tuned;
}

}  // namespace

bool ReducedPreconditioner::applicable(const RowImpedance& model) {
  if (!model.common_axis() || model.dofs() != 2) return false;
  const std::vector<bool> tuned = tuned_dof_flags(model);
  const auto count = std::count(tuned.begin(), tuned.end(), true);
  return count > 0 && count < static_cast<long>(tuned.size());
}

ReducedPreconditioner::ReducedPreconditioner(const RowImpedance& model, cd sigma, int neighbours)
    : model_(&model), sigma_(sigma), n_(model.blades()), d_(model.dofs()) {
  if (!applicable(model)) {
    throw std::invalid_argument(
        "ReducedPreconditioner: the row needs a common elastic axis and both tuned and mistuned "
        "DOFs");
  }
  if (neighbours < 0) {
    throw std::invalid_argument("ReducedPreconditioner: neighbours must be >= 0 (got " +
                                std::to_string(neighbours) + ")");
  }
  const std::vector<bool> flags = tuned_dof_flags(model);
  for (int j = 0; j < d_; ++j)
    (flags[static_cast<std::size_t>(j)] ? tuned_ : mistuned_).push_back(j);
  const int n = n_, d = d_, t = static_cast<int>(tuned_.size()),
            u = static_cast<int>(mistuned_.size());
  const BladeMeans mean = blade_means(model, false);
  const std::vector<cd> blocks = circulant_blocks(model, mean, sigma, false);

  // Per wave: T_TT^{-1}, W = T_TT^{-1} T_TU, V = T_UT T_TT^{-1}, s_r = T_UU - T_UT W.
  inv_tt_.resize(static_cast<std::size_t>(n) * t * t);
  w_.resize(static_cast<std::size_t>(n) * t * u);
  v_.resize(static_cast<std::size_t>(n) * u * t);
  std::vector<cd> schur(static_cast<std::size_t>(n) * u * u);
  double worst_rcond = std::numeric_limits<double>::infinity();
  for (int r = 0; r < n; ++r) {
    const Eigen::Map<const RowMajor> tr(blocks.data() + static_cast<std::size_t>(r) * d * d, d, d);
    Eigen::MatrixXcd tt(t, t), tu(t, u), ut(u, t), uu(u, u);
    for (int i = 0; i < t; ++i) {
      for (int j = 0; j < t; ++j) tt(i, j) = tr(tuned_[i], tuned_[j]);
      for (int j = 0; j < u; ++j) tu(i, j) = tr(tuned_[i], mistuned_[j]);
    }
    for (int i = 0; i < u; ++i) {
      for (int j = 0; j < t; ++j) ut(i, j) = tr(mistuned_[i], tuned_[j]);
      for (int j = 0; j < u; ++j) uu(i, j) = tr(mistuned_[i], mistuned_[j]);
    }
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(tt);
    worst_rcond = std::min(worst_rcond, lu.rcond());
    const Eigen::MatrixXcd inv = lu.inverse(), w = inv * tu, v = ut * inv, sr = uu - ut * w;
    for (int i = 0; i < t; ++i) {
      for (int j = 0; j < t; ++j)
        inv_tt_[(static_cast<std::size_t>(r) * t + i) * t + j] = inv(i, j);
      for (int j = 0; j < u; ++j) w_[(static_cast<std::size_t>(r) * t + i) * u + j] = w(i, j);
    }
    for (int i = 0; i < u; ++i) {
      for (int j = 0; j < t; ++j) v_[(static_cast<std::size_t>(r) * u + i) * t + j] = v(i, j);
      for (int j = 0; j < u; ++j) schur[(static_cast<std::size_t>(r) * u + i) * u + j] = sr(i, j);
    }
  }
  if (!(worst_rcond > static_cast<double>(t) * std::numeric_limits<double>::epsilon())) {
    throw_preconditioner_singular("the tuned-DOF blocks T_TT,r of the reduced preconditioner",
                                  sigma);
  }
  // Influence blocks c_m = (1/N) sum_r s_r e^{+i beta_r m} (blade-major: entry k of c_m at
  // m u^2 + k).
  std::vector<cd> influence(schur.size());
  FftEngine(n, u * u).backward(schur.data(), influence.data());
  const double inv_n = 1.0 / static_cast<double>(n);
  for (cd& z : influence) z *= inv_n;

  // S~ in CSC: column (blade b, mistuned DOF j), rows (blade s, i) with circular |s - b| <= q.
  const int size = n * u;
  std::vector<int> ap{0}, ai;
  std::vector<cd> values;
  std::vector<int> rows;
  for (int b = 0; b < n; ++b) {
    circular_neighbours(b, neighbours, n, rows);
    const ImpedanceBlocks& blade = model.blade(b);
    for (int j = 0; j < u; ++j) {
      for (int s : rows) {
        const cd* c = influence.data() + static_cast<std::size_t>(circular_index(s - b, n)) * u * u;
        for (int i = 0; i < u; ++i) {
          cd value = c[i * u + j];
          if (s == b) {
            const int di = mistuned_[i], dj = mistuned_[j];
            value += blade.mass(di, dj) - mean.m_bar(di, dj);
            if (di == dj) value -= sigma * (blade.stiffness(di) - mean.k_bar(di));
          }
          ai.push_back(s * u + i);
          values.push_back(value);
        }
      }
      ap.push_back(static_cast<int>(ai.size()));
    }
  }
  nonzeros_ = static_cast<long long>(ai.size());
  schur_ = schur;
  delta_.resize(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {  // d = 2: one mistuned DOF
    const int m = mistuned_[0];
    delta_[b] = model.blade(b).mass(m, m) - mean.m_bar(m, m) -
                sigma * (model.blade(b).stiffness(m) - mean.k_bar(m));
  }
  lu_ = std::make_unique<KluLU>(size, std::move(ap), std::move(ai), values,
                                "the reduced preconditioner's truncated Schur complement");
  fft_d_ = std::make_unique<FftEngine>(n, d);
  fft_u_ = std::make_unique<FftEngine>(n, u);
}

ReducedPreconditioner::~ReducedPreconditioner() = default;

long long ReducedPreconditioner::factor_nonzeros() const {
  return lu_->factor_nonzeros();
}

void ReducedPreconditioner::apply(const Eigen::Ref<const Eigen::VectorXcd>& v,
                                  Eigen::Ref<Eigen::VectorXcd> out) const {
  const int n = n_, d = d_;
  const Eigen::Index size = static_cast<Eigen::Index>(n) * d;
  if (v.size() != size || out.size() != size) {
    throw std::invalid_argument("ReducedPreconditioner::apply: vectors of length " +
                                std::to_string(v.size()) + " and " + std::to_string(out.size()) +
                                ", expected N d = " + std::to_string(size));
  }
  std::vector<cd> vw(static_cast<std::size_t>(size)), cw(static_cast<std::size_t>(n)), c(cw.size());
  fft_d_->forward(v.data(), vw.data());  // waves: v^_r at r d
  const double inv_n = 1.0 / static_cast<double>(n);
  // d = 2, t = u = 1 (applicable()): scalars per wave.
  const int it = tuned_[0], iu = mistuned_[0];
  for (int r = 0; r < n; ++r) cw[r] = vw[2 * r + iu] - v_[r] * vw[2 * r + it];  // c^_r
  fft_u_->backward(cw.data(), c.data());
  for (cd& z : c) z *= inv_n;
  lu_->solve(c.data());                  // x_U ~ S~^{-1} c, blade space
  fft_u_->forward(c.data(), cw.data());  // x^_U,r
  for (int r = 0; r < n; ++r) {          // x^_T,r = T_TT,r^{-1} v^_T,r - W_r x^_U,r
    vw[2 * r + it] = inv_tt_[r] * vw[2 * r + it] - w_[r] * cw[r];
    vw[2 * r + iu] = cw[r];
  }
  fft_d_->backward(vw.data(), out.data());
  out *= inv_n;
}

GmresSummary ReducedPreconditioner::solve(const Eigen::VectorXcd& b, Eigen::VectorXcd& x,
                                          const GmresOptions& options) const {
  const int n = n_, it = tuned_[0], iu = mistuned_[0];
  const double inv_n = 1.0 / static_cast<double>(n), b_norm = b.norm();
  x = Eigen::VectorXcd::Zero(b.size());
  GmresSummary s;
  if (b_norm == 0.0) {
    s.status = GmresStatus::Converged;
    return s;
  }
  Eigen::VectorXcd bw(b.size()), cw(n), c(n), y = Eigen::VectorXcd::Zero(n);
  fft_d_->forward(b.data(), bw.data());
  for (int r = 0; r < n; ++r) cw[r] = bw[2 * r + iu] - v_[r] * bw[2 * r + it];  // c^_r
  fft_u_->backward(cw.data(), c.data());
  c *= inv_n;
  const double c_norm = c.norm();
  if (c_norm > 0.0) {
    GmresOptions inner = options;
    inner.tolerance = std::min(0.5, options.tolerance * b_norm / c_norm);
    const auto apply_s = [this, inv_n](const Eigen::Ref<const Eigen::VectorXcd>& in,
                                       Eigen::Ref<Eigen::VectorXcd> out) {
      Eigen::VectorXcd w(in.size());
      fft_u_->forward(in.data(), w.data());
      for (Eigen::Index r = 0; r < w.size(); ++r) w[r] *= schur_[static_cast<std::size_t>(r)];
      fft_u_->backward(w.data(), out.data());
      for (Eigen::Index j = 0; j < out.size(); ++j) {
        out[j] = out[j] * inv_n + delta_[static_cast<std::size_t>(j)] * in[j];
      }
    };
    const auto precondition = [this](const Eigen::Ref<const Eigen::VectorXcd>& in,
                                     Eigen::Ref<Eigen::VectorXcd> out) {
      out = in;
      lu_->solve(out.data());
    };
    s = gmres(apply_s, precondition, c, y, inner);
  }
  fft_u_->forward(y.data(), cw.data());  // x^_U,r; then x^_T,r = T_TT,r^{-1} b^_T,r - W_r x^_U,r
  for (int r = 0; r < n; ++r) {
    bw[2 * r + it] = inv_tt_[r] * bw[2 * r + it] - w_[r] * cw[r];
    bw[2 * r + iu] = cw[r];
  }
  fft_d_->backward(bw.data(), x.data());
  x *= inv_n;
  // The true residual on Z; GMRES on Z from x where rounding left it above the tolerance.
  const RowImpedance* model = model_;
  const cd sigma = sigma_;
  Eigen::VectorXcd zx(b.size());
  model->apply(sigma, x, zx);
  s.relative_residual = (zx - b).norm() / b_norm;
  if (s.relative_residual <= options.tolerance) {
    s.status = GmresStatus::Converged;
    return s;
  }
  GmresOptions outer = options;
  outer.max_iterations = std::max(1, options.max_iterations - s.iterations);
  GmresSummary p =
      gmres([model, sigma](const Eigen::Ref<const Eigen::VectorXcd>& in,
                           Eigen::Ref<Eigen::VectorXcd> out) { model->apply(sigma, in, out); },
            [this](const Eigen::Ref<const Eigen::VectorXcd>& in, Eigen::Ref<Eigen::VectorXcd> out) {
              apply(in, out);
            },
            b, x, outer);
  p.iterations += s.iterations;
  p.cycles += s.cycles;
  return p;
}

}  // namespace detail

}  // namespace bladerow
