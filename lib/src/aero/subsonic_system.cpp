#include "aero/subsonic_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "aero/cascade_pressure.hpp"
#include "aero/gauss_legendre.hpp"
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
  for (int j = 0; j < M; ++j) {
    const double T = -1.0 - grid.x(j);
    c0(j) = w * B * iso.Sm(T) + B * W(M, j) * iso.A(T);
    const cdouble ph = std::exp(cdouble(0.0, f.khat * grid.x(j)));
    m.v(j) = w * ph * (iso.Giso(T) - iso.Calli(T)) + W(M, j) * ph * iso.Atil(T);
  }
  m.C.resize(M, M);
  for (int j = 0; j < M; ++j) {
    for (int i = 0; i < M; ++i) {
      const double d = grid.x(i) - grid.x(j);
      m.C(i, j) = w * B * iso.Sm(d) + B * W(i, j) * iso.A(d) - c0(j);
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
  const cdouble psi2 = row.upstream_tail();
  const cdouble psi_const =
      psi2 - iso.Atil(-2.0) * std::log(2.0) + iso.Calli(-2.0) - iso.Giso(-2.0) - G_oth(-2.0);

  const IsolatedMatrices& im = isolated_matrices(f, iso, grid);
  Eigen::VectorXcd rho0(M), v(M);
  for (int j = 0; j < M; ++j) {
    const double T = -1.0 - grid.x(j);
    rho0(j) = rho_oth(T);
    const cdouble ph = std::exp(cdouble(0.0, f.khat * grid.x(j)));
    v(j) = im.v(j) + w * ph * (psi_const + G_oth(T));
  }
  Eigen::MatrixXcd C = im.C;
  for (int j = 0; j < M; ++j) {
    for (int i = 0; i < M; ++i) C(i, j) += w * (rho_oth(grid.x(i) - grid.x(j)) - rho0(j));
  }
  C += std::exp(cdouble(0.0, f.khat)) * Eigen::VectorXcd::Ones(M) * v.transpose();
  return C / B;
}

}  // namespace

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
  Eigen::MatrixXcd A = steady_row_operator(grid, kernel);
  const Eigen::VectorXcd u = upstream_functional(grid, kernel, f.khat);
  const cdouble ik(0.0, f.khat);
  A.noalias() -= (ik * std::exp(ik)) * Eigen::VectorXcd::Ones(M) * u.transpose();
  if (f.kappa > 0.0) A += correction(f, iso, beta_transformed, grid);
  // The right-hand sides depend on (k, M, grid) only: the last ones per thread.
  thread_local double rhs_k = -1.0, rhs_mach = -1.0;
  thread_local Eigen::MatrixXcd rhs;
  if (rhs_k != f.k || rhs_mach != f.mach || rhs.rows() != M) {
    rhs = right_hand_sides(f, grid);
    rhs_k = f.k;
    rhs_mach = f.mach;
  }
  const Eigen::MatrixXcd q = A.partialPivLu().solve(rhs);
  if (!q.allFinite()) throw std::runtime_error("subsonic cascade: singular collocation system");
  CanonicalForces forces;
  const double w = M_PI / M;
  for (int c = 0; c < 3; ++c) {
    for (int j = 0; j < M; ++j) {
      const cdouble p = std::exp(cdouble(0.0, f.mu * grid.x(j))) * q(j, c);
      forces.F(c) += w * p;
      forces.X(c) += w * p * grid.x(j);
    }
  }
  return forces;
}

}  // namespace bladerow::detail
