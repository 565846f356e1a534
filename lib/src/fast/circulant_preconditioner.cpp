#include "bladerow/fast/circulant_preconditioner.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bladerow/operators/singular_system_error.hpp"
#include "fast/block_kernels.hpp"
#include "fast/fft_engine.hpp"
#include "fast/klu_lu.hpp"
#include "fast/reduced_preconditioner.hpp"

namespace bladerow {

using detail::cd;

namespace {

// Smallest singular value of a d x d block stored row-major. d = 2 in closed form: with
// f = ||T||_F^2 and q = |det T|^2 the squared singular values are (f -+ sqrt(f^2 - 4 q)) / 2,
// the smaller written as 2 q / (f + sqrt(f^2 - 4 q)) (no cancellation).
double smallest_singular_value(const cd* t, int d) {
  if (d == 1) return std::abs(t[0]);
  if (d == 2) {
    const double f = std::norm(t[0]) + std::norm(t[1]) + std::norm(t[2]) + std::norm(t[3]);
    const double q = std::norm(t[0] * t[3] - t[1] * t[2]);
    const double root = std::sqrt(std::max(0.0, f * f - 4.0 * q));
    return f + root > 0.0 ? std::sqrt(2.0 * q / (f + root)) : 0.0;
  }
  const Eigen::Map<const Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> m(t, d,
                                                                                               d);
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues()(d - 1);
}

[[noreturn]] void singular(const std::string& what, cd sigma) {
  std::ostringstream os;
  os.precision(17);
  os << "singular system: CirculantPreconditioner: " << what << " is singular to working precision"
     << " at sigma = " << sigma.real() << (sigma.imag() < 0 ? " - " : " + ")
     << std::abs(sigma.imag()) << "i";
  throw SingularSystemError(os.str());
}

}  // namespace

namespace {

using RowMajor = Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// (1/N) sum_s B_s e^{-i beta_m s} for every m: the forward DFT of the rows x cols entry
// sequences of the blocks B_s (row-major flat, block s at s rows cols).
std::vector<cd> block_dft(int n, int rows, int cols, const std::vector<cd>& blocks) {
  std::vector<cd> out(blocks.size());
  detail::FftEngine(n, rows * cols).forward(blocks.data(), out.data());
  const double inv_n = 1.0 / static_cast<double>(n);
  for (cd& z : out) z *= inv_n;
  return out;
}

Eigen::Map<const RowMajor> block(const std::vector<cd>& flat, int m, int rows, int cols) {
  return Eigen::Map<const RowMajor>(flat.data() + static_cast<std::size_t>(m) * rows * cols, rows,
                                    cols);
}

int wrap(int m, int n) {
  return ((m % n) + n) % n;
}

// Means of M_s, K_s (and of the axis maps L_s, R_s; the identity with a common axis).
struct BladeMeans {
  Eigen::MatrixXcd m_bar;
  Eigen::VectorXcd k_bar;
  Eigen::MatrixXcd l_bar, r_bar;
};

BladeMeans blade_means(const RowImpedance& model, bool axes) {
  const int n = model.blades(), d = model.dofs(), da = model.aero().block_size();
  const double inv_n = 1.0 / static_cast<double>(n);
  BladeMeans mean;
  mean.m_bar = Eigen::MatrixXcd::Zero(d, d);
  mean.k_bar = Eigen::VectorXcd::Zero(d);
  mean.l_bar = Eigen::MatrixXcd::Zero(d, da);
  mean.r_bar = Eigen::MatrixXcd::Zero(da, d);
  for (int s = 0; s < n; ++s) {
    mean.m_bar += model.blade(s).mass;
    mean.k_bar += model.blade(s).stiffness;
    if (axes) {
      mean.l_bar += model.load_map(s);
      mean.r_bar += model.motion_map(s);
    }
  }
  mean.m_bar *= inv_n;
  mean.k_bar *= inv_n;
  if (axes) {
    mean.l_bar *= inv_n;
    mean.r_bar *= inv_n;
  } else {
    mean.l_bar.setIdentity();
    mean.r_bar.setIdentity();
  }
  return mean;
}

// D~_m, dL~_m, dR~_m: (1/N) sum_s (.)_s e^{-i beta_m s} of the deviations D_s(sigma), L_s -
// L_bar (d x da), R_s - R_bar (da x d); the last two with mistuned axes only (else empty).
struct DeviationWaves {
  std::vector<cd> dev, dl, dr;
};

DeviationWaves deviation_waves(const RowImpedance& model, const BladeMeans& mean, cd sigma,
                               bool axes) {
  const int n = model.blades(), d = model.dofs(), dd = d * d, da = model.aero().block_size();
  std::vector<cd> dev(static_cast<std::size_t>(n) * dd);
  std::vector<cd> dev_l, dev_r;  // L_s - L_bar (d x da), R_s - R_bar (da x d): axes only
  if (axes) {
    dev_l.resize(static_cast<std::size_t>(n) * d * da);
    dev_r.resize(dev_l.size());
  }
  for (int s = 0; s < n; ++s) {
    const ImpedanceBlocks& b = model.blade(s);
    for (int i = 0; i < d; ++i) {
      for (int j = 0; j < d; ++j) {
        cd v = b.mass(i, j) - mean.m_bar(i, j);
        if (i == j) v -= sigma * (b.stiffness(i) - mean.k_bar(i));
        dev[static_cast<std::size_t>(s) * dd + i * d + j] = v;
      }
    }
    if (axes) {
      const Eigen::MatrixXcd l = model.load_map(s) - mean.l_bar,
                             r = model.motion_map(s) - mean.r_bar;
      for (int i = 0; i < d; ++i) {
        for (int j = 0; j < da; ++j) {
          dev_l[static_cast<std::size_t>(s) * d * da + i * da + j] = l(i, j);
          dev_r[static_cast<std::size_t>(s) * d * da + j * d + i] = r(j, i);
        }
      }
    }
  }
  DeviationWaves waves;
  waves.dev = block_dft(n, d, d, dev);
  if (axes) {
    waves.dl = block_dft(n, d, da, dev_l);
    waves.dr = block_dft(n, da, d, dev_r);
  }
  return waves;
}

// T_r(sigma) = M_bar + L_bar A_r R_bar - sigma K_bar (A_r: C's da x da symbol), row-major flat.
std::vector<cd> circulant_blocks(const RowImpedance& model, const BladeMeans& mean, cd sigma,
                                 bool axes) {
  const int n = model.blades(), d = model.dofs(), dd = d * d, da = model.aero().block_size();
  const std::vector<cd>& a = model.aero().flat_symbol();
  std::vector<cd> t(static_cast<std::size_t>(n) * dd);
  for (int r = 0; r < n; ++r) {
    Eigen::MatrixXcd tr =
        axes ? Eigen::MatrixXcd(mean.m_bar + mean.l_bar * block(a, r, da, da) * mean.r_bar)
             : Eigen::MatrixXcd(mean.m_bar + block(a, r, da, da));
    tr.diagonal() -= sigma * mean.k_bar;
    for (int i = 0; i < d; ++i) {
      for (int j = 0; j < d; ++j) t[static_cast<std::size_t>(r) * dd + i * d + j] = tr(i, j);
    }
  }
  return t;
}

// Coarse set: the `count` waves of smallest sigma_min(T_r), ties to the lower r.
std::vector<int> nearest_singular_waves(const std::vector<cd>& t, int n, int d, int count) {
  const int k = std::min(count, n), dd = d * d;
  std::vector<double> smin(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r)
    smin[r] = smallest_singular_value(t.data() + static_cast<std::size_t>(r) * dd, d);
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  const auto nearer = [&](int x, int y) { return smin[x] != smin[y] ? smin[x] < smin[y] : x < y; };
  std::partial_sort(order.begin(), order.begin() + k, order.end(), nearer);
  return std::vector<int>(order.begin(), order.begin() + k);
}

// The mistuned-axes terms of E_S's block (r, r'), added to blk:
//   L_bar A_r dR~_{r - r'} + dL~_{r - r'} A_r' R_bar + sum_r'' dL~_{r - r''} A_r'' dR~_{r'' - r'}.
void add_axis_coupling(const RowImpedance& model, const BladeMeans& mean,
                       const DeviationWaves& waves, int r, int rq, Eigen::MatrixXcd& blk) {
  const int n = model.blades(), d = model.dofs(), da = model.aero().block_size();
  const std::vector<cd>& a = model.aero().flat_symbol();
  const int m = wrap(r - rq, n);
  blk += mean.l_bar * block(a, r, da, da) * block(waves.dr, m, da, d);
  blk += block(waves.dl, m, d, da) * block(a, rq, da, da) * mean.r_bar;
  // sum_r'' dL~_{r - r''} A_r'' dR~_{r'' - r'}: O(N d^2 da^2) per block, no allocation.
  for (int r2 = 0; r2 < n; ++r2) {
    const cd* l = waves.dl.data() + static_cast<std::size_t>(wrap(r - r2, n)) * d * da;
    const cd* c = a.data() + static_cast<std::size_t>(r2) * da * da;
    const cd* rr = waves.dr.data() + static_cast<std::size_t>(wrap(r2 - rq, n)) * da * d;
    for (int u = 0; u < da; ++u) {
      for (int v = 0; v < da; ++v) {
        for (int i = 0; i < d; ++i) {
          const cd lc = l[i * da + u] * c[u * da + v];
          for (int j = 0; j < d; ++j) blk(i, j) += lc * rr[v * d + j];
        }
      }
    }
  }
}

// E_S: block (p, q) = delta T_r + D~_{r - r'} (+ with mistuned axes: L_bar A_r dR~_{r - r'}
// + dL~_{r - r'} A_r' R_bar + sum_r'' dL~_{r - r''} A_r'' dR~_{r'' - r'}), r = S_p, r' = S_q.
Eigen::MatrixXcd coarse_block(const RowImpedance& model, const BladeMeans& mean,
                              const DeviationWaves& waves, const std::vector<cd>& t,
                              const std::vector<int>& coarse, bool axes) {
  const int n = model.blades(), d = model.dofs(), k = static_cast<int>(coarse.size());
  Eigen::MatrixXcd e(static_cast<Eigen::Index>(k) * d, static_cast<Eigen::Index>(k) * d);
  for (int p = 0; p < k; ++p) {
    for (int q = 0; q < k; ++q) {
      const int r = coarse[p], rq = coarse[q], m = wrap(r - rq, n);
      Eigen::MatrixXcd blk = block(waves.dev, m, d, d);
      if (p == q) blk += block(t, r, d, d);
      if (axes) add_axis_coupling(model, mean, waves, r, rq, blk);
      e.block(p * d, q * d, d, d) = blk;
    }
  }
  return e;
}

}  // namespace

CirculantPreconditioner::CirculantPreconditioner(const RowImpedance& model, cd sigma,
                                                 int coarse_waves)
    : model_(&model), n_(model.blades()), d_(model.dofs()), sigma_(sigma) {
  if (coarse_waves < 0) {
    throw std::invalid_argument("CirculantPreconditioner: coarse_waves must be >= 0 (got " +
                                std::to_string(coarse_waves) + ")");
  }
  if (!(std::isfinite(sigma.real()) && std::isfinite(sigma.imag()))) {
    throw std::invalid_argument("CirculantPreconditioner: sigma must be finite");
  }
  const int n = n_, d = d_, dd = d * d;
  const bool axes = !model.common_axis();

  const BladeMeans mean = blade_means(model, axes);
  const DeviationWaves waves = deviation_waves(model, mean, sigma, axes);
  std::vector<cd> t = circulant_blocks(model, mean, sigma, axes);
  coarse_ = nearest_singular_waves(t, n, d, coarse_waves);
  const int k = static_cast<int>(coarse_.size());
  if (k > 0) {
    coarse_lu_.compute(coarse_block(model, mean, waves, t, coarse_, axes));
    const double rcond = coarse_lu_.rcond();
    if (!(rcond > static_cast<double>(k) * d * std::numeric_limits<double>::epsilon())) {
      singular("the coarse block E_S (" + std::to_string(k) + " waves)", sigma);
    }
  }

  // T_r^{-1} outside S (the S blocks replaced by the identity for the inversion, then zeroed).
  for (int r : coarse_) {
    for (int i = 0; i < dd; ++i) t[static_cast<std::size_t>(r) * dd + i] = (i % (d + 1) == 0);
  }
  inverse_.resize(t.size());
  const double rcond = detail::invert_blocks(n, d, t.data(), 0.0, inverse_.data());
  if (!(rcond > static_cast<double>(n) * d * std::numeric_limits<double>::epsilon())) {
    singular("the circulant part T_r outside the coarse set", sigma);
  }
  for (int r : coarse_) {
    std::fill_n(inverse_.begin() + static_cast<std::ptrdiff_t>(r) * dd, dd, cd(0.0));
  }
  fft_ = std::make_unique<detail::FftEngine>(n, d);
}

CirculantPreconditioner::~CirculantPreconditioner() = default;
CirculantPreconditioner::CirculantPreconditioner(CirculantPreconditioner&&) noexcept = default;
CirculantPreconditioner& CirculantPreconditioner::operator=(CirculantPreconditioner&&) noexcept =
    default;

void CirculantPreconditioner::apply(const Eigen::Ref<const Eigen::VectorXcd>& v,
                                    Eigen::Ref<Eigen::VectorXcd> u) const {
  const Eigen::Index size = static_cast<Eigen::Index>(n_) * d_;
  if (v.size() != size || u.size() != size) {
    throw std::invalid_argument("CirculantPreconditioner::apply: vectors of length " +
                                std::to_string(v.size()) + " and " + std::to_string(u.size()) +
                                ", expected N d = " + std::to_string(size));
  }
  // Eigen::Ref of a vector has unit inner stride: v and u are contiguous.
  Eigen::VectorXcd waves(size);
  fft_->forward(v.data(), waves.data());
  const int k = static_cast<int>(coarse_.size());
  Eigen::VectorXcd coarse(static_cast<Eigen::Index>(k) * d_);
  for (int p = 0; p < k; ++p)
    coarse.segment(p * d_, d_) = waves.segment(static_cast<Eigen::Index>(coarse_[p]) * d_, d_);
  detail::multiply_blocks(n_, d_, inverse_.data(), waves.data());  // T_r^{-1}; zero on S
  if (k > 0) {
    const Eigen::VectorXcd y = coarse_lu_.solve(coarse);
    for (int p = 0; p < k; ++p)
      waves.segment(static_cast<Eigen::Index>(coarse_[p]) * d_, d_) = y.segment(p * d_, d_);
  }
  fft_->backward(waves.data(), u.data());
  u /= static_cast<double>(n_);
}

// ---- ReducedPreconditioner (fast/reduced_preconditioner.hpp) -----------------------------

namespace detail {

namespace {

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
    singular("the tuned-DOF blocks T_TT,r of the reduced preconditioner", sigma);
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
        const cd* c = influence.data() + static_cast<std::size_t>(wrap(s - b, n)) * u * u;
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
