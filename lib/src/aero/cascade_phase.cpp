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
    : beta_(kernel.beta()), X_(rule.X), d_(kernel.offset()) {
  const int M = grid.M;
  if (pairs.steady.sources() != M || pairs.near.targets() != rule.size()) {
    throw std::logic_error("CascadePhase: CascadePairs of another grid or near rule");
  }
  const PhasePoints nodes(kernel, grid.x.data(), M), upstream(kernel, rule.x.data(), rule.size());
  Eigen::MatrixXcd K;
  pairs.steady.evaluate(kernel, nodes, nodes, K);
  // As steady_row_operator: the midpoint rule in theta (cascade_pressure.cpp).
  K *= M_PI / M;
  K += grid.isolated_steady.cast<cdouble>();
  solve(grid, K, Eigen::MatrixXcd(0, M), &pairs.far);
  pairs.near.apply(kernel, upstream, nodes, z_, V_);  // V = K_reg z on the near nodes
}

void CascadePhase::solve(const CollocationGrid& grid, const Eigen::MatrixXcd& b0,
                         const Eigen::MatrixXcd& near, const FarSteps* steps) {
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
  far_moments(grid, steps);
}

BLADEROW_SIMD_CLONES
void CascadePhase::far_moments(const CollocationGrid& grid, const FarSteps* steps) {
  // Far moments: e^{lambda_m D} = e^{lambda_0 D} (e^{2 pi i D/d})^m, D = X - x_q < 0,
  // lambda_m = i (beta + 2 pi m)/d, mu_m = i (beta - 2 pi m)/conj(d) (row_kernel.cpp). With
  // 1/d = (sx - i cx), sx = sin(xi)/s, cx = cos(xi)/s: e^{2 pi i D/d} = e^{2 pi D cx}
  // e^{2 pi i D sx}, e^{-2 pi i D/conj d} its conjugate, e^{lambda_0 D} = e^{beta D cx}
  // e^{i beta D sx} and e^{mu_0 D} = e^{-beta D cx} e^{i beta D sx}.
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
  // Row-major accumulators (m_max + 1) x 3, real and imaginary parts apart.
  const std::size_t rows = static_cast<std::size_t>(m_max) + 1;
  std::vector<double> pr(3 * rows, 0.0), pi(3 * rows, 0.0), qr(3 * rows, 0.0), qi(3 * rows, 0.0);
  for (int q = 0; q < M; ++q) {
    const double D = X_ - grid.x(q);
    const double eb = std::exp(beta_ * D * cx);
    double rlr, rli;
    if (steps) {
      rlr = steps->re[q], rli = steps->im[q];
    } else {
      const double e2 = std::exp(2.0 * kPi * D * cx);
      rlr = e2 * std::cos(2.0 * kPi * D * sx), rli = e2 * std::sin(2.0 * kPi * D * sx);
    }
    const double cb = std::cos(beta_ * D * sx), sb = std::sin(beta_ * D * sx);
    double elr = eb * cb, eli = eb * sb;  // e^{lambda_0 D}
    // e^{mu_0 D} e^{-2 pi i D/conj d}: (cb + i sb)/eb times (rlr - i rli).
    double emr = (cb * rlr + sb * rli) / eb, emi = (sb * rlr - cb * rli) / eb;
    double zr[3], zi[3];
    for (int j = 0; j < 3; ++j) zr[j] = z_(q, j).real(), zi[j] = z_(q, j).imag();
    for (int j = 0; j < 3; ++j) {
      pr[j] += elr * zr[j] - eli * zi[j];
      pi[j] += elr * zi[j] + eli * zr[j];
    }
    for (int m = 1; m <= m_max; ++m) {
      const double tr = elr * rlr - eli * rli;
      eli = elr * rli + eli * rlr;
      elr = tr;
      double* __restrict Pr = pr.data() + 3 * m;
      double* __restrict Pi = pi.data() + 3 * m;
      double* __restrict Qr = qr.data() + 3 * m;
      double* __restrict Qi = qi.data() + 3 * m;
      for (int j = 0; j < 3; ++j) {
        Pr[j] += elr * zr[j] - eli * zi[j];
        Pi[j] += elr * zi[j] + eli * zr[j];
        Qr[j] += emr * zr[j] - emi * zi[j];
        Qi[j] += emr * zi[j] + emi * zr[j];
      }
      const double ur = emr * rlr + emi * rli;  // em *= conj(rl)
      emi = emi * rlr - emr * rli;
      emr = ur;
    }
  }
  P_.resize(m_max + 1, 3);
  Q_.resize(m_max + 1, 3);
  for (int m = 0; m <= m_max; ++m) {
    for (int j = 0; j < 3; ++j) {
      P_(m, j) = cdouble(pr[3 * m + j], pi[3 * m + j]);
      Q_(m, j) = cdouble(qr[3 * m + j], qi[3 * m + j]);
    }
  }
}

CascadePhase CascadePhase::mirrored(const CollocationGrid& grid, double beta,
                                    const FarSteps* steps) const {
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
  out.far_moments(grid, steps);
  return out;
}

void for_each_row_phase(const CollocationGrid& grid, double gap_semichords, double stagger,
                        int blades, const UpstreamRule& rule,
                        const std::function<void(int, const CascadePhase&)>& visit) {
  // Long near regions (rule.size() > kNearBlock): the blocked construction, no kept pairs.
  const bool keep_pairs = rule.size() <= kNearBlock;
  std::unique_ptr<CascadePairs> pairs;
  if (keep_pairs) {
    pairs = std::make_unique<CascadePairs>(grid, RowKernel(gap_semichords, stagger, 0.0), rule);
  }
  for (int r = 0; 2 * r <= blades; ++r) {
    const RowKernel kernel(gap_semichords, stagger, 2.0 * kPi * r / blades);
    const CascadePhase phase =
        keep_pairs ? CascadePhase(grid, kernel, rule, *pairs) : CascadePhase(grid, kernel, rule);
    visit(r, phase);
    if (r > 0 && 2 * r < blades) {
      visit(blades - r, phase.mirrored(grid, 2.0 * kPi * (blades - r) / blades,
                                       keep_pairs ? &pairs->far : nullptr));
    }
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
  Eigen::RowVector3cd far = (-kI / (kd + beta_)) * P_.row(0);
  for (int m = 1; m < P_.rows(); ++m) {
    const double bm = 2.0 * kPi * m;
    far += (-kI / (kd + (beta_ + bm))) * P_.row(m) + (kI / (kdb + (beta_ - bm))) * Q_.row(m);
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
