#include "vlm_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vlm {
namespace {
constexpr double kPi = 3.14159265358979323846;
const cplx kI{0.0, 1.0};
}  // namespace

void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;  // P_0, P_1
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2.0 * j - 1.0) * x * p1 - (j - 1.0) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1.0;
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) {
        // one more pass for the derivative at the converged node
        double q0 = 1.0, q1 = x;
        for (int j = 2; j <= n; ++j) {
          const double q2 = ((2.0 * j - 1.0) * x * q1 - (j - 1.0) * q0) / j;
          q0 = q1;
          q1 = q2;
        }
        dp = n * (x * q1 - q0) / (x * x - 1.0);
        break;
      }
    }
    nodes[i] = -x;
    nodes[n - 1 - i] = x;
    weights[i] = weights[n - 1 - i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
}

CascadeKernel::CascadeKernel(double gap_chord, double stagger, double beta, Blades blades)
    : s_(2.0 * gap_chord),
      cos_xi_(std::cos(stagger)),
      beta_(reduce_phase(beta)),
      d_(2.0 * gap_chord * cplx{std::sin(stagger), std::cos(stagger)}),
      isolated_(blades == Blades::isolated) {
  if (!(gap_chord > 0.0) || !(std::abs(stagger) < 0.5 * kPi))
    throw std::invalid_argument("vlm::CascadeKernel: bad geometry");
}

cplx CascadeKernel::regular(double delta) const {
  if (isolated_) return 0.0;
  const cplx dc = std::conj(d_);
  return -(row_sum_regular(delta / d_, beta_) / d_ + row_sum_regular(delta / dc, beta_) / dc) /
         (4.0 * kPi);
}

cplx CascadeKernel::operator()(double delta) const {
  return -1.0 / (2.0 * kPi * delta) + regular(delta);
}

WakeIntegral::WakeIntegral(const CascadeKernel& kernel, double k, double x0)
    : kernel_(kernel), k_(k), x0_(x0) {
  if (!(k > 0.0)) throw std::invalid_argument("vlm::WakeIntegral: k must be > 0");
  if (kernel.isolated()) return;
  // Cut X = x0 + L. For x' >= X the series terms fall like e^{-2 pi m (X - x) cos xi / s~}
  // <= e^{-2 pi m L / decay}: L = decay within [1, 5] (longer costs more quadrature than it
  // saves series terms) and enough terms for e^{-42}.
  const double decay = kernel.pitch() / kernel.cos_stagger();  // s~ / cos xi
  const double len = std::clamp(decay, 1.0, 5.0);
  cut_ = x0 + len;
  terms_ = 2 + static_cast<int>(std::ceil(42.0 / (2.0 * kPi * len / decay)));
  // Quadrature of K_row (analytic; blade 0's own 1/Delta is in the E1 terms) on [x0, X]:
  // K_row has poles at distance s~ cos xi from the real axis, and e^{-ik x'} oscillates; panels
  // of at most half that distance and 1.5/k, 16 Gauss-Legendre points each (error < 1e-16).
  const double panel = std::min({0.5 * kernel.pitch() * kernel.cos_stagger(), 1.5 / k, 2.0});
  const int panels = static_cast<int>(std::ceil(len / panel));
  std::vector<double> gx, gw;
  gauss_legendre(16, gx, gw);
  const double hl = 0.5 * len / panels;
  for (int p = 0; p < panels; ++p) {
    const double mid = x0 + (2 * p + 1) * hl;
    for (std::size_t j = 0; j < gx.size(); ++j) {
      const double xp = mid + hl * gx[j];
      nodes_.push_back(xp);
      weights_.push_back(hl * gw[j] * std::exp(-kI * k * (xp - 1.0)));
    }
  }
}

cplx WakeIntegral::operator()(double x) const {
  const double k = k_;
  cplx w = std::exp(kI * k * (1.0 - x)) * exp_integral_e1(kI * k * (x0_ - x)) / (2.0 * kPi);
  if (kernel_.isolated()) return w;
  const double cut = cut_;
  w -= std::exp(kI * k * (1.0 - x)) * exp_integral_e1(kI * k * (cut - x)) / (2.0 * kPi);
  for (std::size_t j = 0; j < nodes_.size(); ++j) w += kernel_.regular(x - nodes_[j]) * weights_[j];
  const cplx d = kernel_.d();
  const cplx dc = std::conj(d);
  const double beta = kernel_.beta();
  // The series of vlm_kernel.hpp; its terms are geometric in m:
  //   e^{i q_m (x-X)/d}      = e^{i beta (x-X)/d} r^m,       r  = e^{2 pi i (x-X)/d},
  //   e^{i p_m (x-X)/conj d} = e^{i beta (x-X)/conj d} rc^m, rc = e^{-2 pi i (x-X)/conj d},
  // |r| = |rc| = e^{-2 pi (X-x) cos xi / s~} < 1.
  const cplx r = std::exp(2.0 * kPi * kI * (x - cut) / d);
  const cplx rc = std::exp(-2.0 * kPi * kI * (x - cut) / dc);
  cplx eq = std::exp(kI * beta * (x - cut) / d);        // m = 0
  cplx ep = std::exp(kI * beta * (x - cut) / dc) * rc;  // m = 1
  cplx series = eq / (kI * beta + kI * k * d);
  for (int m = 1; m <= terms_; ++m) {
    eq *= r;
    const double q = beta + 2.0 * kPi * m;
    const double p = beta - 2.0 * kPi * m;
    series += eq / (kI * q + kI * k * d) - ep / (kI * p + kI * k * dc);
    ep *= rc;
  }
  w += 0.5 * kI * std::exp(-kI * k * (cut - 1.0)) * series;
  return w;
}

}  // namespace vlm
