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
#include "fast/circulant_symbol.hpp"
#include "fast/fft_engine.hpp"

namespace bladerow {

using detail::blade_means;
using detail::BladeMeans;
using detail::cd;
using detail::circulant_blocks;
using detail::circular_index;
using detail::throw_preconditioner_singular;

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
  const int m = circular_index(r - rq, n);
  blk += mean.l_bar * block(a, r, da, da) * block(waves.dr, m, da, d);
  blk += block(waves.dl, m, d, da) * block(a, rq, da, da) * mean.r_bar;
  // sum_r'' dL~_{r - r''} A_r'' dR~_{r'' - r'}: O(N d^2 da^2) per block, no allocation.
  for (int r2 = 0; r2 < n; ++r2) {
    const cd* l = waves.dl.data() + static_cast<std::size_t>(circular_index(r - r2, n)) * d * da;
    const cd* c = a.data() + static_cast<std::size_t>(r2) * da * da;
    const cd* rr = waves.dr.data() + static_cast<std::size_t>(circular_index(r2 - rq, n)) * da * d;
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
      const int r = coarse[p], rq = coarse[q], m = circular_index(r - rq, n);
      Eigen::MatrixXcd blk = block(waves.dev, m, d, d);
      if (p == q) blk += block(t, r, d, d);
      if (axes) add_axis_coupling(model, mean, waves, r, rq, blk);
      e.block(p * d, q * d, d, d) = blk;
    }
  }
  return e;
}

}  // namespace

namespace detail {

void throw_preconditioner_singular(const std::string& what, cd sigma) {
  std::ostringstream os;
  os.precision(17);
  os << "singular system: CirculantPreconditioner: " << what << " is singular to working precision"
     << " at sigma = " << sigma.real() << (sigma.imag() < 0 ? " - " : " + ")
     << std::abs(sigma.imag()) << "i";
  throw SingularSystemError(os.str());
}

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

}  // namespace detail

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
      throw_preconditioner_singular("the coarse block E_S (" + std::to_string(k) + " waves)",
                                    sigma);
    }
  }

  // T_r^{-1} outside S (the S blocks replaced by the identity for the inversion, then zeroed).
  for (int r : coarse_) {
    for (int i = 0; i < dd; ++i) t[static_cast<std::size_t>(r) * dd + i] = (i % (d + 1) == 0);
  }
  inverse_.resize(t.size());
  const double rcond = detail::invert_blocks(n, d, t.data(), 0.0, inverse_.data());
  if (!(rcond > static_cast<double>(n) * d * std::numeric_limits<double>::epsilon())) {
    throw_preconditioner_singular("the circulant part T_r outside the coarse set", sigma);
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

}  // namespace bladerow
