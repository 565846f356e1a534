#include "bladerow/arrangement/eigen_swap.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "arrangement/hierarchical_sweep.hpp"
#include "arrangement/root_inclusion.hpp"
#include "arrangement/secular_kernels.hpp"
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

// 1/x as conj(x)/|x|^2 (std::complex's division calls libgcc's __divdc3, which guards against
// overflow and NaN): inf or NaN for x = 0, which the callers' safeguards catch.
cd reciprocal(cd x) {
  const double n = std::norm(x);
  return {x.real() / n, -x.imag() / n};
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
  int r = 0;               // active DOFs (<= 2d)
  std::size_t m = 0;       // padded pole count
  std::vector<double> cr;  // r^2 x m (entry k of pole j at k m + j): C_j = u_j w_j^T,
  std::vector<double> ci;  // C_j(p, q) is entry p r + q; u_j the rows of V at the active DOFs,
                           // w_j^T row j of V^{-1} K^{-1} P_a; zero on the padding
  Small dm;                // r x r: M' - M on the active DOFs
  SmallVec dk;             // r: diag(K' - K)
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
  const std::size_t m = detail::padded(static_cast<std::size_t>(size));
  lambda_re_.assign(m, detail::kPad);
  lambda_im_.assign(m, 0.0);
  for (Eigen::Index j = 0; j < size; ++j) {
    lambda_re_[static_cast<std::size_t>(j)] = lambda_(j).real();
    lambda_im_[static_cast<std::size_t>(j)] = lambda_(j).imag();
  }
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
  swap.m = detail::padded(static_cast<std::size_t>(n));
  const std::size_t rr = static_cast<std::size_t>(swap.r) * static_cast<std::size_t>(swap.r);
  swap.cr.assign(rr * swap.m, 0.0);
  swap.ci.assign(rr * swap.m, 0.0);
  for (int p = 0; p < swap.r; ++p) {
    for (int q = 0; q < swap.r; ++q) {
      const std::size_t base = static_cast<std::size_t>(p * swap.r + q) * swap.m;
      for (Eigen::Index j = 0; j < n; ++j) {
        const cd c = u(p, j) * wt(q, j);
        swap.cr[base + static_cast<std::size_t>(j)] = c.real();
        swap.ci[base + static_cast<std::size_t>(j)] = c.imag();
      }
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

using detail::kPad;

// The state's poles as the kernels read them.
struct Poles {
  const double* re;
  const double* im;
  std::size_t m;  // padded
};

// p'/p at z (header): -sum_j t_j + trace(S^{-1} S'), t_j = 1/(lambda_j - z), with
// G = sum_j t_j C_j and G' = sum_j t_j^2 C_j, R the active DOFs, fixed so that the R x R algebra
// is unrolled. One pass forms 1/|lambda_j - z|^2 (into `scratch`, m doubles), then each pass
// accumulates four entries of G and G' (secular_kernels.hpp): one for r = 2, four for r = 4.
template <int R>
cd log_derivative_fixed(const Poles& poles, const std::vector<double>& cr,
                        const std::vector<double>& ci, const Small& dm, const SmallVec& dk, cd z,
                        double* scratch) {
  constexpr int rr = R * R;
  const std::size_t m = poles.m;
  double sum[2];
  double g[rr][2];   // G(p, q) at p R + q (re, im)
  double gp[rr][2];  // G'
  detail::pole_inverses(poles.re, poles.im, m, z.real(), z.imag(), scratch);
  for (int k0 = 0; k0 < rr; k0 += 4) {  // four entries a pass
    const std::size_t at = static_cast<std::size_t>(k0) * m;
    double a[8];
    double b[8];
    detail::secular_sums4(poles.re, poles.im, scratch, cr.data() + at, ci.data() + at, m, m,
                          z.real(), z.imag(), sum, a, b);
    for (int k = 0; k < 4; ++k) {
      g[k0 + k][0] = a[2 * k];
      g[k0 + k][1] = a[2 * k + 1];
      gp[k0 + k][0] = b[2 * k];
      gp[k0 + k][1] = b[2 * k + 1];
    }
  }
  using Fixed = Eigen::Matrix<cd, R, R>;
  Fixed gm;
  Fixed gpm;
  Fixed dz;
  for (int k = 0; k < rr; ++k) {
    gm(k / R, k % R) = cd(g[k][0], g[k][1]);
    gpm(k / R, k % R) = cd(gp[k][0], gp[k][1]);
  }
  for (int p = 0; p < R; ++p) {
    for (int q = 0; q < R; ++q) dz(p, q) = dm(p, q);
    dz(p, p) -= z * dk(p);
  }
  const Fixed s = Fixed::Identity() + dz * gm;
  Fixed sp = dz * gpm;
  for (int p = 0; p < R; ++p) sp.row(p) -= dk(p) * gm.row(p);
  cd trace;
  if constexpr (R == 2) {
    // trace(S^{-1} S') by the adjugate: (s11 s'00 - s01 s'10 - s10 s'01 + s00 s'11) / det S.
    const cd num =
        s(1, 1) * sp(0, 0) - s(0, 1) * sp(1, 0) - s(1, 0) * sp(0, 1) + s(0, 0) * sp(1, 1);
    trace = num * reciprocal(s(0, 0) * s(1, 1) - s(0, 1) * s(1, 0));
  } else {
    trace = Eigen::PartialPivLU<Fixed>(s).solve(sp).trace();
  }
  return -cd(sum[0], sum[1]) + trace;
}

// The secular function of one swap at a point (r is 2 or 4: slot b's active DOFs mirror slot
// a's, dZ_b = -dZ_a, d <= 2).
struct Secular {
  Poles poles;
  const std::vector<double>& cr;
  const std::vector<double>& ci;
  const Small& dm;
  const SmallVec& dk;
  int r;
  mutable std::vector<double> scratch;
  cd c(int k, Eigen::Index j) const {  // C_j entry k
    const std::size_t at = static_cast<std::size_t>(k) * poles.m + static_cast<std::size_t>(j);
    return {cr[at], ci[at]};
  }
  cd log_derivative(cd z) const {
    if (r == 2) return log_derivative_fixed<2>(poles, cr, ci, dm, dk, z, scratch.data());
    if (r == 4) return log_derivative_fixed<4>(poles, cr, ci, dm, dk, z, scratch.data());
    throw std::logic_error("evaluate_swap: " + std::to_string(r) +
                           " active DOFs (2 or 4 expected)");
  }
};

// The Aberth step of root i at x = z_i with Newton's correction `newton` (p/p'), the repulsion
// of every other current root (zr, zi: padded positions). Safeguard: a step beyond a quarter of
// |z| (the repulsion's denominator near zero, or z on a pole) falls back to Newton's, then is
// clipped; a root never leaves the finite.
cd aberth_step(cd newton, std::vector<double>& zr, std::vector<double>& zi, std::size_t i) {
  const double xr = zr[i];
  const double xi = zi[i];
  zr[i] = kPad;  // itself out of the sum
  double rep[2];
  detail::repulsion_sum(zr.data(), zi.data(), zr.size(), xr, xi, rep);
  zr[i] = xr;
  return detail::aberth_correction(newton, cd(rep[0], rep[1]), cd(xr, xi));
}

// First-order starts z_j = lambda_j + w_j^T dZ(lambda_j) u_j = lambda_j + sum_pq dZ_pq C_j(q, p)
// (header), never on a pole; as padded positions (zr, zi).
void first_order_starts(const Eigen::VectorXcd& lambda, const Secular& swap,
                        std::vector<double>& zr, std::vector<double>& zi) {
  const Eigen::Index n = lambda.size();
  const int r = swap.r;
  zr.assign(detail::padded(static_cast<std::size_t>(n)), kPad);
  zi.assign(zr.size(), 0.0);
  for (Eigen::Index j = 0; j < n; ++j) {
    cd mass_part = 0.0;
    cd stiff_part = 0.0;
    for (int p = 0; p < r; ++p) {
      for (int q = 0; q < r; ++q) mass_part += swap.dm(p, q) * swap.c(q * r + p, j);
      stiff_part += swap.dk(p) * swap.c(p * r + p, j);
    }
    cd shift = mass_part - lambda(j) * stiff_part;
    // Never start on a pole: |shift| < 1e-13 max(1, |lambda_j|) becomes 1e-10 max(1, |lambda_j|).
    const double scale2 = std::max(1.0, std::norm(lambda(j)));
    if (std::norm(shift) < 1e-26 * scale2) shift = 1e-10 * std::sqrt(scale2);
    zr[static_cast<std::size_t>(j)] = (lambda(j) + shift).real();
    zi[static_cast<std::size_t>(j)] = (lambda(j) + shift).imag();
  }
}

// Candidates (header): the m largest first-order mu_bar, and the m largest optimistic ones,
// mu_bar(z_j) + |z_j - lambda_j| |d mu_bar / d gamma|(z_j), |d mu_bar/d gamma| =
// |gamma|^{-3/2} / 2 (eq. 12): a strongly moved mode (localised on a swapped slot), whose
// first-order prediction is least reliable, is refined too.
std::vector<std::size_t> select_candidates(const Eigen::VectorXcd& lambda,
                                           const std::vector<double>& zr,
                                           const std::vector<double>& zi, int m) {
  const std::size_t n = static_cast<std::size_t>(lambda.size());
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (static_cast<std::size_t>(m) >= n) return order;
  std::vector<double> mu(n);
  std::vector<double> optimistic(n);
  for (std::size_t j = 0; j < n; ++j) {
    const cd z(zr[j], zi[j]);
    const double abs_z = std::sqrt(std::norm(z));
    mu[j] = detail::inclusion_mu(z);
    optimistic[j] = mu[j] + 0.5 * std::sqrt(std::norm(z - lambda(static_cast<Eigen::Index>(j)))) /
                                (abs_z * std::sqrt(abs_z));
  }
  std::vector<std::size_t> picked;
  for (const std::vector<double>* key : {&mu, &optimistic}) {
    std::partial_sort(order.begin(), order.begin() + m, order.end(),
                      [&](std::size_t i, std::size_t j) { return (*key)[i] > (*key)[j]; });
    picked.insert(picked.end(), order.begin(), order.begin() + m);
  }
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  return picked;
}

// Candidates: Gauss-Seidel Aberth sweeps over the candidates until each step <= tol max(1, |z|).
EigenSwapResult iterate_candidates(const Secular& f, const Eigen::VectorXcd& lambda,
                                   std::vector<double>& zr, std::vector<double>& zi,
                                   const EigenSwapOptions& options) {
  const std::vector<std::size_t> active = select_candidates(lambda, zr, zi, options.candidates);
  EigenSwapResult result;
  std::vector<char> done(active.size(), 0);
  std::size_t remaining = active.size();
  for (int sweep = 0; sweep < options.max_iterations && remaining > 0; ++sweep) {
    result.iterations = sweep + 1;
    for (std::size_t c = 0; c < active.size(); ++c) {
      if (done[c]) continue;
      const std::size_t i = active[c];
      const cd x(zr[i], zi[i]);
      const cd step = aberth_step(reciprocal(f.log_derivative(x)), zr, zi, i);
      ++result.evaluations;
      zr[i] = (x - step).real();
      zi[i] = (x - step).imag();
      if (magnitude(step) <= options.step_tolerance * std::max(1.0, magnitude(x))) {
        done[c] = 1;
        --remaining;
      }
    }
  }
  result.converged = remaining == 0;
  result.mu_bar = -std::numeric_limits<double>::infinity();
  for (std::size_t i : active) {
    const double mu = mu_of(cd(zr[i], zi[i]));
    if (mu > result.mu_bar) {
      result.mu_bar = mu;
      result.gamma = cd(zr[i], zi[i]);
    }
  }
  return result;
}

// The r = 2 swap as hierarchical_sweep.hpp reads it.
detail::HierarchicalInput hierarchical_input(const Secular& f, std::size_t n,
                                             const EigenSwapOptions& options) {
  detail::HierarchicalInput in;
  in.n = n;
  in.lr = f.poles.re;
  in.li = f.poles.im;
  in.cr = f.cr.data();
  in.ci = f.ci.data();
  in.m = f.poles.m;
  for (int p = 0; p < 2; ++p) {
    in.dk[static_cast<std::size_t>(p)] = f.dk(p);
    for (int q = 0; q < 2; ++q) in.dm[static_cast<std::size_t>(2 * p + q)] = f.dm(p, q);
  }
  in.order = options.hierarchical_order;
  return in;
}

// AllRoots: Gauss-Seidel Aberth sweeps over the roots whose last Newton disc must still shrink
// (root_inclusion.hpp); after each sweep the discs of every root's last evaluation are checked.
EigenSwapResult iterate_all_roots(const Secular& f, const Eigen::VectorXcd& lambda,
                                  std::vector<double>& zr, std::vector<double>& zi,
                                  const EigenSwapOptions& options) {
  const std::size_t n = static_cast<std::size_t>(lambda.size());
  const int degree = static_cast<int>(n);
  std::vector<detail::InclusionDisc> discs(n);
  std::vector<cd> lpp(n);
  std::vector<char> need(n, 1);
  EigenSwapResult result;
  detail::InclusionCheck check;
  detail::InclusionWork work;
  int first = 0;
  std::vector<char> from_tree;
  if (f.r == 2 && options.hierarchical_min_size > 0 &&
      n >= static_cast<std::size_t>(options.hierarchical_min_size)) {
    detail::HierarchicalSweep h =
        detail::hierarchical_sweep(hierarchical_input(f, n, options), zr, zi);
    discs = std::move(h.discs);
    lpp = std::move(h.lpp);
    work.lpp_error = std::move(h.lpp_error);
    work.preset_delta2 = std::move(h.delta2);
    from_tree.assign(n, 1);
    result.evaluations += degree;
    result.iterations = first = 1;
    check = detail::check_inclusion(discs, lpp, options.mu_tolerance, need, work);
  }
  for (int sweep = first; sweep < options.max_iterations && !check.certified; ++sweep) {
    result.iterations = sweep + 1;
    for (std::size_t i = 0; i < n; ++i) {
      if (!need[i]) continue;
      const cd x(zr[i], zi[i]);
      if (!from_tree.empty()) {
        from_tree[i] = 0;
        work.lpp_error[i] = 0.0;
      }
      lpp[i] = f.log_derivative(x);
      discs[i] = {x, detail::newton_radius(degree, lpp[i], x)};
      const cd step = aberth_step(reciprocal(lpp[i]), zr, zi, i);
      ++result.evaluations;
      zr[i] = (x - step).real();
      zi[i] = (x - step).imag();
    }
    check = detail::check_inclusion(discs, lpp, options.mu_tolerance, need, work);
    if (check.certified) break;
  }
  // Trace identity (a consistency check): a swap permutes H's diagonal blocks, so the roots sum
  // to sum lambda; the discs' centres are within sum rho of that.
  cd sum_centres = 0.0;
  double sum_radii = 0.0;
  double norm = 0.0;
  for (const auto& d : discs) {
    sum_centres += d.center;
    sum_radii += d.radius;
    norm += std::abs(d.center);
  }
  const double gap = std::abs(sum_centres - lambda.sum());
  result.trace_error = gap / std::max(norm, 1e-300);
  const bool trace_ok = gap <= sum_radii + options.trace_tolerance * norm;
  result.certified = check.certified && trace_ok;
  result.hierarchical_discs = static_cast<int>(std::count(from_tree.begin(), from_tree.end(), 1));
  result.converged = result.certified;
  result.error_bound = check.error_bound;
  result.gamma = check.gamma;
  result.mu_bar = mu_of(check.gamma);
  return result;
}

}  // namespace

EigenSwapResult EigenSwapState::evaluate_swap(int slot_a, int slot_b,
                                              const EigenSwapOptions& options) const {
  if (options.candidates < 1 || options.max_iterations < 1 || !(options.step_tolerance > 0.0) ||
      !(options.trace_tolerance > 0.0) || !(options.mu_tolerance > 0.0) ||
      options.hierarchical_min_size < 0 || options.hierarchical_order < 1 ||
      options.hierarchical_order > detail::kMaxOrder) {
    throw std::invalid_argument(
        "evaluate_swap: candidates, max_iterations and hierarchical_order must be >= 1 "
        "(hierarchical_order <= 40), hierarchical_min_size >= 0, the tolerances > 0");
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
    if (options.all_roots) same.error_bound = 0.0;
    return same;
  }
  const Secular f{{lambda_re_.data(), lambda_im_.data(), swap.m},
                  swap.cr,
                  swap.ci,
                  swap.dm,
                  swap.dk,
                  swap.r,
                  std::vector<double>(swap.m)};
  std::vector<double> zr;
  std::vector<double> zi;
  first_order_starts(lambda_, f, zr, zi);
  return options.all_roots ? iterate_all_roots(f, lambda_, zr, zi, options)
                           : iterate_candidates(f, lambda_, zr, zi, options);
}

}  // namespace bladerow
