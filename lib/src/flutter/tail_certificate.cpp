#include "flutter/tail_certificate.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "bladerow/operators/dft_matrix.hpp"
#include "bladerow/structure/dof_model.hpp"
#include "flutter/breakpoint_rules.hpp"
#include "linalg/dense_product.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow::detail {

namespace {

using cd = std::complex<double>;

constexpr double kSampleRatio = 1.05;  // consecutive samples k_j / k_{j+1}
constexpr double kMargin = 0.999;      // the Collatz-Wielandt bound must stay below this
constexpr int kPowerSteps = 40;        // weight iterations per real segment
constexpr int kSegmentBudget = 400;    // real segments per sub-interval before it fails
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The wave blocks A_r of `table` about the row's common axis, restricted to its DOFs.
std::vector<Eigen::MatrixXcd> wave_blocks(const BladeRow& row, const AeroTable& table) {
  const AeroTable at_axis = shift_elastic_axis(table, row.blades.front().a);
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(at_axis.per_r.size());
  for (const AeroCoefficients& c : at_axis.per_r) out.push_back(restrict_block(c.motion, row.dof));
  return out;
}

/// F = L blockdiag(A_r - A_r(k_s)) R.
Eigen::MatrixXcd perturbation(const Eigen::MatrixXcd& l, const Eigen::MatrixXcd& r,
                              const std::vector<Eigen::MatrixXcd>& blocks,
                              const std::vector<Eigen::MatrixXcd>& base) {
  const Eigen::Index d = base.front().rows();
  Eigen::MatrixXcd m(r.rows(), r.cols());
  for (std::size_t q = 0; q < blocks.size(); ++q) {
    const Eigen::Index at = static_cast<Eigen::Index>(q) * d;
    m.middleRows(at, d).noalias() = (blocks[q] - base[q]) * r.middleRows(at, d);
  }
  Eigen::MatrixXcd f(l.rows(), m.cols());
  dense_product(l, m, f);
  return f;
}

/// Where the centre Lambda_i + F_ii(k) can be on a sub-interval: the box spanned by its values
/// at the two samples (real and imaginary parts move monotonically, the header's assumption).
struct Box {
  double re_lo, re_hi, im_lo, im_hi;
};

/// The sub-interval's bounds: the centres' boxes and u_ij >= |F_ij(k)| (i != j, u_ii = 0).
struct SubInterval {
  std::vector<Box> centre;
  Eigen::MatrixXd u;
  double extent = 0.0;  ///< beyond |z| > extent Gershgorin's discs (weights 1) exclude z
};

SubInterval bounds_of(const std::vector<cd>& gamma, const Eigen::MatrixXcd& fa,
                      const Eigen::MatrixXcd& fb) {
  const Eigen::Index n = fa.rows();
  SubInterval s;
  const Eigen::ArrayXXd re = fa.real().array().abs().max(fb.real().array().abs());
  const Eigen::ArrayXXd im = fa.imag().array().abs().max(fb.imag().array().abs());
  s.u = (re.square() + im.square()).sqrt().matrix();
  s.centre.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const cd a = gamma[static_cast<std::size_t>(i)] + fa(i, i);
    const cd b = gamma[static_cast<std::size_t>(i)] + fb(i, i);
    s.centre[static_cast<std::size_t>(i)] =
        Box{std::min(a.real(), b.real()), std::max(a.real(), b.real()),
            std::min(a.imag(), b.imag()), std::max(a.imag(), b.imag())};
    s.u(i, i) = 0.0;
  }
  const Eigen::VectorXd rows = s.u.rowwise().sum();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Box& c = s.centre[static_cast<std::size_t>(i)];
    const double far = std::hypot(std::max(std::abs(c.re_lo), std::abs(c.re_hi)),
                                  std::max(std::abs(c.im_lo), std::abs(c.im_hi)));
    s.extent = std::max(s.extent, far + rows(i));
  }
  return s;
}

/// The distance from the real segment [z_lo, z_hi] to a box.
double distance(const Box& b, double z_lo, double z_hi) {
  const double dx = b.re_hi < z_lo ? z_lo - b.re_hi : (b.re_lo > z_hi ? b.re_lo - z_hi : 0.0);
  const double dy = b.im_lo > 0.0 ? b.im_lo : (b.im_hi < 0.0 ? -b.im_hi : 0.0);
  return std::sqrt(dx * dx + dy * dy);
}

/// No z in [z_lo, z_hi] is an eigenvalue of Lambda + F(k) for any k of the sub-interval:
/// max_i (P w)_i / w_i < 1 for P = diag(1 / delta) u (the header's proof), with weights w from
/// a power iteration on P started at `weights` (the last weights that passed, kept for the next
/// segment). False also when min_i (P w)_i / w_i >= 1, which proves rho(P) >= 1.
bool segment_clear(const SubInterval& s, double z_lo, double z_hi, Eigen::VectorXd& weights) {
  const Eigen::Index n = s.u.rows();
  Eigen::VectorXd delta(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    delta(i) = distance(s.centre[static_cast<std::size_t>(i)], z_lo, z_hi);
    if (!(delta(i) > 0.0)) return false;
  }
  Eigen::VectorXd w = weights;
  double last = kInf;
  for (int step = 0; step < kPowerSteps; ++step) {
    const Eigen::VectorXd pw = (s.u * w).cwiseQuotient(delta);
    const Eigen::VectorXd ratio = pw.cwiseQuotient(w);
    const double bound = ratio.maxCoeff();
    if (bound < kMargin) {
      weights = w;
      return true;
    }
    // rho(P) >= 1, or the bound stalls far above 1: the caller bisects instead.
    if (ratio.minCoeff() >= 1.0 || (step >= 4 && bound > 0.98 * last && bound > 2.0)) return false;
    last = bound;
    w = (pw / pw.maxCoeff()).cwiseMax(1e-30);
  }
  return false;
}

/// Every z in [z_lo, z_hi] cleared, the segment bisected where one check fails; false when the
/// pieces get shorter than 1e-9 of the extent or `budget` checks are spent.
bool range_clear(const SubInterval& s, double z_lo, double z_hi, Eigen::VectorXd& weights,
                 int& budget) {
  std::vector<std::pair<double, double>> todo{{z_lo, z_hi}};
  while (!todo.empty()) {
    const auto [lo, hi] = todo.back();
    todo.pop_back();
    if (segment_clear(s, lo, hi, weights)) continue;
    if (--budget < 0 || hi - lo < 1e-9 * s.extent) return false;
    const double mid = 0.5 * (lo + hi);
    todo.emplace_back(mid, hi);
    todo.emplace_back(lo, mid);
  }
  return true;
}

/// The sample below k_prev: k_prev / kSampleRatio (k_min at the least), or the highest point
/// beside a breakpoint (b (1 - kBreakpointOffset), k_grid.hpp) above it, so that every
/// sub-interval holds at most one cusp of the tables, at its lower end.
double next_sample(double k_prev, double k_min, const std::vector<double>& breakpoints) {
  double k = std::max(k_min, k_prev / kSampleRatio);
  for (const double b : breakpoints) {
    const double p = point_beside(b);
    if (p > k && p < k_prev * (1.0 - 1e-12)) k = p;
  }
  return k;
}

}  // namespace

double certified_down_to(const BladeRow& row, const std::vector<cd>& gamma,
                         const Eigen::MatrixXcd& w, double k_s, double k_min, double speed,
                         AeroCache& aero, const std::vector<double>& breakpoints) {
  const int n = row.size();
  const int d = dofs_per_blade(row.dof);
  Eigen::MatrixXcd structure_d, g;
  structural_blocks(row, structure_d, g);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(w);
  const Eigen::MatrixXcd e = dft_matrix(n, d);
  Eigen::MatrixXcd r(w.rows(), w.cols());
  dense_product(dft_matrix_inverse(n, d), w, r);                       // E^{-1} W
  const Eigen::MatrixXcd l = lu.solve(g.diagonal().asDiagonal() * e);  // W^{-1} G E
  const std::vector<Eigen::MatrixXcd> base = wave_blocks(row, aero.evaluate(k_s));

  Eigen::VectorXd weights = Eigen::VectorXd::Ones(w.cols());
  double reached = k_s, k_prev = k_s;
  Eigen::MatrixXcd f_prev = Eigen::MatrixXcd::Zero(w.rows(), w.cols());  // F(k_s) = 0
  while (k_prev > k_min) {
    const double k = next_sample(k_prev, k_min, breakpoints);
    const Eigen::MatrixXcd f = perturbation(l, r, wave_blocks(row, aero.evaluate(k)), base);
    const SubInterval s = bounds_of(gamma, f_prev, f);
    // The forbidden real set on [k, k_prev], with the threshold of its largest k (the
    // strictest): (-inf, 0] and [1 / (V k_prev)^2, inf); beyond the extent nothing is left.
    const double threshold = 1.0 / ((speed * k_prev) * (speed * k_prev));
    int budget = kSegmentBudget;
    if (!range_clear(s, -s.extent, 0.0, weights, budget)) break;
    if (threshold < s.extent && !range_clear(s, threshold, s.extent, weights, budget)) break;
    reached = k;
    k_prev = k;
    f_prev = f;
  }
  return reached;
}

}  // namespace bladerow::detail
