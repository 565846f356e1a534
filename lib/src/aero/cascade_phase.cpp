#include "aero/cascade_phase.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aero/cascade_pressure.hpp"
#include "aero/dense_solve.hpp"
#include "aero/exp_integral.hpp"
#include "aero/isolated_upstream.hpp"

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
  const double w = kPi / M;
  Eigen::MatrixXcd E(M, 3);
  for (int j = 0; j < M; ++j) {
    const double x = grid.x(j);
    E(j, 0) = 1.0;
    E(j, 1) = x;
    E(j, 2) = x * x;
  }
  z_ = solve_dense(steady_row_operator(grid, kernel), E);
  F_ = w * z_.colwise().sum().transpose();
  Xm_ = w * (z_.transpose() * grid.x.cast<cdouble>());

  // V = K_reg z on the near nodes, in blocks of rows: the kernel block of all nodes x M modes
  // at once would be 16 n M bytes (hundreds of MB for the longest admissible near regions,
  // admissible_domain.hpp), the blocks keep it to 16 kNearBlock M.
  V_.resize(rule.size(), 3);
  Eigen::MatrixXcd Kn;
  for (int i0 = 0; i0 < rule.size(); i0 += kNearBlock) {
    const int rows = std::min(kNearBlock, rule.size() - i0);
    kernel.regular_block(rule.x.data() + i0, rows, grid.x.data(), M, Kn);
    V_.middleRows(i0, rows).noalias() = Kn * z_;
  }

  // Far moments: e^{lambda_m D} = e^{lambda_0 D} (e^{2 pi i D/d})^m, D = X - x_q < 0,
  // lambda_m = i (beta + 2 pi m)/d, mu_m = i (beta - 2 pi m)/conj(d) (row_kernel.cpp).
  const cdouble dbar = std::conj(d_);
  const cdouble step_l = 2.0 * kPi * kI / d_, step_m = -2.0 * kPi * kI / dbar;
  const cdouble lam0 = kI * beta_ / d_, mu0 = kI * beta_ / dbar;
  const double decay = std::abs(std::exp(step_l * (X_ - grid.x(0))));  // slowest source
  int m_max = kFarMaxTerms;
  if (decay < 1.0) {
    m_max = static_cast<int>(
        std::min<double>(kFarMaxTerms, std::ceil(std::log(kFarBound) / std::log(decay))));
  }
  m_max = std::max(m_max, 1) + 1;
  P_ = Eigen::MatrixXcd::Zero(m_max + 1, 3);
  Q_ = Eigen::MatrixXcd::Zero(m_max + 1, 3);
  for (int q = 0; q < M; ++q) {
    const double D = X_ - grid.x(q);
    const cdouble rl = std::exp(step_l * D), rm = std::exp(step_m * D);
    cdouble el = std::exp(lam0 * D), em = std::exp(mu0 * D) * rm;
    const Eigen::RowVector3cd zq = z_.row(q);
    P_.row(0) += el * zq;
    for (int m = 1; m <= m_max; ++m) {
      el *= rl;
      P_.row(m) += el * zq;
      Q_.row(m) += em * zq;
      em *= rm;
    }
  }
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
