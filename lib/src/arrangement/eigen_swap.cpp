#include "bladerow/arrangement/eigen_swap.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "bladerow/solvers/complex_frequency.hpp"
#include "linalg/dense_eigen.hpp"

namespace bladerow {

namespace {

using cd = std::complex<double>;
// The 2d x 2d matrices of the secular determinant (d <= 2): no heap allocation.
using Small = Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
using SmallVec = Eigen::Matrix<cd, Eigen::Dynamic, 1, 0, 4, 1>;

double mu_of(cd gamma) {
  return frequency_from_gamma(gamma).mu_bar;
}

// |x| as sqrt(re^2 + im^2), std::abs (hypot, several times slower) only where the squares
// overflow or are not finite; differs from std::abs by rounding only.
double magnitude(cd x) {
  const double n = std::norm(x);
  return std::isfinite(n) ? std::sqrt(n) : std::abs(x);
}

void check_slot(int slot, int n, const char* name) {
  if (slot < 0 || slot >= n) {
    throw std::invalid_argument(std::string("evaluate_swap: ") + name + " = " +
                                std::to_string(slot) + " is not a slot (0 .. " +
                                std::to_string(n - 1) + ")");
  }
}

}  // namespace

// The per-swap data of the secular determinant (header: U, W^T, dM, dK), restricted to the
// active DOFs of the two slots: those where dM or dK has a non-zero entry. dZ(gamma) is zero
// outside them for every gamma, so P dZ P^T = P_a dZ_a P_a^T and
// det(I_2d + dZ G) = det(I_r + dZ_a G_a), G_a = P_a^T Z^{-1} P_a (exact; r = 2 instead of 4
// when the blades differ only in omega_alpha, r = 0 when they are identical).
struct EigenSwapState::Swap {
  int r = 0;           // active DOFs (<= 2d)
  Eigen::MatrixXcd c;  // r^2 x n: column j is C_j = u_j w_j^T (C_j(p, q) at p r + q), u_j the
                       // rows of V at the active DOFs, w_j^T row j of V^{-1} K^{-1} P_a
  Small dm;            // r x r: M' - M on the active DOFs
  SmallVec dk;         // r: diag(K' - K)
};

double dense_max_mu_bar(const BladeRow& row, const AeroTable& table, const PhysicalAero& aero) {
  const RowSpectrum spectrum = row_spectrum(row, table, aero, SpectrumBackend::Lapack, false);
  double best = -std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < spectrum.gamma.size(); ++j) {
    best = std::max(best, mu_of(spectrum.gamma(j)));
  }
  return best;
}

EigenSwapState::EigenSwapState(const BladeRow& row, const AeroTable& table,
                               const PhysicalAero& aero)
    : row_(row) {
  row_.validate();
  if (!aero.fits(row_)) {
    throw std::invalid_argument(
        "EigenSwapState: the aerodynamic part does not fit the row (N, DOF model or a common "
        "elastic axis)");
  }
  (void)table;  // A_phys comes from `aero` (built from `table`)
  n_ = row_.size();
  omega0_ = reference_frequency(row_);
  blocks_.reserve(static_cast<std::size_t>(n_));
  for (const auto& blade : row_.blades)
    blocks_.push_back(impedance_blocks(blade, omega0_, row_.dof));
  d_ = static_cast<int>(blocks_.front().stiffness.size());
  const Eigen::Index size = static_cast<Eigen::Index>(n_) * d_;

  // H = K^{-1}(M + A_phys) (row_impedance.hpp; = D + G A_phys of physical_system.hpp).
  Eigen::MatrixXcd h = aero.A_phys;
  Eigen::VectorXcd k_diag(size);
  for (int s = 0; s < n_; ++s) {
    const auto& b = blocks_[static_cast<std::size_t>(s)];
    h.block(s * d_, s * d_, d_, d_) += b.mass;
    k_diag.segment(s * d_, d_) = b.stiffness;
  }
  h = k_diag.cwiseInverse().asDiagonal() * h;

  detail::DenseEigenDecomposition eig = detail::dense_eigen(h, detail::EigenvectorSides::Right);
  lambda_ = std::move(eig.values);
  v_ = std::move(eig.right);
  // W = V^{-1} K^{-1}: Z(gamma)^{-1} = V (Lambda - gamma)^{-1} W.
  w_ = Eigen::PartialPivLU<Eigen::MatrixXcd>(v_).inverse() * k_diag.cwiseInverse().asDiagonal();
  max_mu_bar_ = -std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < size; ++j) max_mu_bar_ = std::max(max_mu_bar_, mu_of(lambda_(j)));
}

EigenSwapState::Swap EigenSwapState::prepare(int slot_a, int slot_b) const {
  check_slot(slot_a, n_, "slot_a");
  check_slot(slot_b, n_, "slot_b");
  if (slot_a == slot_b) throw std::invalid_argument("evaluate_swap: slot_a == slot_b");
  const auto& ba = blocks_[static_cast<std::size_t>(slot_a)];
  const auto& bb = blocks_[static_cast<std::size_t>(slot_b)];
  // Slot a receives blade B, slot b blade A: dZ_a = (M_B - M_A) - gamma (K_B - K_A) = -dZ_b.
  const int full = 2 * d_;
  Small dm = Small::Zero(full, full);
  dm.block(0, 0, d_, d_) = bb.mass - ba.mass;
  dm.block(d_, d_, d_, d_) = ba.mass - bb.mass;
  SmallVec dk(full);
  dk.head(d_) = bb.stiffness - ba.stiffness;
  dk.tail(d_) = ba.stiffness - bb.stiffness;
  std::vector<int> local;  // active positions within the 2d DOFs of the two slots
  for (int i = 0; i < full; ++i) {
    if (dk(i) != cd(0.0) || !dm.row(i).isZero(0.0) || !dm.col(i).isZero(0.0)) local.push_back(i);
  }
  Swap swap;
  swap.r = static_cast<int>(local.size());
  std::vector<Eigen::Index> idx;
  for (int i : local) {
    const int slot = i < d_ ? slot_a : slot_b;
    idx.push_back(static_cast<Eigen::Index>(slot) * d_ + i % d_);
  }
  const Eigen::MatrixXcd u = v_(idx, Eigen::all);               // r x n
  const Eigen::MatrixXcd wt = w_(Eigen::all, idx).transpose();  // r x n: w_j as column j
  const Eigen::Index n = u.cols();
  swap.c.resize(static_cast<Eigen::Index>(swap.r) * swap.r, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int p = 0; p < swap.r; ++p) {
      for (int q = 0; q < swap.r; ++q) swap.c(p * swap.r + q, j) = u(p, j) * wt(q, j);
    }
  }
  swap.dm = Small(swap.r, swap.r);
  swap.dk = SmallVec(swap.r);
  for (int p = 0; p < swap.r; ++p) {
    swap.dk(p) = dk(local[static_cast<std::size_t>(p)]);
    for (int q = 0; q < swap.r; ++q) {
      swap.dm(p, q) = dm(local[static_cast<std::size_t>(p)], local[static_cast<std::size_t>(q)]);
    }
  }
  return swap;
}

namespace {

// p'/p at z (header): -sum_j t_j + trace(S^{-1} S'), t_j = 1/(lambda_j - z), with
// G = sum_j t_j C_j and G' = sum_j t_j^2 C_j, C_j = u_j w_j^T (column j of c: C_j(p, q) at
// p R + q), R the active DOFs, fixed so that the R x R algebra is unrolled. One pass forms
// t_j and t_j^2 (into `scratch`, 4 n doubles), then two entries of G and G' at a time are
// accumulated over the poles (their eight sums stay in registers: 12 % faster than all R^2 in
// one pass, bench_arrangement).
template <int R>
cd log_derivative_fixed(const Eigen::VectorXcd& lambda, const Eigen::MatrixXcd& c, const Small& dm,
                        const SmallVec& dk, cd z, double* scratch) {
  constexpr int rr = R * R;
  constexpr int kChunk = 2;
  const Eigen::Index n = lambda.size();
  // Real arithmetic (std::complex's multiplication and division check for NaN/inf and call
  // libgcc's __muldc3/__divdc3: the poles are finite and distinct from z here).
  double sum_re = 0.0;
  double sum_im = 0.0;
  const double zr = z.real();
  const double zi = z.imag();
  const double* lp = reinterpret_cast<const double*>(lambda.data());
  double* tp = scratch;
  for (Eigen::Index j = 0; j < n; ++j, lp += 2, tp += 4) {
    const double dr = lp[0] - zr;
    const double di = lp[1] - zi;
    const double inv = 1.0 / (dr * dr + di * di);
    const double tr = dr * inv;  // t = 1/(lambda_j - z)
    const double ti = -di * inv;
    tp[0] = tr;
    tp[1] = ti;
    tp[2] = tr * tr - ti * ti;  // t^2
    tp[3] = 2.0 * tr * ti;
    sum_re += tr;
    sum_im += ti;
  }
  double g[rr][2] = {};
  double gp[rr][2] = {};
  for (int k0 = 0; k0 < rr; k0 += kChunk) {
    const double* cp = reinterpret_cast<const double*>(c.data()) + 2 * k0;
    const double* t = scratch;
    for (Eigen::Index j = 0; j < n; ++j, cp += 2 * rr, t += 4) {
      for (int k = 0; k < kChunk; ++k) {
        const double cr = cp[2 * k];
        const double ci = cp[2 * k + 1];
        g[k0 + k][0] += t[0] * cr - t[1] * ci;
        g[k0 + k][1] += t[0] * ci + t[1] * cr;
        gp[k0 + k][0] += t[2] * cr - t[3] * ci;
        gp[k0 + k][1] += t[2] * ci + t[3] * cr;
      }
    }
  }
  using Fixed = Eigen::Matrix<cd, R, R>;
  Fixed gm;
  Fixed gpm;
  Fixed dz;
  for (int p = 0; p < R; ++p) {
    for (int q = 0; q < R; ++q) {
      gm(p, q) = cd(g[p * R + q][0], g[p * R + q][1]);
      gpm(p, q) = cd(gp[p * R + q][0], gp[p * R + q][1]);
      dz(p, q) = dm(p, q);
    }
    dz(p, p) -= z * dk(p);
  }
  const Fixed s = Fixed::Identity() + dz * gm;
  Fixed sp = dz * gpm;
  for (int p = 0; p < R; ++p) sp.row(p) -= dk(p) * gm.row(p);
  const Fixed x = Eigen::PartialPivLU<Fixed>(s).solve(sp);
  return -cd(sum_re, sum_im) + x.trace();
}

// r is 2 or 4: slot b's active DOFs mirror slot a's (dZ_b = -dZ_a), d <= 2.
cd log_derivative(const Eigen::VectorXcd& lambda, const Eigen::MatrixXcd& c, int r, const Small& dm,
                  const SmallVec& dk, cd z, double* scratch) {
  if (r == 2) return log_derivative_fixed<2>(lambda, c, dm, dk, z, scratch);
  if (r == 4) return log_derivative_fixed<4>(lambda, c, dm, dk, z, scratch);
  throw std::logic_error("evaluate_swap: " + std::to_string(r) + " active DOFs (2 or 4 expected)");
}

// First-order starts z_j = lambda_j + w_j^T dZ(lambda_j) u_j = lambda_j + sum_pq dZ_pq C_j(q, p)
// (header), never on a pole.
Eigen::VectorXcd first_order_starts(const Eigen::VectorXcd& lambda, const Eigen::MatrixXcd& c,
                                    int r, const Small& dm, const SmallVec& dk) {
  const Eigen::Index n = lambda.size();
  Eigen::VectorXcd z(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    cd mass_part = 0.0;
    cd stiff_part = 0.0;
    for (int p = 0; p < r; ++p) {
      for (int q = 0; q < r; ++q) mass_part += dm(p, q) * c(q * r + p, j);
      stiff_part += dk(p) * c(p * r + p, j);
    }
    cd shift = mass_part - lambda(j) * stiff_part;
    // Never start on a pole: |shift| < 1e-13 max(1, |lambda_j|) becomes 1e-10 max(1, |lambda_j|).
    const double scale2 = std::max(1.0, std::norm(lambda(j)));
    if (std::norm(shift) < 1e-26 * scale2) shift = 1e-10 * std::sqrt(scale2);
    z(j) = lambda(j) + shift;
  }
  return z;
}

// mu_bar(gamma) of eq. (12) written out for ranking: i/sqrt(gamma) = mu_bar + i nu_bar gives
// mu_bar = Im(sqrt(gamma)) / |gamma|, Im of the principal root with the sign of Im(gamma)
// (equal to mu_of up to rounding; only the candidates' order uses it).
double mu_rank(cd gamma, double abs_gamma) {
  const double im_root = std::sqrt(std::max(0.0, 0.5 * (abs_gamma - gamma.real())));
  return std::copysign(im_root, gamma.imag()) / abs_gamma;
}

// Candidates (header): the m largest first-order mu_bar, and the m largest optimistic ones,
// mu_bar(z_j) + |z_j - lambda_j| |d mu_bar / d gamma|(z_j), |d mu_bar/d gamma| =
// |gamma|^{-3/2} / 2 (eq. 12): a strongly moved mode (localised on a swapped slot), whose
// first-order prediction is least reliable, is refined too.
std::vector<Eigen::Index> select_candidates(const Eigen::VectorXcd& lambda,
                                            const Eigen::VectorXcd& z, int m) {
  const Eigen::Index n = z.size();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  if (m >= n) return order;
  std::vector<double> mu(static_cast<std::size_t>(n));
  std::vector<double> optimistic(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) {
    const double abs_z = std::sqrt(std::norm(z(j)));
    mu[j] = mu_rank(z(j), abs_z);
    optimistic[j] =
        mu[j] + 0.5 * std::sqrt(std::norm(z(j) - lambda(j))) / (abs_z * std::sqrt(abs_z));
  }
  std::vector<Eigen::Index> picked;
  for (const std::vector<double>* key : {&mu, &optimistic}) {
    std::partial_sort(order.begin(), order.begin() + m, order.end(),
                      [&](Eigen::Index i, Eigen::Index j) { return (*key)[i] > (*key)[j]; });
    picked.insert(picked.end(), order.begin(), order.begin() + m);
  }
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  return picked;
}

}  // namespace

EigenSwapResult EigenSwapState::evaluate_swap(int slot_a, int slot_b,
                                              const EigenSwapOptions& options) const {
  if (options.candidates < 1 || options.max_iterations < 1 || !(options.step_tolerance > 0.0) ||
      !(options.trace_tolerance > 0.0)) {
    throw std::invalid_argument(
        "evaluate_swap: candidates and max_iterations must be >= 1, the tolerances > 0");
  }
  const Swap swap = prepare(slot_a, slot_b);
  const Eigen::Index n = lambda_.size();

  if (swap.r == 0) {
    // The two blades are identical: the swapped row is the current one, its eigenvalues the
    // current ones exactly (certified for AllRoots: nothing to iterate).
    EigenSwapResult same;
    Eigen::Index top = 0;
    for (Eigen::Index j = 1; j < n; ++j) {
      if (mu_of(lambda_(j)) > mu_of(lambda_(top))) top = j;
    }
    same.mu_bar = max_mu_bar_;
    same.gamma = lambda_(top);
    same.converged = true;
    same.certified = options.all_roots;
    return same;
  }
  Eigen::VectorXcd z = first_order_starts(lambda_, swap.c, swap.r, swap.dm, swap.dk);
  std::vector<Eigen::Index> active = options.all_roots
                                         ? std::vector<Eigen::Index>(static_cast<std::size_t>(n))
                                         : select_candidates(lambda_, z, options.candidates);
  if (options.all_roots) std::iota(active.begin(), active.end(), 0);

  EigenSwapResult result;
  std::vector<double> scratch(4 * static_cast<std::size_t>(n));  // t_j, t_j^2 per root step
  std::vector<char> done(active.size(), 0);
  std::size_t remaining = active.size();
  for (int sweep = 0; sweep < options.max_iterations && remaining > 0; ++sweep) {
    result.iterations = sweep + 1;
    for (std::size_t c = 0; c < active.size(); ++c) {
      if (done[c]) continue;
      const Eigen::Index i = active[c];
      const cd zi = z(i);
      const cd newton =
          1.0 / log_derivative(lambda_, swap.c, swap.r, swap.dm, swap.dk, zi, scratch.data());
      double rep_re = 0.0;
      double rep_im = 0.0;
      for (Eigen::Index l = 0; l < n; ++l) {
        if (l == i) continue;
        const double dr = zi.real() - z(l).real();
        const double di = zi.imag() - z(l).imag();
        const double inv = 1.0 / (dr * dr + di * di);
        rep_re += dr * inv;
        rep_im -= di * inv;
      }
      const cd repulsion(rep_re, rep_im);
      // Safeguard: a step beyond a quarter of |z| (the repulsion's denominator near zero, or
      // z on a pole) falls back to Newton's, then is clipped; a root never leaves the finite.
      const double scale = std::max(1.0, magnitude(zi));
      cd step = newton / (1.0 - newton * repulsion);
      if (!std::isfinite(magnitude(step)) || magnitude(step) > 0.25 * scale) step = newton;
      if (!std::isfinite(magnitude(step))) step = 1e-8 * scale;
      if (magnitude(step) > 0.25 * scale) step *= 0.25 * scale / magnitude(step);
      z(i) = zi - step;
      if (magnitude(step) <= options.step_tolerance * scale) {
        done[c] = 1;
        --remaining;
      }
    }
  }
  result.converged = remaining == 0;
  result.mu_bar = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i : active) {
    const double mu = mu_of(z(i));
    if (mu > result.mu_bar) {
      result.mu_bar = mu;
      result.gamma = z(i);
    }
  }
  if (options.all_roots) {
    // Trace identity: a swap permutes H's diagonal blocks, so sum gamma' = sum lambda.
    const cd sum_new = z.sum();
    const cd sum_old = lambda_.sum();
    const double norm = z.cwiseAbs().sum();
    result.trace_error = std::abs(sum_new - sum_old) / std::max(norm, 1e-300);
    result.certified = result.converged && result.trace_error <= options.trace_tolerance;
  }
  return result;
}

}  // namespace bladerow
