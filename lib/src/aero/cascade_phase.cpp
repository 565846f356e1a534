#include "aero/cascade_phase.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "aero/cascade_pressure.hpp"
#include "aero/dense_solve.hpp"
#include "aero/exp_integral.hpp"
#include "aero/isolated_upstream.hpp"
#include "aero/simd_clones.hpp"

namespace bladerow::detail {

namespace {

constexpr double kPi = M_PI;
const cdouble kI(0.0, 1.0);
// Far series: terms up to the first m whose bound e^{-2 pi m |X - x'| cos(xi)/s} (nearest
// source) is below kFarBound, as RowKernel::far_upstream_block does per source.
constexpr double kFarBound = 1e-18;
constexpr int kFarMaxTerms = 100000;
// Sources per pass of the far moments' accumulation (CascadePhase::far_moments).
constexpr int kLanes = 4;
// Near nodes per kernel block (CascadePhase constructor): 4096 x 256 modes = 16 MB.
constexpr int kNearBlock = 4096;

}  // namespace

AeroCoefficients coefficients_from_forces(const CanonicalForces& forces, double k,
                                          double elastic_axis) {
  // Lift = rho V^2 b int p dx (up), moment about a = -rho V^2 b^2 int p (x - a) dx (nose up);
  // eq. (8): l = -(1/(pi k^2)) int p [1 or (x - a)] dx per unit h/b, alpha, w/V.
  const double a = elastic_axis;
  const cdouble F_h = forces.F(0), X_h = forces.X(0);
  const cdouble F_a = forces.F(1) - a * forces.F(0), X_a = forces.X(1) - a * forces.X(0);
  const cdouble F_w = forces.F(2), X_w = forces.X(2);
  const double scale = -1.0 / (kPi * k * k);
  AeroCoefficients out;
  out.motion(0, 0) = scale * F_h;
  out.motion(0, 1) = scale * F_a;
  out.motion(1, 0) = scale * (X_h - a * F_h);
  out.motion(1, 1) = scale * (X_a - a * F_a);
  out.wake(0) = scale * F_w;
  out.wake(1) = scale * (X_w - a * F_w);
  return out;
}

FrequencyTerms::FrequencyTerms(const CollocationGrid& grid, const UpstreamRule& rule, double k)
    : k_(k), X_(rule.X) {
  const int M = grid.M;
  const double w = kPi / M;
  // Isolated blade: the Glauert-basis functional turned into nodal weights, T^T u = U_glauert.
  const std::vector<cdouble> Ug = isolated_upstream_functional(k, M);
  Eigen::VectorXcd ug(M);
  for (int l = 0; l < M; ++l) ug(l) = Ug[l];
  point_ = grid.transposed_lu.solve(ug);
  // Isolated tail of the far region, (1/(2 pi)) e^{ikx'} E1(ik(x' - X)) per source x'.
  for (int q = 0; q < M; ++q) {
    const double xq = grid.x(q);
    point_(q) -=
        w * std::exp(cdouble(0.0, k * xq)) * exp_integral_e1_imag(k * (xq - X_)) / (2.0 * kPi);
  }
  near_.resize(rule.size());
  for (int i = 0; i < rule.size(); ++i) {
    near_(i) = w * rule.w[i] * std::exp(cdouble(0.0, k * rule.x[i]));
  }
  far_factor_ = w * 0.5 * kI * std::exp(cdouble(0.0, k * X_));
}

CascadePhase::CascadePhase(const CollocationGrid& grid, const RowKernel& kernel,
                           const UpstreamRule& rule)
    : beta_(kernel.beta()), X_(rule.X), d_(kernel.offset()) {
  const int M = grid.M;
  // The near kernel block in blocks of rows: all nodes x M modes at once would be 16 n M
  // bytes (hundreds of MB for the longest admissible near regions, admissible_domain.hpp),
  // the blocks keep it to 16 kNearBlock M. (Up to kNearBlock rows it is one block.)
  Eigen::MatrixXcd Kn;
  if (rule.size() <= kNearBlock) {
    kernel.regular_block(rule.x.data(), rule.size(), grid.x.data(), M, Kn);
    solve(grid, steady_row_operator(grid, kernel), Kn);
    return;
  }
  solve(grid, steady_row_operator(grid, kernel), Eigen::MatrixXcd(0, M));
  V_.resize(rule.size(), 3);
  for (int i0 = 0; i0 < rule.size(); i0 += kNearBlock) {
    const int rows = std::min(kNearBlock, rule.size() - i0);
    kernel.regular_block(rule.x.data() + i0, rows, grid.x.data(), M, Kn);
    V_.middleRows(i0, rows).noalias() = Kn * z_;
  }
}

FarSteps::FarSteps(const CollocationGrid& grid, const RowKernel& kernel, double X)
    : re(grid.M), im(grid.M) {
  // e^{2 pi i D/d} = e^{2 pi D cx} e^{2 pi i D sx}, D = X - x_q (far_moments).
  const double cx = std::cos(kernel.stagger()) / kernel.gap();
  const double sx = std::sin(kernel.stagger()) / kernel.gap();
  for (int q = 0; q < grid.M; ++q) {
    const double D = X - grid.x(q);
    const double e2 = std::exp(2.0 * kPi * D * cx);
    re[q] = e2 * std::cos(2.0 * kPi * D * sx);
    im[q] = e2 * std::sin(2.0 * kPi * D * sx);
  }
}

CascadePairs::CascadePairs(const CollocationGrid& grid, const RowKernel& kernel,
                           const UpstreamRule& rule)
    : steady(kernel, grid.x.data(), grid.M, grid.x.data(), grid.M),
      near(kernel, rule.x.data(), rule.size(), grid.x.data(), grid.M),
      far(grid, kernel, rule.X) {}

CascadePhase::CascadePhase(const CollocationGrid& grid, const RowKernel& kernel,
                           const UpstreamRule& rule, const CascadePairs& pairs)
    : CascadePhase(grid, kernel, rule, pairs, PhasePoints(kernel, grid.x.data(), grid.M),
                   PhasePoints(kernel, rule.x.data(), rule.size())) {}

CascadePhase::CascadePhase(const CollocationGrid& grid, const RowKernel& kernel,
                           const UpstreamRule& rule, const CascadePairs& pairs,
                           const PhasePoints& nodes, const PhasePoints& upstream)
    : beta_(kernel.beta()), X_(rule.X), d_(kernel.offset()) {
  const int M = grid.M;
  if (pairs.steady.sources() != M || pairs.near.targets() != rule.size() || nodes.m.size() != M ||
      upstream.m.size() != rule.size()) {
    throw std::logic_error("CascadePhase: CascadePairs or PhasePoints of another grid or rule");
  }
  Eigen::MatrixXcd K;
  pairs.steady.evaluate(kernel, nodes, nodes, K);
  // As steady_row_operator: the midpoint rule in theta (cascade_pressure.cpp).
  K *= M_PI / M;
  K += grid.isolated_steady.cast<cdouble>();
  solve(grid, K, Eigen::MatrixXcd(0, M), &pairs.far, &nodes);
  pairs.near.apply(kernel, upstream, nodes, z_, V_);  // V = K_reg z on the near nodes
}

void CascadePhase::solve(const CollocationGrid& grid, const Eigen::MatrixXcd& b0,
                         const Eigen::MatrixXcd& near, const FarSteps* steps,
                         const PhasePoints* nodes) {
  const int M = grid.M;
  const double w = kPi / M;
  Eigen::MatrixXcd E(M, 3);
  for (int j = 0; j < M; ++j) {
    const double x = grid.x(j);
    E(j, 0) = 1.0;
    E(j, 1) = x;
    E(j, 2) = x * x;
  }
  z_ = solve_dense(b0, E);
  F_ = w * z_.colwise().sum().transpose();
  Xm_ = w * (z_.transpose() * grid.x.cast<cdouble>());
  // V = K_reg z on the near nodes.
  V_.noalias() = near * z_;
  far_moments(grid, steps, nodes);
}

BLADEROW_SIMD_CLONES
void CascadePhase::far_moments(const CollocationGrid& grid, const FarSteps* steps,
                               const PhasePoints* nodes) {
  // Far moments: e^{lambda_m D} = e^{lambda_0 D} (e^{2 pi i D/d})^m, D = X - x_q < 0,
  // lambda_m = i (beta + 2 pi m)/d, mu_m = i (beta - 2 pi m)/conj(d) (row_kernel.cpp). With
  // 1/d = (sx - i cx), sx = sin(xi)/s, cx = cos(xi)/s: e^{2 pi i D/d} = e^{2 pi D cx}
  // e^{2 pi i D sx}, e^{-2 pi i D/conj d} its conjugate, e^{lambda_0 D} = e^{beta D cx}
  // e^{i beta D sx} and e^{mu_0 D} = e^{-beta D cx} e^{i beta D sx}. With the nodes'
  // PhasePoints (m_q = e^{beta x_q cx}, ph_q = e^{i beta x_q sx}) these are
  // e^{beta X (cx + i sx)} conj(ph_q)/m_q and e^{beta X (-cx + i sx)} conj(ph_q) m_q: two
  // exponentials per phase instead of three per node (|beta X cx| <= 2 pi (1 + cx): L <= s/c,
  // upstream_rule.cpp, so no overflow).
  const int M = grid.M;
  const double gap = std::abs(d_);
  const double cx = d_.imag() / (gap * gap), sx = d_.real() / (gap * gap);
  const double decay = std::exp(2.0 * kPi * (X_ - grid.x(0)) * cx);  // slowest source
  int m_max = kFarMaxTerms;
  if (decay < 1.0) {
    m_max = static_cast<int>(
        std::min<double>(kFarMaxTerms, std::ceil(std::log(kFarBound) / std::log(decay))));
  }
  m_max = std::max(m_max, 1) + 1;
  // P to m_max, Q to m_max + 1 (the mirrored phase's P_{m_max} is conj Q_{m_max + 1},
  // `mirrored`). Per source q (padded to whole blocks of kLanes, the padding all 0):
  // el = e^{lambda_m D}, em = e^{mu_{m+1} D}, the step rl = e^{2 pi i D/d}, z; per m the sums
  // over q run in kLanes partial sums (a vectorisable loop; the lanes are added at the end).
  const int nq = (M + kLanes - 1) / kLanes * kLanes;
  std::vector<double> state(static_cast<std::size_t>(12) * nq, 0.0);
  double* __restrict elr = state.data();
  double* __restrict eli = elr + nq;
  double* __restrict emr = eli + nq;
  double* __restrict emi = emr + nq;
  double* __restrict rlr = emi + nq;
  double* __restrict rli = rlr + nq;
  double* zr = rli + nq;  // zr + j nq: Re z_j, then zi + j nq: Im z_j
  double* zi = zr + 3 * nq;
  const double eX = std::exp(beta_ * X_ * cx);
  const double cX = std::cos(beta_ * X_ * sx), sX = std::sin(beta_ * X_ * sx);
  for (int q = 0; q < M; ++q) {
    const double D = X_ - grid.x(q);
    if (steps) {
      rlr[q] = steps->re[q], rli[q] = steps->im[q];
    } else {
      const double e2 = std::exp(2.0 * kPi * D * cx);
      rlr[q] = e2 * std::cos(2.0 * kPi * D * sx), rli[q] = e2 * std::sin(2.0 * kPi * D * sx);
    }
    double eb, inv_eb, cb, sb;  // e^{beta D cx}, its inverse, e^{i beta D sx} = cb + i sb
    if (nodes) {
      const double pr_q = nodes->ph_re(q), pi_q = nodes->ph_im(q);
      eb = eX * nodes->inv_m(q), inv_eb = nodes->m(q) / eX;
      cb = cX * pr_q + sX * pi_q, sb = sX * pr_q - cX * pi_q;
    } else {
      eb = std::exp(beta_ * D * cx), inv_eb = 1.0 / eb;
      cb = std::cos(beta_ * D * sx), sb = std::sin(beta_ * D * sx);
    }
    elr[q] = eb * cb, eli[q] = eb * sb;  // e^{lambda_0 D}
    // e^{mu_0 D} e^{-2 pi i D/conj d}: (cb + i sb)/eb times (rlr - i rli).
    emr[q] = (cb * rlr[q] + sb * rli[q]) * inv_eb, emi[q] = (sb * rlr[q] - cb * rli[q]) * inv_eb;
    for (int j = 0; j < 3; ++j) zr[j * nq + q] = z_(q, j).real(), zi[j * nq + q] = z_(q, j).imag();
  }
  P_.resize(m_max + 1, 3);
  Q_.resize(m_max + 2, 3);
  Q_.row(0).setZero();
  for (int m = 0; m <= m_max; ++m) {
    // sum[c][lane]: c = Re P_mj, Im P_mj, Re Q_(m+1)j, Im Q_(m+1)j for j = 0, 1, 2.
    double sum[12][kLanes] = {};
    for (int q0 = 0; q0 < nq; q0 += kLanes) {
      for (int j = 0; j < 3; ++j) {
        const double* __restrict a = zr + j * nq + q0;
        const double* __restrict b = zi + j * nq + q0;
        for (int l = 0; l < kLanes; ++l) {
          const int q = q0 + l;
          sum[j][l] += elr[q] * a[l] - eli[q] * b[l];
          sum[3 + j][l] += elr[q] * b[l] + eli[q] * a[l];
          sum[6 + j][l] += emr[q] * a[l] - emi[q] * b[l];
          sum[9 + j][l] += emr[q] * b[l] + emi[q] * a[l];
        }
      }
      for (int l = 0; l < kLanes; ++l) {
        const int q = q0 + l;
        const double tr = elr[q] * rlr[q] - eli[q] * rli[q];  // el *= rl
        eli[q] = elr[q] * rli[q] + eli[q] * rlr[q];
        elr[q] = tr;
        const double ur = emr[q] * rlr[q] + emi[q] * rli[q];  // em *= conj(rl)
        emi[q] = emi[q] * rlr[q] - emr[q] * rli[q];
        emr[q] = ur;
      }
    }
    double total[12];
    for (int c = 0; c < 12; ++c) {
      total[c] = 0.0;
      for (int l = 0; l < kLanes; ++l) total[c] += sum[c][l];
    }
    for (int j = 0; j < 3; ++j) {
      P_(m, j) = cdouble(total[j], total[3 + j]);
      Q_(m + 1, j) = cdouble(total[6 + j], total[9 + j]);
    }
  }
}

CascadePhase CascadePhase::mirrored(const CollocationGrid& grid, double beta) const {
  if (grid.M != z_.rows() || !(beta > 0.0 && beta < 2.0 * kPi)) {
    throw std::logic_error("CascadePhase::mirrored: another grid or beta outside (0, 2 pi)");
  }
  CascadePhase out;
  out.beta_ = beta;
  out.X_ = X_;
  out.d_ = d_;
  out.z_ = z_.conjugate();
  out.F_ = F_.conjugate();
  out.Xm_ = Xm_.conjugate();
  out.V_ = V_.conjugate();
  // Far moments of beta' = 2 pi - beta: lambda'_m = (2 pi (m + 1) - beta)(cx + i sx) =
  // conj(mu_{m+1}) and mu'_m = (beta + 2 pi (m - 1))(cx - i sx) = conj(lambda_{m-1}) (D real),
  // and z' = conj z: P'_m = conj Q_{m+1}, Q'_m = conj P_{m-1}, the same sums, no exponential.
  const Eigen::Index rows = P_.rows();  // m_max + 1; Q_ has m_max + 2
  out.P_ = Q_.bottomRows(rows).conjugate();
  out.Q_.resize(rows + 1, 3);
  out.Q_.row(0).setZero();
  out.Q_.bottomRows(rows) = P_.conjugate();
  return out;
}

namespace {

// The PhasePoints of beta_r = 2 pi r/N at fixed points, r = 0, 1, 2, ... in turn, as the
// product of two exact ones: beta_r = beta_{8a} + beta_j (r = 8a + j, 0 <= j < 8), so
// e^{beta_r x c} = e^{beta_{8a} x c} e^{beta_j x c} (c = cos(xi)/s, and i sin(xi)/s for ph):
// one rounding more than the direct exp/sincos, and a row needs the 7 exact sets of
// beta_1..beta_7 plus one per 8 phases instead of one per phase.
class RowPhasePoints {
 public:
  RowPhasePoints(double gap, double stagger, int blades, const double* x, int n)
      : gap_(gap), stagger_(stagger), blades_(blades), x_(x), n_(n) {
    for (int j = 1; j < kBase && j < blades; ++j) step_.emplace_back(beta(j), gap, stagger, x, n);
  }
  const PhasePoints& at(int r) {
    const int j = r % kBase;
    if (j == 0) {
      base_ = std::make_unique<PhasePoints>(beta(r), gap_, stagger_, x_, n_);
      return *base_;
    }
    const PhasePoints& s = step_[j - 1];
    if (!current_) current_ = std::make_unique<PhasePoints>(*base_);
    current_->m = base_->m * s.m;
    current_->inv_m = base_->inv_m * s.inv_m;
    current_->ph_re = base_->ph_re * s.ph_re - base_->ph_im * s.ph_im;
    current_->ph_im = base_->ph_re * s.ph_im + base_->ph_im * s.ph_re;
    return *current_;
  }

 private:
  static constexpr int kBase = 8;
  double beta(int r) const { return 2.0 * kPi * r / blades_; }
  double gap_, stagger_;
  int blades_;
  const double* x_;
  int n_;
  std::vector<PhasePoints> step_;
  std::unique_ptr<PhasePoints> base_, current_;
};

}  // namespace

void for_each_row_phase(const CollocationGrid& grid, double gap_semichords, double stagger,
                        int blades, const UpstreamRule& rule,
                        const std::function<void(int, const CascadePhase&)>& visit) {
  // Long near regions (rule.size() > kNearBlock): the blocked construction, no kept pairs.
  const bool keep_pairs = rule.size() <= kNearBlock;
  std::unique_ptr<CascadePairs> pairs;
  if (keep_pairs) {
    pairs = std::make_unique<CascadePairs>(grid, RowKernel(gap_semichords, stagger, 0.0), rule);
  }
  std::unique_ptr<RowPhasePoints> nodes, upstream;
  if (keep_pairs) {
    nodes =
        std::make_unique<RowPhasePoints>(gap_semichords, stagger, blades, grid.x.data(), grid.M);
    upstream = std::make_unique<RowPhasePoints>(gap_semichords, stagger, blades, rule.x.data(),
                                                rule.size());
  }
  for (int r = 0; 2 * r <= blades; ++r) {
    const RowKernel kernel(gap_semichords, stagger, 2.0 * kPi * r / blades);
    const CascadePhase phase =
        keep_pairs ? CascadePhase(grid, kernel, rule, *pairs, nodes->at(r), upstream->at(r))
                   : CascadePhase(grid, kernel, rule);
    visit(r, phase);
    if (r > 0 && 2 * r < blades)
      visit(blades - r, phase.mirrored(grid, 2.0 * kPi * (blades - r) / blades));
  }
}

std::vector<CascadePhase> row_phases(const CollocationGrid& grid, double gap_semichords,
                                     double stagger, int blades, const UpstreamRule& rule) {
  std::vector<std::unique_ptr<CascadePhase>> slots(blades);
  for_each_row_phase(
      grid, gap_semichords, stagger, blades, rule,
      [&](int r, const CascadePhase& phase) { slots[r] = std::make_unique<CascadePhase>(phase); });
  std::vector<CascadePhase> phases;
  phases.reserve(blades);
  for (auto& slot : slots) phases.push_back(std::move(*slot));
  return phases;
}

CanonicalForces CascadePhase::forces(const FrequencyTerms& terms) const {
  if (terms.terms() != z_.rows() || terms.near_nodes() != V_.rows() || terms.near_start() != X_) {
    throw std::logic_error("CascadePhase::forces: FrequencyTerms of another grid or near rule");
  }
  const double k = terms.k();
  // gamma_j = U[z_j] (see the header).
  Eigen::RowVector3cd gamma = terms.point().transpose() * z_;
  gamma.noalias() += terms.near().transpose() * V_;
  const cdouble kd = k * d_, kdb = k * std::conj(d_);
  // i/w = i conj(w)/|w|^2 in real arithmetic (no call of the run-time library's scaled complex
  // division per term; |w| >= k s |cos xi| >= ~1e-8 in the admissible domain: no underflow).
  auto i_over = [](cdouble w) {
    const double n = w.real() * w.real() + w.imag() * w.imag();
    return cdouble(w.imag() / n, w.real() / n);
  };
  Eigen::RowVector3cd far = -i_over(kd + beta_) * P_.row(0);
  for (int m = 1; m < P_.rows(); ++m) {
    const double bm = 2.0 * kPi * m;
    far += -i_over(kd + (beta_ + bm)) * P_.row(m) + i_over(kdb + (beta_ - bm)) * Q_.row(m);
  }
  gamma += terms.far_factor() * far;

  // Right-hand sides r = a_0 1 + a_1 x + a_2 x^2 (w~ of cascade_pressure.cpp, V = 1, omega = k):
  //  heave (h/b = 1, down):  w~ = -ik + k^2 (x + 1)
  //  pitch about mid-chord:  w~ = -1 - ik x - ik (x + 1) + k^2 (x^2 - 1)/2
  //  gust, upwash e^{-ikx}:  w~ = -e^{ik}
  const cdouble ik(0.0, k), eik = std::exp(ik), c = ik * eik;
  const double k2 = k * k;
  const cdouble a[3][3] = {
      {-ik + k2, k2, 0.0}, {-1.0 - ik - 0.5 * k2, -2.0 * ik, 0.5 * k2}, {-eik, 0.0, 0.0}};
  const cdouble denom = 1.0 - c * gamma(0);
  CanonicalForces out;
  for (int p = 0; p < 3; ++p) {
    cdouble num = 0.0, F = 0.0, X = 0.0;
    for (int j = 0; j < 3; ++j) {
      num += a[p][j] * gamma(j);
      F += a[p][j] * F_(j);
      X += a[p][j] * Xm_(j);
    }
    const cdouble ct = c * num / denom;
    out.F(p) = F + ct * F_(0);
    out.X(p) = X + ct * Xm_(0);
  }
  return out;
}

}  // namespace bladerow::detail
