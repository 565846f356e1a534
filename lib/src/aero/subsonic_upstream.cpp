// subsonic_upstream (subsonic_system.hpp): upstream_functional (cascade_pressure.cpp) of the
// transformed lattice with its beta-independent parts kept per thread.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "aero/cascade_pressure.hpp"
#include "aero/exp_integral.hpp"
#include "aero/gauss_legendre.hpp"
#include "aero/isolated_upstream.hpp"
#include "aero/row_kernel.hpp"
#include "aero/subsonic_system.hpp"

namespace bladerow::detail {

namespace {

// What upstream_functional (cascade_pressure.cpp) computes that does not depend on beta, for
// one (khat, lattice, grid): the isolated weights minus the isolated tail, the near rule
// (composite 16-point Gauss-Legendre on [X, -1]) with its weights e^{i khat x} w, the near
// kernel pairs, and per source the far series' steps e^{2 pi i D/d}, e^{-2 pi i D/conj d}.
struct UpstreamTerms {
  double khat = -1.0, gap = -1.0, stagger = 0.0;
  int M = 0;
  double X = 0.0;
  std::vector<double> xs;
  Eigen::VectorXcd ws, point;
  std::vector<cdouble> rl, rm;
  std::vector<double> decay;  // |rl|
  std::unique_ptr<RowKernelPairs> pairs;
};

const UpstreamTerms& upstream_terms(const CollocationGrid& grid, const RowKernel& kernel,
                                    double k) {
  thread_local UpstreamTerms u;
  if (u.pairs && u.khat == k && u.gap == kernel.gap() && u.stagger == kernel.stagger() &&
      u.M == grid.M) {
    return u;
  }
  const int M = grid.M;
  const std::vector<cdouble> Ug = isolated_upstream_functional(k, M);
  Eigen::VectorXcd ug(M);
  for (int l = 0; l < M; ++l) ug(l) = Ug[l];
  u.point = grid.transposed_lu.solve(ug);
  // The near region as upstream_functional chooses it.
  const double s = kernel.gap(), c = std::cos(kernel.stagger());
  const double L = std::min(s / c, std::max(4.0, 3.0 * std::sqrt(s / (k * c))));
  u.X = -1.0 - L;
  const double panel = std::min({s * c, 6.0 / k, 2.0});
  const int panels = static_cast<int>(std::ceil(L / panel));
  const double h = L / panels;
  const QuadratureRule& gl = gauss_legendre(16);
  u.xs.resize(panels * 16);
  u.ws.resize(panels * 16);
  for (int p = 0; p < panels; ++p) {
    for (int i = 0; i < 16; ++i) {
      const double x = u.X + h * (p + 0.5 * (gl.nodes[i] + 1.0));
      u.xs[16 * p + i] = x;
      u.ws(16 * p + i) = 0.5 * h * gl.weights[i] * std::exp(cdouble(0.0, k * x));
    }
  }
  u.pairs = std::make_unique<RowKernelPairs>(kernel, u.xs.data(), static_cast<int>(u.xs.size()),
                                             grid.x.data(), M);
  const cdouble d = kernel.offset(), step_l = 2.0 * M_PI * cdouble(0.0, 1.0) / d;
  const cdouble step_m = -2.0 * M_PI * cdouble(0.0, 1.0) / std::conj(d);
  u.rl.resize(M);
  u.rm.resize(M);
  u.decay.resize(M);
  const double w = M_PI / M;
  for (int q = 0; q < M; ++q) {
    const double D = u.X - grid.x(q);
    u.rl[q] = std::exp(step_l * D);
    u.rm[q] = std::exp(step_m * D);
    u.decay[q] = std::abs(u.rl[q]);
    const double xq = grid.x(q);
    u.point(q) -=
        w * std::exp(cdouble(0.0, k * xq)) * exp_integral_e1_imag(k * (xq - u.X)) / (2.0 * M_PI);
  }
  u.khat = k;
  u.gap = kernel.gap();
  u.stagger = kernel.stagger();
  u.M = M;
  return u;
}

// 1/z by conj(z)/|z|^2 (z finite and nonzero: the far series' denominators).
cdouble reciprocal(cdouble z) {
  return std::conj(z) / std::norm(z);
}

}  // namespace

Eigen::VectorXcd subsonic_upstream(const CollocationGrid& grid, const RowKernel& kernel, double k) {
  const UpstreamTerms& u = upstream_terms(grid, kernel, k);
  const int M = grid.M;
  const int n = static_cast<int>(u.xs.size());
  Eigen::MatrixXcd Kn;
  u.pairs->evaluate(kernel, PhasePoints(kernel, u.xs.data(), n),
                    PhasePoints(kernel, grid.x.data(), M), Kn);
  Eigen::VectorXcd out = Kn.transpose() * u.ws;
  // The far series of RowKernel::far_upstream_block, the denominators (ik + lambda_m) d =
  // i (k d + beta + 2 pi m) and (ik + mu_m) conj d = i (k conj d + beta - 2 pi m) per m for
  // all sources (their reciprocals kept as m grows).
  const cdouble I(0.0, 1.0), ik(0.0, k), d = kernel.offset(), dbar = std::conj(d);
  const double beta = kernel.beta();
  const cdouble lam0 = I * beta / d, mu0 = I * beta / dbar;
  std::vector<cdouble> inv_l{reciprocal((ik + lam0) * d)}, inv_m{cdouble(0.0)};
  auto extend = [&](int m) {
    while (static_cast<int>(inv_l.size()) <= m) {
      const double mm = static_cast<double>(inv_l.size());
      inv_l.push_back(reciprocal(I * (k * d + beta + 2.0 * M_PI * mm)));
      inv_m.push_back(reciprocal(I * (k * dbar + beta - 2.0 * M_PI * mm)));
    }
  };
  const cdouble far_factor = 0.5 * I * std::exp(ik * u.X);
  for (int q = 0; q < M; ++q) {
    const double D = u.X - grid.x(q);
    const cdouble rl = u.rl[q], rm = u.rm[q];
    cdouble el = std::exp(lam0 * D), em = std::exp(mu0 * D) * rm;
    cdouble series = el * inv_l[0];
    double bound = 1.0;
    for (int m = 1; m < 100000; ++m) {
      extend(m);
      el *= rl;
      const cdouble t = el * inv_l[m] - em * inv_m[m];
      series += t;
      em *= rm;
      bound *= u.decay[q];
      if (bound < 1e-18 || std::norm(t) < 1e-34 * std::norm(series)) break;
    }
    out(q) += far_factor * series;
  }
  return u.point + (M_PI / M) * out;
}

}  // namespace bladerow::detail
