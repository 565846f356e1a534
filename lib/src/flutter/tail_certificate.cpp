#include "flutter/tail_certificate.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "bladerow/operators/dft_matrix.hpp"
#include "bladerow/structure/dof_model.hpp"
#include "linalg/dense_product.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow::detail {

namespace {

using cd = std::complex<double>;

constexpr double kSampleRatio = 1.05;  // consecutive samples k_j / k_{j+1}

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

/// Every disc (centre gamma_i + F_ii, radius off-diagonal row sum + widen_i) that meets the
/// real axis meets it inside (0, threshold].
bool discs_clear(const std::vector<cd>& gamma, const Eigen::MatrixXcd& f,
                 const Eigen::VectorXd& widen, double threshold) {
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const cd c = gamma[static_cast<std::size_t>(i)] + f(i, i);
    const double radius = f.row(i).cwiseAbs().sum() - std::abs(f(i, i)) + widen(i);
    if (std::abs(c.imag()) > radius) continue;
    const double half = std::sqrt(radius * radius - c.imag() * c.imag());
    if (c.real() + half > threshold || c.real() - half <= 0.0) return false;
  }
  return true;
}

}  // namespace

double certified_down_to(const BladeRow& row, const std::vector<cd>& gamma,
                         const Eigen::MatrixXcd& w, double k_s, double k_min, double speed,
                         AeroCache& aero) {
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

  double reached = k_s, k_prev = k_s;
  Eigen::MatrixXcd f_prev = Eigen::MatrixXcd::Zero(w.rows(), w.cols());  // F(k_s) = 0
  while (k_prev > k_min) {
    const double k = std::max(k_min, k_prev / kSampleRatio);
    const Eigen::MatrixXcd f = perturbation(l, r, wave_blocks(row, aero.evaluate(k)), base);
    const Eigen::VectorXd widen = (f - f_prev).rowwise().lpNorm<1>();
    const double threshold = 1.0 / ((speed * k_prev) * (speed * k_prev));
    // Both ends of the sub-interval [k, k_prev], each disc widened by the change between them.
    if (!discs_clear(gamma, f, widen, threshold) || !discs_clear(gamma, f_prev, widen, threshold)) {
      break;
    }
    reached = k;
    k_prev = k;
    f_prev = f;
  }
  return reached;
}

}  // namespace bladerow::detail
