#include "fast/least_stable_continuation.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <vector>

#include "bladerow/fast/mistuned_eigen_operator.hpp"
#include "bladerow/fast/tuned_symbol.hpp"
#include "fast/least_stable_bound.hpp"
#include "structure/mean_blade.hpp"

namespace bladerow::detail {

namespace {

using cd = std::complex<double>;

// Rayleigh-Ritz of H on span(q) (orthonormal columns), hq = H q: theta_j, x_j = q w_j (unit)
// and the relative residuals ||H x_j - theta_j x_j|| / |theta_j|.
struct Ritz {
  Eigen::VectorXcd theta;
  Eigen::MatrixXcd x;
  Eigen::VectorXd residual;
};

Ritz rayleigh_ritz(const Eigen::MatrixXcd& q, const Eigen::MatrixXcd& hq) {
  const Eigen::MatrixXcd g = q.adjoint() * hq;
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(g, true);
  Eigen::MatrixXcd w = es.eigenvectors();
  for (Eigen::Index j = 0; j < w.cols(); ++j) w.col(j).normalize();
  Ritz r;
  r.theta = es.eigenvalues();
  r.x = q * w;
  const Eigen::MatrixXcd hx = hq * w;
  r.residual.resize(w.cols());
  for (Eigen::Index j = 0; j < w.cols(); ++j) {
    r.residual(j) =
        (hx.col(j) - r.theta(j) * r.x.col(j)).norm() / std::max(std::abs(r.theta(j)), 1e-300);
  }
  return r;
}

// Orthonormal basis of span(y) by Householder QR; false when the columns are numerically
// dependent (two pairs heading for the same eigenvector).
bool orthonormalize(const Eigen::MatrixXcd& y, Eigen::MatrixXcd& q) {
  const Eigen::HouseholderQR<Eigen::MatrixXcd> qr(y);
  const Eigen::MatrixXcd r = qr.matrixQR().topRows(y.cols()).triangularView<Eigen::Upper>();
  const double top = r.diagonal().cwiseAbs().maxCoeff();
  if (!(r.diagonal().cwiseAbs().minCoeff() > 1e-10 * top)) return false;
  q = qr.householderQ() * Eigen::MatrixXcd::Identity(y.rows(), y.cols());
  return true;
}

// The preconditioner of the previous pair nearest theta (the shift solve it used).
ShiftPreconditioner preconditioner_near(const LeastStablePool& previous, cd theta) {
  Eigen::Index best = 0;
  (previous.gamma.array() - theta).abs().minCoeff(&best);
  return previous.preconditioner[static_cast<std::size_t>(best)];
}

// The shift of pair j's solve: its Rayleigh quotient while the residual is above 1e-8 (cubic
// convergence); below, Z(theta) is so nearly singular that the solve stalls at its rounding
// floor (eps cond, above the accepted 1e-6), so the shift keeps 1e-3 of the distance to the
// nearest other Ritz value (at most 1e-3 |theta|) off theta: cond ~1e3 / spacing, and each
// further step still gains a factor ~1e3.
cd shift_for(const Ritz& ritz, Eigen::Index j) {
  if (ritz.residual(j) > 1e-8) return ritz.theta(j);
  double gap = std::abs(ritz.theta(j));
  for (Eigen::Index i = 0; i < ritz.theta.size(); ++i) {
    if (i != j) gap = std::min(gap, std::abs(ritz.theta(i) - ritz.theta(j)));
  }
  return ritz.theta(j) + cd(0.0, 1e-3 * std::max(gap, 1e-9 * std::abs(ritz.theta(j))));
}

}  // namespace

ContinuedPairs continue_pairs(const std::shared_ptr<const KrylovSolver>& solver,
                              const LeastStablePool& previous, double tolerance, int coarse_waves,
                              int max_sweeps) {
  ContinuedPairs out;
  const MistunedEigenOperator op(solver);
  const Eigen::Index n = op.rows(), m = previous.size();
  const auto apply_h = [&](const Eigen::MatrixXcd& q) {
    Eigen::MatrixXcd hq(n, q.cols());
    for (Eigen::Index j = 0; j < q.cols(); ++j) op.perform_op(q.col(j), hq.col(j));
    return hq;
  };
  Eigen::MatrixXcd q;
  if (m < 1 || previous.vectors.rows() != n || !orthonormalize(previous.vectors, q)) return out;
  Ritz ritz = rayleigh_ritz(q, apply_h(q));
  try {
    for (int sweep = 0;; ++sweep) {
      if (ritz.residual.maxCoeff() <= tolerance) break;
      if (sweep == max_sweeps) return out;
      Eigen::MatrixXcd y = ritz.x;
      for (Eigen::Index j = 0; j < m; ++j) {
        if (ritz.residual(j) <= tolerance) continue;
        const ShiftPreconditioner which = preconditioner_near(previous, ritz.theta(j));
        const MistunedShiftSolver shift = op.shift_solver(shift_for(ritz, j), which, coarse_waves);
        y.col(j) = shift.solve(ritz.x.col(j));
        y.col(j).normalize();
        out.operator_solves += shift.operator_solves();
        out.gmres_iterations += shift.gmres_iterations();
        out.max_inner_residual = std::max(out.max_inner_residual, shift.worst_residual());
        ++out.shifts;
        if (which == ShiftPreconditioner::Circulant) ++out.circulant_shifts;
      }
      if (!y.allFinite() || !orthonormalize(y, q)) return out;
      ritz = rayleigh_ritz(q, apply_h(q));
      ++out.sweeps;
    }
  } catch (const std::runtime_error&) {  // a stalled or singular shift solve (SingularSystemError)
    return out;
  }
  out.converged = true;
  out.pool.gamma = ritz.theta;
  out.pool.vectors = ritz.x;
  for (Eigen::Index j = 0; j < m; ++j) {
    out.pool.preconditioner.push_back(preconditioner_near(previous, ritz.theta(j)));
  }
  return out;
}

// ---- The inclusion bounds of least_stable_eigen.hpp ("What is guaranteed") and the frequency
// floor (least_stable_bound.hpp), kept in this translation unit (no new one: CI time).

namespace {

double norm2(const Eigen::MatrixXcd& a) {
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(a).singularValues()(0);
}

// kappa(V_r) of each wave's tuned modal matrix (unit columns); +inf where singular. The
// block-diagonal V has kappa(V) <= max_r ||V_r|| max_r ||V_r^-1||.
std::vector<double> modal_conditions(const RowImpedance& model, const TunedSymbol& tuned,
                                     double* kappa) {
  double v_norm = 0.0, v_inv_norm = 0.0;
  std::vector<double> out(static_cast<std::size_t>(model.blades()),
                          std::numeric_limits<double>::infinity());
  const std::vector<Eigen::MatrixXcd> p = tuned.wave_matrices();
  for (int r = 0; r < model.blades(); ++r) {
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(p[r], true);
    Eigen::MatrixXcd v = es.eigenvectors();
    for (Eigen::Index j = 0; j < v.cols(); ++j) v.col(j).normalize();
    const Eigen::FullPivLU<Eigen::MatrixXcd> lu(v);
    if (!lu.isInvertible()) {
      v_inv_norm = std::numeric_limits<double>::infinity();
      continue;
    }
    const double a = norm2(v), b = norm2(lu.inverse());
    out[static_cast<std::size_t>(r)] = a * b;
    v_norm = std::max(v_norm, a);
    v_inv_norm = std::max(v_inv_norm, b);
  }
  *kappa = v_norm * v_inv_norm;
  return out;
}

// min nu_bar = Re(gamma^-1/2) (principal root) over the disc D(z, rho), bounded below in
// closed form: |gamma| <= |z| + rho and |arg gamma| <= |arg z| + asin(rho / |z|) =: theta,
// so nu_bar >= (|z| + rho)^-1/2 cos(theta / 2); 0 (nu_bar >= 0 always) when the disc reaches
// gamma = 0 or the negative real axis (theta >= pi).
double nu_bar_floor_on_disc(cd z, double rho) {
  if (!(rho < std::abs(z))) return 0.0;
  const double theta = std::abs(std::arg(z)) + std::asin(rho / std::abs(z));
  if (theta >= M_PI) return 0.0;
  return std::cos(0.5 * theta) / std::sqrt(std::abs(z) + rho);
}
}  // namespace

// ||H - H_0|| estimated without kappa(V), for any axes (the axis transforms' change of A is
// not included): max_s ||K_s^-1 M_s - H_0|| + max_s ||K_s^-1 - K_0^-1|| max_r ||A_r||. The
// radius used to place further shifts when no proof is available.
double perturbation_estimate(const RowImpedance& model, const TunedSymbol& tuned) {
  const ImpedanceBlocks& ref = tuned.reference();
  const Eigen::MatrixXcd h0 = ref.stiffness.cwiseInverse().asDiagonal() * ref.mass;
  const Eigen::MatrixXcd k0_inv = ref.stiffness.cwiseInverse().asDiagonal();
  double structural = 0.0, compliance = 0.0, aero = 0.0;
  for (int s = 0; s < model.blades(); ++s) {
    const ImpedanceBlocks& b = model.blade(s);
    const Eigen::MatrixXcd ks_inv = b.stiffness.cwiseInverse().asDiagonal();
    structural = std::max(structural, norm2(ks_inv * b.mass - h0));
    compliance = std::max(compliance, norm2(ks_inv - k0_inv));
  }
  for (int r = 0; r < model.blades(); ++r)
    aero = std::max(aero, norm2(model.aero().symbol_block(r)));
  return structural + compliance * aero;
}

// Bauer-Fike radius kappa(V) ||H - H_0|| for a common elastic axis (+inf otherwise).
double bauer_fike_radius(const RowImpedance& model, const TunedSymbol& tuned) {
  if (!model.common_axis()) return std::numeric_limits<double>::infinity();
  double kappa = 0.0;
  modal_conditions(model, tuned, &kappa);
  if (!std::isfinite(kappa)) return std::numeric_limits<double>::infinity();
  return kappa * perturbation_estimate(model, tuned);
}

// Every eigenvalue mu of H (common axis) is near an eigenvalue lambda of some tuned wave
// matrix P_r: (H_0 - mu) x = e with ||e|| <= eps ||x|| and ||(H_0 - mu)^-1|| =
// max_r ||(P_r - mu)^-1|| give sigma_min(P_r - mu) <= eps for some r, and then
// |mu - lambda| <= rho_r(eps) = min(kappa_r eps, (eps + sqrt(eps^2 + 4 eps t_r)) / 2) for an
// eigenvalue lambda of P_r, kappa_r = kappa(V_r) (Bauer-Fike) and, for d <= 2, t_r the Schur
// departure sqrt(||P_r||_F^2 - sum |lambda_i|^2) (sigma_min >= |det| / ||P_r - mu||, so with
// delta = the nearer eigenvalue's distance delta^2 <= eps (delta + t_r); this one stays finite
// where two tuned modes coalesce and kappa_r blows up, e.g. Rotor 12 coupled near k = 0.06).
// Two choices of eps:
//  * additive: eps = ||H - H_0|| (perturbation_estimate);
//  * relative: H = (I + D) H_0 + F with I + D = K^-1 K_0, F = K^-1 (M - M_0) (block-diagonal),
//    so (H_0 - mu) x = mu ((I + D)^-1 - I) x - (I + D)^-1 F x: eps = eta |mu| + phi with
//    eta = max |K_s,j / K_0,j - 1|, phi = max_s ||K_0^-1 (M_s - M_0)||, and |mu| <= |lambda| +
//    delta: delta <= g(delta) = rho_r(eta (|lambda| + delta) + phi), g concave, so delta lies
//    below its largest fixed point (bisection): a radius relative to lambda, whatever the size
//    of the aerodynamic matrix (large at low k, where the additive one is useless).
// Each mu lies in one disc of each family: the floor is the larger of the two families' minima.
double least_stable_nu_bar_floor(const BladeRow& row, const AeroTable& table) {
  const RowImpedance model(row, table);
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!model.common_axis()) return kNone;
  BladeRow mean_row = make_tuned_row(row.size(), detail::mean_blade(row), row.dof);
  mean_row.omega0 = model.omega0();
  const TunedSymbol tuned(mean_row, table);
  double kappa = 0.0;
  const std::vector<double> kappa_r = modal_conditions(model, tuned, &kappa);
  const std::vector<Eigen::MatrixXcd> p = tuned.wave_matrices();
  std::vector<double> t_r(p.size(), kInf);
  for (std::size_t r = 0; r < p.size(); ++r) {
    if (p[r].rows() > 2) continue;
    const Eigen::VectorXcd l =
        Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(p[r], false).eigenvalues();
    t_r[r] = std::sqrt(std::max(0.0, p[r].squaredNorm() - l.squaredNorm()));
  }
  const double spread = perturbation_estimate(model, tuned);
  const ImpedanceBlocks& ref = tuned.reference();
  double eta = 0.0, phi = 0.0;
  for (int s = 0; s < model.blades(); ++s) {
    const ImpedanceBlocks& b = model.blade(s);
    eta = std::max(eta, (b.stiffness.cwiseQuotient(ref.stiffness).array() - 1.0).abs().maxCoeff());
    phi = std::max(phi, norm2(ref.stiffness.cwiseInverse().asDiagonal() * (b.mass - ref.mass)));
  }
  double additive = kInf, relative = kInf;
  for (const TunedMode& t : tuned.eigen()) {
    const auto r = static_cast<std::size_t>(t.r);
    const auto radius = [&](double eps) {
      const double schur = 0.5 * (eps + std::sqrt(eps * eps + 4.0 * eps * t_r[r]));
      return std::min(kappa_r[r] * eps, std::isfinite(t_r[r]) ? schur : kInf);
    };
    const double lambda = std::abs(t.gamma);
    const auto g = [&](double delta) { return radius(eta * (lambda + delta) + phi); };
    double hi = std::max(1.0, lambda);  // g(hi) < hi: g grows at most like eta < 1
    while (g(hi) >= hi && hi < 1e6 * std::max(1.0, lambda)) hi *= 2.0;
    double lo = 0.0;
    for (int it = 0; it < 60 && g(hi) < hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (g(mid) >= mid ? lo : hi) = mid;
    }
    const double delta = g(hi) < hi ? hi : kInf;
    additive = std::min(additive, nu_bar_floor_on_disc(t.gamma, radius(spread)));
    relative = std::min(relative, nu_bar_floor_on_disc(t.gamma, delta));
  }
  return std::max(additive, relative);
}

}  // namespace bladerow::detail
