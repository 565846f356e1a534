#include "bladerow/statistics/least_stable_mode.hpp"

#include <Eigen/LU>
#include <limits>
#include <stdexcept>

#include "bladerow/solvers/eigenmode.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

namespace {

Eigen::VectorXcd inverse_iteration(const Eigen::MatrixXcd& h, std::complex<double> gamma) {
  const double eps = std::numeric_limits<double>::epsilon();
  const Eigen::Index n = h.rows();
  Eigen::MatrixXcd shifted = h;
  shifted.diagonal().array() -= gamma * (1.0 + 4.0 * eps);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(shifted);
  // A fixed start with every component non-zero and no symmetry the modes could share.
  Eigen::VectorXcd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i) = std::complex<double>(1.0 + 0.37 * static_cast<double>(i % 7),
                                0.11 * static_cast<double>(i % 5));
  }
  for (int step = 0; step < 2; ++step) {
    x = lu.solve(x);
    x /= x.norm();
  }
  return x;
}

}  // namespace

LeastStableMode least_stable_mode(const RowSpectrum& sp) {
  if (sp.gamma.size() == 0) throw std::invalid_argument("least_stable_mode: empty spectrum");
  Eigen::Index best = 0;
  ComplexFrequency top = frequency_from_gamma(sp.gamma(0));
  for (Eigen::Index j = 1; j < sp.gamma.size(); ++j) {
    const ComplexFrequency f = frequency_from_gamma(sp.gamma(j));
    if (f.mu_bar > top.mu_bar || (f.mu_bar == top.mu_bar && f.nu_bar > top.nu_bar)) {
      best = j;
      top = f;
    }
  }
  LeastStableMode out;
  out.k = sp.k;
  out.gamma = sp.gamma(best);
  out.frequency = top;
  const Eigen::MatrixXcd& h = sp.system.op.dense();
  Eigen::VectorXcd x = sp.vectors.size() > 0 ? Eigen::VectorXcd(sp.vectors.col(best))
                                             : inverse_iteration(h, out.gamma);
  x /= x.norm();
  out.residual = (h * x - out.gamma * x).norm() / h.norm();
  out.blades = detail::unstack(x, sp.system.blades, sp.system.dof);
  out.inverse_ipr = 1.0 / inverse_participation_ratio(out.blades);
  return out;
}

}  // namespace bladerow
