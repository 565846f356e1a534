#include "aero/subsonic_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "aero/cascade_pressure.hpp"
#include "aero/dense_solve.hpp"
#include "aero/exp_integral.hpp"
#include "aero/gauss_legendre.hpp"
#include "aero/isolated_upstream.hpp"
#include "aero/row_kernel.hpp"

namespace bladerow::detail {

namespace {

// Rows 0..M-1: the collocation nodes theta_i; row M: theta = 0 (x = -1, the leading edge).
// Per thread and grid size (a row's k range visits a few M; each matrix costs M^3 cosines).
const Eigen::MatrixXd& log_weight_matrix(int M) {
  thread_local std::map<int, Eigen::MatrixXd> cache;
  auto it = cache.find(M);
  if (it != cache.end()) return it->second;
  if (cache.size() >= 16) cache.clear();  // bounded memory (at most 16 grids kept)
  const CollocationGrid& grid = collocation_grid(M);
  Eigen::MatrixXd W(M + 1, M);
  for (int i = 0; i <= M; ++i) W.row(i) = log_weights(M, i < M ? grid.theta(i) : 0.0);
  return cache.emplace(M, std::move(W)).first->second;
}

// Right-hand sides (columns heave, pitch, gust): ( int_{-1}^{x} e^{-i mu x'} (w' + i k w) dx'
// + e^{i mu} w(-1) ) / B, with w = -ik (heave h/b = 1), -(1 + ikx) (pitch about mid-chord),
// -e^{-ikx} (unit gust; w' + ikw = 0).
Eigen::MatrixXcd right_hand_sides(const SubsonicFrame& f, const CollocationGrid& grid) {
  const int M = grid.M;
  const double k = f.k, mu = f.mu;
  const cdouble ik(0.0, k), emu = std::exp(cdouble(0.0, mu));
  const QuadratureRule& gl = gauss_legendre(32);
  Eigen::MatrixXcd rhs(M, 3);
  for (int i = 0; i < M; ++i) {
    const double x = grid.x(i), h = 0.5 * (x + 1.0);
    cdouble Wh(0.0), Wp(0.0);
    for (std::size_t q = 0; q < gl.nodes.size(); ++q) {
      const double xq = -1.0 + h * (gl.nodes[q] + 1.0);
      const cdouble e = h * gl.weights[q] * std::exp(cdouble(0.0, -mu * xq));
      Wh += e * (k * k);
      Wp += e * (-2.0 * ik + k * k * xq);
    }
    rhs(i, 0) = (Wh + emu * (-ik)) / f.B;
    rhs(i, 1) = (Wp + emu * (-1.0 + ik)) / f.B;
    rhs(i, 2) = emu * (-std::exp(ik)) / f.B;
  }
  return rhs;
}

// Blade 0's own part of the correction, independent of beta: per thread, the last (k, M, grid).
//   C_iso(i, j) = (pi/M) B [Sm(x_i - x_j) - Sm(T_j)] + B [W_ij A(x_i - x_j) - W_0j A(T_j)],
//   v_iso(j)    = (pi/M) e^{i khat x_j} [-Calli(T_j) + Giso(T_j)] + W_0j e^{i khat x_j} Atil(T_j),
// T_j = -1 - x_j, W the log weights (row M: theta = 0).
struct IsolatedMatrices {
  double k = -1.0, mach = -1.0;
  int M = 0;
  Eigen::MatrixXcd C;
  Eigen::VectorXcd v;
  Eigen::VectorXcd khat_phase;  // e^{i khat x_j}
};

const IsolatedMatrices& isolated_matrices(const SubsonicFrame& f, const IsolatedDifference& iso,
                                          const CollocationGrid& grid) {
  thread_local IsolatedMatrices m;
  if (m.k == f.k && m.mach == f.mach && m.M == grid.M) return m;
  const int M = grid.M;
  const double B = f.B, w = M_PI / M;
  const Eigen::MatrixXd& W = log_weight_matrix(M);
  Eigen::VectorXcd c0(M);
  m.v.resize(M);
  m.khat_phase.resize(M);
  for (int j = 0; j < M; ++j) {
    const double T = -1.0 - grid.x(j);
    c0(j) = w * B * iso.Sm(T) + B * W(M, j) * iso.A(T);
    const cdouble ph = std::exp(cdouble(0.0, f.khat * grid.x(j)));
    m.khat_phase(j) = ph;
    m.v(j) = w * ph * (iso.Giso(T) - iso.Calli(T)) + W(M, j) * ph * iso.Atil(T);
  }
  m.C.resize(M, M);
  // Sm and A are odd (integrals from 0 of even functions, interpolated on nodes symmetric about
  // 0): each pair (i, j), i > j, serves (j, i) with the signs flipped (equal to rounding).
  for (int j = 0; j < M; ++j) {
    for (int i = j; i < M; ++i) {
      const double d = grid.x(i) - grid.x(j);
      const cdouble sm = iso.Sm(d), a = iso.A(d);
      m.C(i, j) = w * B * sm + B * W(i, j) * a - c0(j);
      if (i != j) m.C(j, i) = -w * B * sm - B * W(j, i) * a - c0(i);
    }
  }
  m.k = f.k;
  m.mach = f.mach;
  m.M = M;
  return m;
}

// The beta-independent part of the other blades' kernel samples: the nodes of the layout,
// blade 0's own term B (a ln|t| + e) and e^{i khat t} there; per thread, the last frame.
struct KernelNodes {
  double k = -1.0, mach = -1.0, s = 0.0, stagger = 0.0;
  PanelLayout layout;
  std::vector<double> t;
  std::vector<cdouble> iso, phase;
};

const KernelNodes& kernel_nodes(const SubsonicFrame& f) {
  thread_local KernelNodes m;
  if (m.k == f.k && m.mach == f.mach && m.s == f.s && m.stagger == f.stagger) return m;
  m.layout = other_blades_layout(f);
  m.t = PanelSeries::nodes(m.layout.nodes, 2.0);
  const std::size_t n = m.t.size();
  m.iso.resize(n);
  m.phase.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    double a;
    cdouble e;
    isolated_split(f.kappa, std::abs(m.t[j]), a, e);
    m.iso[j] = f.B * (a * std::log(std::abs(m.t[j])) + e);
    m.phase[j] = std::exp(cdouble(0.0, f.khat * m.t[j]));
  }
  m.k = f.k;
  m.mach = f.mach;
  m.s = f.s;
  m.stagger = f.stagger;
  return m;
}

// A kept PanelBasis (subsonic_chebyshev.hpp) of a layout at the points of a grid.
struct GridBasis {
  int M = 0;
  std::vector<int> counts;
  PanelBasis basis;
};

// Per thread, the last (layout, grid): the pairs x_i - x_j (position i + M j) and the points
// T_j = -1 - x_j (position j) followed by -2 (position M).
const PanelBasis& pair_basis(const PanelLayout& layout, const CollocationGrid& grid) {
  thread_local GridBasis b;
  if (b.M == grid.M && b.counts == layout.nodes) return b.basis;
  const int M = grid.M;
  std::vector<double> t(static_cast<std::size_t>(M) * M);
  for (int j = 0; j < M; ++j) {
    for (int i = 0; i < M; ++i) t[i + static_cast<std::size_t>(M) * j] = grid.x(i) - grid.x(j);
  }
  b.basis = PanelBasis(layout.nodes, 2.0, t);
  b.M = M;
  b.counts = layout.nodes;
  return b.basis;
}

const PanelBasis& end_basis(const PanelLayout& layout, const CollocationGrid& grid) {
  thread_local GridBasis b;
  if (b.M == grid.M && b.counts == layout.nodes) return b.basis;
  std::vector<double> t(grid.M + 1);
  for (int j = 0; j < grid.M; ++j) t[j] = -1.0 - grid.x(j);
  t[grid.M] = -2.0;
  b.basis = PanelBasis(layout.nodes, 2.0, t);
  b.M = grid.M;
  b.counts = layout.nodes;
  return b.basis;
}

}  // namespace

// C(i, j) += w (rho(x_i - x_j) - rho0(j)) through pair_basis.
void add_pair_values(const PanelSeries& rho, const PanelLayout& layout, const CollocationGrid& grid,
                     const Eigen::VectorXcd& rho0, double w, Eigen::MatrixXcd& C) {
  thread_local std::vector<cdouble> v;
  pair_basis(layout, grid).values(rho, v);
  const int M = grid.M;
  for (int j = 0; j < M; ++j) {
    for (int i = 0; i < M; ++i) C(i, j) += w * (v[i + static_cast<std::size_t>(M) * j] - rho0(j));
  }
}

void end_values(const PanelSeries& rho, const PanelLayout& layout, const CollocationGrid& grid,
                std::vector<std::complex<double>>& out) {
  end_basis(layout, grid).values(rho, out);
}

namespace {

// The Helmholtz - Laplace correction (R + e^{i khat} 1 v^T) / B of the system matrix.
Eigen::MatrixXcd correction(const SubsonicFrame& f, const IsolatedDifference& iso,
                            double beta_transformed, const CollocationGrid& grid) {
  const int M = grid.M;
  const double B = f.B, w = M_PI / M, L = 2.0;
  const RowDifference row(f, beta_transformed);
  // The other blades' kernel r_oth = r_row - B (a ln|t| + e) on [-2, 2], its antiderivative,
  // and the antiderivative of e^{i khat t} r_oth, as piecewise series (other_blades_layout).
  const KernelNodes& kn = kernel_nodes(f);
  const int n = static_cast<int>(kn.t.size());
  std::vector<cdouble> vals(n), gvals(n);
  for (int j = 0; j < n; ++j) {
    vals[j] = row(kn.t[j]) - kn.iso[j];
    gvals[j] = kn.phase[j] * vals[j];
  }
  const PanelSeries rho_oth = PanelSeries(vals, kn.layout.nodes, L).integral();
  const PanelSeries G_oth = PanelSeries(gvals, kn.layout.nodes, L).integral();
  std::vector<cdouble> rho_end, G_end;  // at T_j = -1 - x_j, then at -2
  end_values(rho_oth, kn.layout, grid, rho_end);
  end_values(G_oth, kn.layout, grid, G_end);
  const cdouble psi2 = row.upstream_tail();
  const cdouble psi_const =
      psi2 - iso.Atil(-2.0) * std::log(2.0) + iso.Calli(-2.0) - iso.Giso(-2.0) - G_end[M];

  const IsolatedMatrices& im = isolated_matrices(f, iso, grid);
  Eigen::VectorXcd rho0(M), v(M);
  for (int j = 0; j < M; ++j) {
    rho0(j) = rho_end[j];
    v(j) = im.v(j) + w * im.khat_phase(j) * (psi_const + G_end[j]);
  }
  Eigen::MatrixXcd C = im.C;
  add_pair_values(rho_oth, kn.layout, grid, rho0, w, C);
  C.rowwise() += (std::exp(cdouble(0.0, f.khat)) * v).transpose();
  return C / B;
}

}  // namespace

// S'' = steady_row_operator(grid, kernel) with the kernel block from RowKernelPairs (the
// pairs depend on the transformed lattice and the grid only, i.e. on (geometry, M), not on k
// or beta: per thread, the last one), as Whitehead's fast path (cascade_phase.cpp) does.
Eigen::MatrixXcd steady_operator(const CollocationGrid& grid, const RowKernel& kernel) {
  thread_local double gap = -1.0, stagger = 0.0;
  thread_local int M = 0;
  thread_local std::unique_ptr<RowKernelPairs> pairs;
  if (!pairs || gap != kernel.gap() || stagger != kernel.stagger() || M != grid.M) {
    pairs = std::make_unique<RowKernelPairs>(kernel, grid.x.data(), grid.M, grid.x.data(), grid.M);
    gap = kernel.gap();
    stagger = kernel.stagger();
    M = grid.M;
  }
  const PhasePoints points(kernel, grid.x.data(), grid.M);
  Eigen::MatrixXcd K;
  pairs->evaluate(kernel, points, points, K);
  return grid.isolated_steady.cast<cdouble>() + (M_PI / grid.M) * K;
}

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

Eigen::VectorXd log_weights(int M, double theta_t) {
  const CollocationGrid& grid = collocation_grid(M);
  Eigen::VectorXd w(M);
  for (int j = 0; j < M; ++j) {
    double s = 0.0;
    for (int n = 1; n < M; ++n) s += std::cos(n * grid.theta(j)) * std::cos(n * theta_t) / n;
    w(j) = -(M_PI / M) * std::log(2.0) - (2.0 * M_PI / M) * s;
  }
  return w;
}

PanelLayout other_blades_layout(const SubsonicFrame& f) {
  // Panels of half-width h <= 0.8 Y, Y = B s cos(xi) the neighbours' distance from the chord
  // line; on panel p, 32 / ln(rho_p) + 2.5 (kappa + khat) h + 8 nodes, rho_p the smallest
  // Bernstein parameter of the singularities X_n +- i Y_n (blades n = +-1 .. +-8) for that
  // panel, so the truncation error of each panel's series is below ~e^{-32} ~ 1e-14 of the
  // kernel's size there.
  const double L = 2.0, X = f.s * std::sin(std::abs(f.stagger));
  const double Y = f.B * f.s * std::cos(f.stagger);
  int panels = static_cast<int>(std::ceil(L / (0.8 * Y)));
  panels = std::clamp(panels + (panels + 1) % 2, 1, 41);
  const double h = L / panels;
  PanelLayout out;
  for (int p = 0; p < panels; ++p) {
    const double centre = -L + h * (2 * p + 1);
    double rho = std::numeric_limits<double>::infinity();
    for (int m = 1; m <= 8; ++m) {
      rho = std::min(rho, bernstein_rho(m * X - centre, m * Y, h));
      rho = std::min(rho, bernstein_rho(-m * X - centre, m * Y, h));
    }
    const double n = 32.0 / std::log(rho) + 2.5 * (f.kappa + f.khat) * h + 8.0;
    int count = static_cast<int>(std::ceil(std::min(n, 512.0)));
    out.nodes.push_back(count + count % 2);
  }
  return out;
}

CanonicalForces subsonic_forces(const SubsonicFrame& f, const IsolatedDifference& iso,
                                double beta_transformed, int terms) {
  const CollocationGrid& grid = collocation_grid(terms);
  const int M = grid.M;
  const RowKernel kernel(f.s2, f.xi2, beta_transformed);
  Eigen::MatrixXcd A = steady_operator(grid, kernel);
  const Eigen::VectorXcd u = subsonic_upstream(grid, kernel, f.khat);
  const cdouble ik(0.0, f.khat);
  A.rowwise() -= ((ik * std::exp(ik)) * u).transpose();
  if (f.kappa > 0.0) A += correction(f, iso, beta_transformed, grid);
  // The right-hand sides depend on (k, M, grid) only: the last ones per thread.
  thread_local double rhs_k = -1.0, rhs_mach = -1.0;
  thread_local Eigen::MatrixXcd rhs;
  if (rhs_k != f.k || rhs_mach != f.mach || rhs.rows() != M) {
    rhs = right_hand_sides(f, grid);
    rhs_k = f.k;
    rhs_mach = f.mach;
  }
  // Gaussian elimination with |Re| + |Im| pivoting (dense_solve.hpp: Eigen's partialPivLu
  // takes one hypot per pivot candidate, as much as the elimination at M ~ 30).
  const Eigen::MatrixXcd q = solve_dense(A, rhs);
  if (!q.allFinite()) throw std::runtime_error("subsonic cascade: singular collocation system");
  CanonicalForces forces;
  const double w = M_PI / M;
  Eigen::VectorXcd emu(M);
  for (int j = 0; j < M; ++j) emu(j) = std::exp(cdouble(0.0, f.mu * grid.x(j)));
  for (int c = 0; c < 3; ++c) {
    for (int j = 0; j < M; ++j) {
      const cdouble p = emu(j) * q(j, c);
      forces.F(c) += w * p;
      forces.X(c) += w * p * grid.x(j);
    }
  }
  return forces;
}

}  // namespace bladerow::detail
