#include "aero/row_kernel.hpp"

#include <cmath>

#include "aero/exp_integral.hpp"

namespace bladerow::detail {

namespace {
constexpr double kPi = M_PI;
const cdouble kI(0.0, 1.0);
// |z| below which f(z) - 1/z is summed from its Taylor series (radius of convergence 1).
constexpr double kTaylorRadius = 0.1;
// Terms of the series used there: 0.1^20 = 1e-20.
constexpr int kTaylorUsed = 20;
// 1/z without the inf/nan bookkeeping of std::complex division (z is never 0 or huge here).
inline cdouble reciprocal(cdouble z) {
  const double n = z.real() * z.real() + z.imag() * z.imag();
  return {z.real() / n, -z.imag() / n};
}
}  // namespace

namespace {

// Coefficients of z^n in B(2 pi i z), B(t) = t/(e^t - 1) = sum_n B_n t^n / n! (Bernoulli
// numbers): B_n (2 pi i)^n / n!. For n = 2m >= 2 Euler's formula
// B_2m = (-1)^{m+1} 2 (2m)! zeta(2m) / (2 pi)^{2m} makes it exactly -2 zeta(2m) (the i^{2m}
// cancels the sign); for n = 1 it is -pi i, for odd n >= 3 zero. (The textbook recurrence for
// B_n is numerically unstable; this is not.)
std::array<cdouble, 35> make_bernoulli_series() {
  std::array<cdouble, 35> bt{};
  bt[0] = 1.0;
  bt[1] = cdouble(0.0, -kPi);
  for (int n = 2; n < 35; n += 2) {
    // zeta(n): pi^2/6 for n = 2, else the sum to J plus its Euler-Maclaurin tail
    // J^{1-n}/(n-1) - J^{-n}/2 (error ~ n J^{-n-1}/12, below 1e-22 for n >= 4).
    double zeta = kPi * kPi / 6.0;
    if (n > 2) {
      constexpr int J = 2000;
      zeta = std::pow(static_cast<double>(J), 1 - n) / (n - 1) -
             0.5 * std::pow(static_cast<double>(J), -n);
      for (int j = J; j >= 1; --j) zeta += std::pow(static_cast<double>(j), -n);
    }
    bt[n] = -2.0 * zeta;
  }
  return bt;
}

}  // namespace

const std::array<cdouble, RowKernel::kTaylorTerms + 1>& RowKernel::bernoulli_series() {
  static const std::array<cdouble, kTaylorTerms + 1> series = make_bernoulli_series();
  return series;
}

RowKernel::RowKernel(double gap_semichords, double stagger, double beta)
    : gap_(gap_semichords), stagger_(stagger) {
  beta_ = std::fmod(beta, 2.0 * kPi);
  if (beta_ < 0.0) beta_ += 2.0 * kPi;
  if (beta_ >= 2.0 * kPi) beta_ = 0.0;
  d_ = gap_ * cdouble(std::sin(stagger_), std::cos(stagger_));
  dbar_ = std::conj(d_);
  // The exponential series of f converges like e^{-2 pi m |Delta| cos(xi)/s}: one gap's worth of
  // normal distance makes each term e^{-2 pi} smaller than the last.
  far_distance_ = gap_ / std::cos(stagger_);

  // Taylor coefficients of f(z) - 1/z = (e^{i beta z} B(2 pi i z) - 1)/z: the convolution of
  // e^{i beta z}'s coefficients with bernoulli_series() (beta-independent, computed once).
  constexpr int n_terms = kTaylorTerms + 1;
  const std::array<cdouble, kTaylorTerms + 1>& bt = bernoulli_series();
  std::array<cdouble, n_terms> ex{};  // coefficients of e^{i beta z}
  cdouble pb = 1.0;
  double fact = 1.0;
  for (int n = 0; n < n_terms; ++n) {
    if (n > 0) fact *= n;
    ex[n] = pb / fact;
    pb *= cdouble(0.0, beta_);
  }
  for (int n = 1; n < n_terms; ++n) {
    cdouble c = 0.0;
    for (int j = 0; j <= n; ++j) c += ex[j] * bt[n - j];
    taylor_[n - 1] = c;
  }
}

cdouble RowKernel::f(cdouble z) const {
  // For Im z > 0: f = -2 pi i e^{i beta z}/(1 - e^{2 pi i z});
  // for Im z < 0: f = 2 pi i e^{i (beta - 2 pi) z}/(1 - e^{-2 pi i z}). Both forms only ever
  // exponentiate decaying quantities.
  if (z.imag() >= 0.0) {
    return -2.0 * kPi * kI * std::exp(kI * beta_ * z) / (1.0 - std::exp(2.0 * kPi * kI * z));
  }
  return 2.0 * kPi * kI * std::exp(kI * (beta_ - 2.0 * kPi) * z) /
         (1.0 - std::exp(-2.0 * kPi * kI * z));
}

cdouble RowKernel::taylor(cdouble z) const {
  cdouble s = 0.0;
  for (int n = kTaylorUsed - 1; n >= 0; --n) s = s * z + taylor_[n];
  return s;
}

cdouble RowKernel::f_minus_pole(cdouble z) const {
  if (std::abs(z) < kTaylorRadius) return taylor(z);
  return f(z) - 1.0 / z;
}

void RowKernel::regular_block(const double* targets, int n_targets, const double* sources,
                              int n_sources, Eigen::MatrixXcd& out) const {
  // f(z) = -2 pi i e^{i beta z} / (1 - e^{2 pi i z}), z = (x_t - x_s)/d, written with
  // A(x) = e^{i beta x/d}, B(x) = e^{2 pi i x/d} as  f = -2 pi i (A_t/A_s) B_s / (B_s - B_t).
  // One expression serves both signs of Im z: the per-point factors stay O(e^{2 pi |x|/s}).
  out.resize(n_targets, n_sources);
  const cdouble inv_d = 1.0 / d_, inv_dbar = 1.0 / dbar_;
  auto factors = [&](const double* x, int n, cdouble inv, Eigen::ArrayXcd& A, Eigen::ArrayXcd& B) {
    A.resize(n);
    B.resize(n);
    for (int i = 0; i < n; ++i) {
      A(i) = std::exp(kI * beta_ * x[i] * inv);
      B(i) = std::exp(2.0 * kPi * kI * x[i] * inv);
    }
  };
  Eigen::ArrayXcd At, Bt, As, Bs, Ct, Dt, Cs, Ds;  // A, B for d; C, D for conj(d)
  factors(targets, n_targets, inv_d, At, Bt);
  factors(sources, n_sources, inv_d, As, Bs);
  factors(targets, n_targets, inv_dbar, Ct, Dt);
  factors(sources, n_sources, inv_dbar, Cs, Ds);
  const Eigen::ArrayXcd Bs_over_As = Bs / As, Ds_over_Cs = Ds / Cs;
  const cdouble c1 = -2.0 * kPi * kI * inv_d * (-1.0 / (4.0 * kPi));
  const cdouble c2 = -2.0 * kPi * kI * inv_dbar * (-1.0 / (4.0 * kPi));
  const double near = kTaylorRadius * gap_;
  for (int j = 0; j < n_sources; ++j) {
    for (int i = 0; i < n_targets; ++i) {
      const double delta = targets[i] - sources[j];
      if (std::abs(delta) < near) {
        out(i, j) =
            -(taylor(delta * inv_d) * inv_d + taylor(delta * inv_dbar) * inv_dbar) / (4.0 * kPi);
      } else {
        out(i, j) = c1 * At(i) * Bs_over_As(j) * reciprocal(Bs(j) - Bt(i)) +
                    c2 * Ct(i) * Ds_over_Cs(j) * reciprocal(Ds(j) - Dt(i)) +
                    1.0 / (2.0 * kPi * delta);
      }
    }
  }
}

cdouble RowKernel::full(double delta) const {
  return -(f(delta / d_) / d_ + f(delta / dbar_) / dbar_) / (4.0 * kPi);
}

cdouble RowKernel::regular(double delta) const {
  // 1/(z d) = 1/Delta for both terms, so K + 1/(2 pi Delta) = -(1/4pi)[g(Delta/d)/d + g(.)/dbar].
  return -(f_minus_pole(delta / d_) / d_ + f_minus_pole(delta / dbar_) / dbar_) / (4.0 * kPi);
}

cdouble RowKernel::far_upstream_integral(double X, double x_source, double k) const {
  // For Delta < 0 (cos xi > 0):
  //   K(Delta) = (i/2) [ sum_{m>=0} e^{lambda_m Delta}/d - sum_{m>=1} e^{mu_m Delta}/conj d ],
  //   lambda_m = i (beta + 2 pi m)/d,  mu_m = i (beta - 2 pi m)/conj d,  Re lambda, Re mu >= 0,
  // and int_{-inf}^{X} e^{ikx} e^{lambda (x - x')} dx = e^{ikX + lambda (X - x')}/(ik + lambda).
  const double D = X - x_source;  // < 0
  const cdouble ik(0.0, k);
  const cdouble eikx = std::exp(ik * X);
  cdouble series = 0.0;
  for (int m = 0; m < 100000; ++m) {
    const cdouble lam = kI * (beta_ + 2.0 * kPi * m) / d_;
    const cdouble t1 = std::exp(lam * D) / ((ik + lam) * d_);
    cdouble t2 = 0.0;
    if (m >= 1) {
      const cdouble mu = kI * (beta_ - 2.0 * kPi * m) / dbar_;
      t2 = std::exp(mu * D) / ((ik + mu) * dbar_);
    }
    series += t1 - t2;
    if (m >= 1 && (std::abs(t1) + std::abs(t2) < 1e-17 * std::abs(series) ||
                   std::exp(lam.real() * D) < 1e-18))
      break;
  }
  series *= 0.5 * kI * eikx;
  const cdouble tail =
      std::exp(ik * x_source) * exp_integral_e1_imag(k * (x_source - X)) / (2.0 * kPi);
  return series - tail;
}

}  // namespace bladerow::detail

namespace bladerow::detail {

void RowKernel::far_upstream_block(double X, const double* sources, int n_sources, double k,
                                   Eigen::VectorXcd& out) const {
  // As far_upstream_integral, with lambda_m = lambda_0 + m (2 pi i/d), mu_m = mu_0 - m (2 pi i/
  // conj d): e^{lambda_m (X - x')} = e^{lambda_0 (X - x')} (e^{2 pi i (X - x')/d})^m.
  out.resize(n_sources);
  const cdouble ik(0.0, k);
  const cdouble step_l = 2.0 * kPi * kI / d_, step_m = -2.0 * kPi * kI / dbar_;
  const cdouble lam0 = kI * beta_ / d_, mu0 = kI * beta_ / dbar_;
  const cdouble eikx = std::exp(ik * X);
  for (int q = 0; q < n_sources; ++q) {
    const double D = X - sources[q];
    const cdouble rl = std::exp(step_l * D), rm = std::exp(step_m * D);
    const double decay = std::abs(rl);  // |e^{2 pi i D/d}| = e^{-2 pi |D| cos(xi)/s}
    cdouble el = std::exp(lam0 * D), em = std::exp(mu0 * D) * rm;
    cdouble series = el / ((ik + lam0) * d_);
    double bound = 1.0;
    for (int m = 1; m < 100000; ++m) {
      el *= rl;
      const cdouble lam = lam0 + static_cast<double>(m) * step_l;
      const cdouble mu = mu0 + static_cast<double>(m) * step_m;
      const cdouble t = el / ((ik + lam) * d_) - em / ((ik + mu) * dbar_);
      series += t;
      em *= rm;
      bound *= decay;
      if (bound < 1e-18 || std::abs(t) < 1e-17 * std::abs(series)) break;
    }
    const cdouble tail =
        std::exp(ik * sources[q]) * exp_integral_e1_imag(k * (sources[q] - X)) / (2.0 * kPi);
    out(q) = 0.5 * kI * eikx * series - tail;
  }
}

}  // namespace bladerow::detail
