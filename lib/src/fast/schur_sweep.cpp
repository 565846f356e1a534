#include "bladerow/fast/schur_sweep.hpp"

#include <Eigen/Eigenvalues>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bladerow/operators/singular_system_error.hpp"
#include "bladerow/solvers/complex_frequency.hpp"
#include "fast/wave_output.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

using cd = std::complex<double>;

SchurSweep::SchurSweep(const BladeRow& row, const AeroTable& table)
    : blades_(row.size()), dof_(row.dof), model_(row, table) {
  // H = K^{-1} Z(0) = K^{-1}(M + A_phys).
  Eigen::MatrixXcd h = model_.to_dense(0.0);
  const int d = model_.dofs();
  for (Eigen::Index i = 0; i < h.rows(); ++i) {
    h.row(i) /= model_.blade(static_cast<int>(i / d)).stiffness(i % d);
  }
  h_norm_ = h.cwiseAbs().colwise().sum().maxCoeff();
  Eigen::ComplexSchur<Eigen::MatrixXcd> schur(h, /*computeU=*/true);
  if (schur.info() != Eigen::Success) {
    throw std::runtime_error("SchurSweep: the complex Schur iteration did not converge");
  }
  t_ = schur.matrixT();
  u_ = schur.matrixU();
}

std::vector<ForcedResponse> SchurSweep::sweep(const WakeExcitation& excitation,
                                              const std::vector<double>& omega_ratios) const {
  const Eigen::Index n = t_.rows();
  // c = U^H (-G F_wake), G = K^{-1}.
  Eigen::VectorXcd gf(n);
  model_.apply_stiffness_inverse(model_.wake_force(excitation), gf);
  const Eigen::VectorXcd c = -(u_.adjoint() * gf);
  const Eigen::Index nf = static_cast<Eigen::Index>(omega_ratios.size());
  Eigen::VectorXcd gammas(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    gammas(f) = gamma_from_omega_ratio(omega_ratios[static_cast<std::size_t>(f)]);
  }
  // Back substitution (T - gamma_f I) y_f = c for every frequency at once, column by column
  // of T: y_jf /= (T_jj - gamma_f), then the rank-one update Y(0:j, :) -= T(0:j, j) Y(j, :).
  Eigen::MatrixXcd y = c.replicate(1, nf);
  const double tiny = static_cast<double>(n) * std::numeric_limits<double>::epsilon() * h_norm_;
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    for (Eigen::Index f = 0; f < nf; ++f) {
      const cd pivot = t_(j, j) - gammas(f);
      if (!(std::norm(pivot) > tiny * tiny)) {
        std::ostringstream os;
        os.precision(17);
        os << "singular system: H - gamma I is singular to working precision at gamma = "
           << gammas(f).real() << " (omega/omega0 = " << omega_ratios[static_cast<std::size_t>(f)]
           << "): an undamped resonance";
        throw SingularSystemError(os.str());
      }
      y(j, f) /= pivot;
    }
    if (j > 0) y.topRows(j).noalias() -= t_.col(j).head(j) * y.row(j);
  }
  const Eigen::MatrixXcd x = u_ * y;  // one product for every frequency
  const detail::WaveTransform waves(blades_, dof_);
  std::vector<ForcedResponse> out(static_cast<std::size_t>(nf));
  for (Eigen::Index f = 0; f < nf; ++f) {
    ForcedResponse& r = out[static_cast<std::size_t>(f)];
    r.omega_ratio = omega_ratios[static_cast<std::size_t>(f)];
    r.gamma = gamma_from_omega_ratio(r.omega_ratio);
    const Eigen::VectorXcd xf = x.col(f);
    r.blades = detail::unstack(xf, blades_, dof_);
    r.waves = waves.waves(xf);
  }
  return out;
}

ForcedResponse SchurSweep::response(const WakeExcitation& excitation, double omega_ratio) const {
  return sweep(excitation, {omega_ratio}).front();
}

}  // namespace bladerow
