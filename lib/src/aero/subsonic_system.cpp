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
#include "aero/simd_clones.hpp"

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

// One ChebSeries on [-L, L] at fixed points (u = t / L, padded to kChebBlock) by chebyshev_sums.
struct ChebPoints {
  std::vector<double> u;
  std::size_t count = 0;
  void values(const ChebSeries& c, std::vector<cdouble>& out) const {
    thread_local std::vector<double> cr, ci, sr, si;
    const std::vector<cdouble>& co = c.coefficients();
    const int n = c.size();
    cr.resize(n);
    ci.resize(n);
    for (int k = 0; k < n; ++k) cr[k] = co[k].real(), ci[k] = co[k].imag();
    sr.resize(u.size());
    si.resize(u.size());
    chebyshev_sums(u.data(), static_cast<int>(u.size()), cr.data(), ci.data(), n, sr.data(),
                   si.data());
    out.resize(count);
    for (std::size_t q = 0; q < count; ++q) out[q] = cdouble(sr[q], si[q]);
  }
};

// Per thread and grid: x_i - x_j for i >= j (j outer) over L = 2.
const ChebPoints& lower_pairs(const CollocationGrid& grid) {
  thread_local int M = 0;
  thread_local ChebPoints p;
  if (M == grid.M) return p;
  p.u.clear();
  for (int j = 0; j < grid.M; ++j) {
    for (int i = j; i < grid.M; ++i) p.u.push_back((grid.x(i) - grid.x(j)) / 2.0);
  }
  p.count = p.u.size();
  while (p.u.size() % kChebBlock != 0) p.u.push_back(0.0);
  M = grid.M;
  return p;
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
  // 0): each pair (i, j), i > j, serves (j, i) with the signs flipped (equal to rounding). Both
  // series at the pairs i >= j in one pass each (chebyshev_sums).
  const ChebPoints& pts = lower_pairs(grid);
  thread_local std::vector<cdouble> sm, a;
  pts.values(iso.Sm, sm);
  pts.values(iso.A, a);
  std::size_t at = 0;
  for (int j = 0; j < M; ++j) {
    for (int i = j; i < M; ++i, ++at) {
      m.C(i, j) = w * B * sm[at] + B * W(i, j) * a[at] - c0(j);
      if (i != j) m.C(j, i) = -w * B * sm[at] - B * W(j, i) * a[at] - c0(i);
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

// The kept points of a layout on a grid, per thread for the last (layout, grid):
//   pairs: x_i - x_j for i + j <= M - 1 (j outer); the pair (M-1-j, M-1-i) has the same
//          difference to rounding (x_{M-1-i} = -x_i), so these M (M + 1) / 2 values fill C;
//   ends:  T_j = -1 - x_j (position j), then -2 (position M).
struct GridPoints {
  int M = 0;
  std::vector<int> counts;
  PanelPoints pairs, ends;
};

const GridPoints& grid_points(const PanelLayout& layout, const CollocationGrid& grid) {
  thread_local GridPoints g;
  if (g.M == grid.M && g.counts == layout.nodes) return g;
  const int M = grid.M;
  std::vector<double> t;
  for (int j = 0; j < M; ++j) {
    for (int i = 0; i + j <= M - 1; ++i) t.push_back(grid.x(i) - grid.x(j));
  }
  g.pairs = PanelPoints(layout.nodes, 2.0, t);
  t.assign(M + 1, -2.0);
  for (int j = 0; j < M; ++j) t[j] = -1.0 - grid.x(j);
  g.ends = PanelPoints(layout.nodes, 2.0, t);
  g.M = M;
  g.counts = layout.nodes;
  return g;
}

// P(i + M j) = rho(x_i - x_j) from the kept pairs.
void pair_values(const PanelIntegral& rho, const PanelLayout& layout, const CollocationGrid& grid,
                 std::vector<cdouble>& P) {
  const GridPoints& g = grid_points(layout, grid);
  thread_local std::vector<cdouble> half;
  half.resize(g.pairs.size());
  g.pairs.values(rho, half.data());
  const int M = grid.M;
  P.resize(static_cast<std::size_t>(M) * M);
  std::size_t at = 0;
  for (int j = 0; j < M; ++j) {
    for (int i = 0; i + j <= M - 1; ++i, ++at) {
      P[i + static_cast<std::size_t>(M) * j] = half[at];
      P[(M - 1 - j) + static_cast<std::size_t>(M) * (M - 1 - i)] = half[at];
    }
  }
}

}  // namespace

void add_pair_values(const PanelIntegral& rho, const PanelLayout& layout,
                     const CollocationGrid& grid, const Eigen::VectorXcd& rho0, double w,
                     Eigen::MatrixXcd& C) {
  std::vector<cdouble> P;
  pair_values(rho, layout, grid, P);
  const int M = grid.M;
  for (int j = 0; j < M; ++j) {
    for (int i = 0; i < M; ++i) C(i, j) += w * (P[i + static_cast<std::size_t>(M) * j] - rho0(j));
  }
}

void end_values(const PanelIntegral& rho, const PanelLayout& layout, const CollocationGrid& grid,
                std::vector<std::complex<double>>& out) {
  const GridPoints& g = grid_points(layout, grid);
  out.resize(g.ends.size());
  g.ends.values(rho, out.data());
}

namespace {

// The Helmholtz - Laplace correction (R + e^{i khat} 1 v^T) / B of the system matrix, as
// C(i, j) = im.C(i, j) + w (P(i + M j) - rho0(j)) (P the other blades' pair values) plus
// ev(j) = e^{i khat} v(j), all over B (`assemble` adds it).
struct Correction {
  std::vector<cdouble> P;
  Eigen::VectorXcd rho0, ev;
  const Eigen::MatrixXcd* iso = nullptr;
};

void correction(const SubsonicFrame& f, const IsolatedDifference& iso, double beta_transformed,
                const CollocationGrid& grid, Correction& out) {
  const int M = grid.M;
  const double w = M_PI / M, L = 2.0;
  const RowDifference row(f, beta_transformed);
  // The other blades' kernel r_oth = r_row - B (a ln|t| + e) on [-2, 2], its antiderivative,
  // and the antiderivative of e^{i khat t} r_oth, as piecewise series (other_blades_layout).
  const KernelNodes& kn = kernel_nodes(f);
  const int n = static_cast<int>(kn.t.size());
  thread_local std::vector<cdouble> vals, gvals;
  vals.resize(n);
  gvals.resize(n);
  for (int j = 0; j < n; ++j) {
    vals[j] = row(kn.t[j]) - kn.iso[j];
    gvals[j] = kn.phase[j] * vals[j];
  }
  thread_local PanelIntegral rho_oth, G_oth;
  rho_oth.assign(vals.data(), kn.layout.nodes, L);
  G_oth.assign(gvals.data(), kn.layout.nodes, L);
  thread_local std::vector<cdouble> rho_end, G_end;  // at T_j = -1 - x_j, then at -2
  end_values(rho_oth, kn.layout, grid, rho_end);
  end_values(G_oth, kn.layout, grid, G_end);
  const cdouble psi2 = row.upstream_tail();
  const cdouble psi_const =
      psi2 - iso.Atil(-2.0) * std::log(2.0) + iso.Calli(-2.0) - iso.Giso(-2.0) - G_end[M];

  const IsolatedMatrices& im = isolated_matrices(f, iso, grid);
  const cdouble e = std::exp(cdouble(0.0, f.khat));
  out.rho0.resize(M);
  out.ev.resize(M);
  for (int j = 0; j < M; ++j) {
    out.rho0(j) = rho_end[j];
    out.ev(j) = e * (im.v(j) + w * im.khat_phase(j) * (psi_const + G_end[j]));
  }
  pair_values(rho_oth, kn.layout, grid, out.P);
  out.iso = &im.C;
}

}  // namespace

namespace {

// The kernel block K of S'' = isolated_steady + (pi/M) K from RowKernelPairs (the pairs depend
// on the transformed lattice and the grid only, i.e. on (geometry, M), not on k or beta: per
// thread, the last one), as Whitehead's fast path (cascade_phase.cpp) does.
void steady_kernel(const CollocationGrid& grid, const RowKernel& kernel, Eigen::MatrixXcd& K) {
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
  pairs->evaluate(kernel, points, points, K);
}

}  // namespace

Eigen::MatrixXcd steady_operator(const CollocationGrid& grid, const RowKernel& kernel) {
  Eigen::MatrixXcd K;
  steady_kernel(grid, kernel, K);
  return grid.isolated_steady.cast<cdouble>() + (M_PI / grid.M) * K;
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

namespace {

// One column of the system matrix into split storage (ar, ai), in real arithmetic:
//   a_i = (S_i + w K_i) - iku + ((C_i + w (P_i - rho0)) + ev) inv_B   (C, P: nullptr at M = 0).
BLADEROW_SIMD_CLONES
void assemble_column(int M, const double* S, const cdouble* K, cdouble iku, double w,
                     const cdouble* C, const cdouble* P, cdouble rho0, cdouble ev, double inv_B,
                     double* __restrict ar, double* __restrict ai) {
  const double* k = reinterpret_cast<const double*>(K);
  for (int i = 0; i < M; ++i) {
    ar[i] = (S[i] + w * k[2 * i]) - iku.real();
    ai[i] = w * k[2 * i + 1] - iku.imag();
  }
  if (C == nullptr) return;
  const double* c = reinterpret_cast<const double*>(C);
  const double* p = reinterpret_cast<const double*>(P);
  for (int i = 0; i < M; ++i) {
    const double cr = (c[2 * i] + w * (p[2 * i] - rho0.real())) + ev.real();
    const double ci = (c[2 * i + 1] + w * (p[2 * i + 1] - rho0.imag())) + ev.imag();
    ar[i] += cr * inv_B;
    ai[i] += ci * inv_B;
  }
}

// e^{i mu x_j} per (k, M, grid): the last ones per thread.
const Eigen::VectorXcd& kept_mu_phase(const SubsonicFrame& f, const CollocationGrid& grid) {
  thread_local double k = -1.0, mach = -1.0;
  thread_local Eigen::VectorXcd e;
  if (k != f.k || mach != f.mach || e.size() != grid.M) {
    e.resize(grid.M);
    for (int j = 0; j < grid.M; ++j) e(j) = std::exp(cdouble(0.0, f.mu * grid.x(j)));
    k = f.k;
    mach = f.mach;
  }
  return e;
}

// The right-hand sides depend on (k, M, grid) only: the last ones per thread.
const Eigen::MatrixXcd& kept_right_hand_sides(const SubsonicFrame& f, const CollocationGrid& grid) {
  thread_local double rhs_k = -1.0, rhs_mach = -1.0;
  thread_local Eigen::MatrixXcd rhs;
  if (rhs_k != f.k || rhs_mach != f.mach || rhs.rows() != grid.M) {
    rhs = right_hand_sides(f, grid);
    rhs_k = f.k;
    rhs_mach = f.mach;
  }
  return rhs;
}

}  // namespace

CanonicalForces subsonic_forces(const SubsonicFrame& f, const IsolatedDifference& iso,
                                double beta_transformed, int terms) {
  const CollocationGrid& grid = collocation_grid(terms);
  const int M = grid.M;
  const RowKernel kernel(f.s2, f.xi2, beta_transformed);
  thread_local Eigen::MatrixXcd K;
  steady_kernel(grid, kernel, K);
  const Eigen::VectorXcd u = subsonic_upstream(grid, kernel, f.khat);
  const cdouble ik(0.0, f.khat);
  const Eigen::VectorXcd iku = (ik * std::exp(ik)) * u;
  thread_local Correction c;
  const bool corrected = f.kappa > 0.0;
  if (corrected) correction(f, iso, beta_transformed, grid, c);
  // [A | rhs] in the split storage of solve_dense_split, one pass over the M^2 entries:
  //   A(i, j) = S''(i, j) - ik e^{ik} u(j) + (C_iso(i, j) + w (P - rho0(j)) + ev(j)) / B.
  const Eigen::MatrixXcd& rhs = kept_right_hand_sides(f, grid);
  const int ld = dense_split_ld(M);
  thread_local std::vector<double> re, im;
  re.assign(static_cast<std::size_t>(ld) * (M + 3), 0.0);
  im.assign(re.size(), 0.0);
  const double w = M_PI / M;
  for (int j = 0; j < M; ++j) {
    double* ar = re.data() + static_cast<std::size_t>(j) * ld;
    double* ai = im.data() + static_cast<std::size_t>(j) * ld;
    const std::size_t at = static_cast<std::size_t>(M) * j;
    if (corrected) {
      assemble_column(M, grid.isolated_steady.data() + at, K.data() + at, iku(j), w,
                      c.iso->data() + at, c.P.data() + at, c.rho0(j), c.ev(j), 1.0 / f.B, ar, ai);
    } else {
      assemble_column(M, grid.isolated_steady.data() + at, K.data() + at, iku(j), w, nullptr,
                      nullptr, 0.0, 0.0, 0.0, ar, ai);
    }
  }
  for (int col = 0; col < 3; ++col) {
    double* br = re.data() + static_cast<std::size_t>(M + col) * ld;
    double* bi = im.data() + static_cast<std::size_t>(M + col) * ld;
    for (int i = 0; i < M; ++i) br[i] = rhs(i, col).real(), bi[i] = rhs(i, col).imag();
  }
  // Gaussian elimination with |Re| + |Im| pivoting (dense_solve.hpp: Eigen's partialPivLu
  // takes one hypot per pivot candidate, as much as the elimination at M ~ 30).
  thread_local Eigen::MatrixXcd q;
  solve_dense_split(M, 3, re.data(), im.data(), q);
  if (!q.allFinite()) throw std::runtime_error("subsonic cascade: singular collocation system");
  CanonicalForces forces;
  const Eigen::VectorXcd& emu = kept_mu_phase(f, grid);
  for (int j = 0; j < M; ++j) {
    for (int col = 0; col < 3; ++col) {
      const cdouble p = emu(j) * q(j, col);
      forces.F(col) += w * p;
      forces.X(col) += w * p * grid.x(j);
    }
  }
  return forces;
}

}  // namespace bladerow::detail
