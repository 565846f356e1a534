#include "bladerow/fast/woodbury_solver.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <sstream>

#include "bladerow/fast/mistuned_set.hpp"
#include "bladerow/operators/dft_matrix.hpp"
#include "bladerow/operators/singular_system_error.hpp"
#include "fast/tuned_green.hpp"
#include "fast/wave_output.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

namespace detail {
void check_excitation(const WakeExcitation& excitation, int blades);  // solvers/forced_response.cpp
}

using cd = std::complex<double>;

namespace {
BladeProperties pick_reference(const BladeRow& row, const WoodburyOptions& options) {
  if (options.reference) {
    options.reference->validate();
    return *options.reference;
  }
  return most_common_blade(row);
}
}  // namespace

WoodburySolver::WoodburySolver(const BladeRow& row, const AeroTable& table,
                               const WoodburyOptions& options)
    : model_(row, table), tuned_(model_, pick_reference(row, options)) {
  const BladeProperties reference = pick_reference(row, options);
  plans_ = std::make_shared<const detail::GreenPlans>(model_.blades(), model_.dofs());
  waves_ = std::make_shared<const detail::WaveTransform>(model_.blades(), model_.dof());
  for (int s : mistuned_blades(row, reference)) {
    const Eigen::MatrixXcd dm = model_.blade(s).mass - tuned_.reference().mass;
    const Eigen::VectorXcd dk = model_.blade(s).stiffness - tuned_.reference().stiffness;
    if (dm.isZero(0.0) && dk.isZero(0.0)) continue;  // differs only in a dropped DOF
    set_.push_back(s);
    d_mass_.push_back(dm);
    d_stiffness_.push_back(dk);
  }
}

Eigen::VectorXcd WoodburySolver::solve(std::complex<double> gamma,
                                       const Eigen::Ref<const Eigen::VectorXcd>& f) const {
  if (f.size() != model_.size()) {
    throw std::invalid_argument("WoodburySolver::solve: right-hand side has length " +
                                std::to_string(f.size()) +
                                ", expected N d = " + std::to_string(model_.size()));
  }
  const Eigen::VectorXcd copy = f;
  return solve_impl(gamma, &copy, nullptr);
}

Eigen::VectorXcd WoodburySolver::solve_impl(std::complex<double> gamma, const Eigen::VectorXcd* f,
                                            const WakeExcitation* wake) const {
  const int n = model_.blades();
  const int d = model_.dofs();
  const int m = mistuned_count();
  detail::TunedGreen green(tuned_, *plans_);
  green.evaluate(gamma, /*green=*/m > 0);

  // u = T^{-1} f. For the wake (f = -F_wake, a pure wave R on a common axis) u is the pure
  // wave y e^{i beta_R s} with T_R y = -AD_R q_R.
  Eigen::VectorXcd u(model_.size());
  if (wake != nullptr) {
    const int r = wake->engine_order;
    const Eigen::VectorXcd rhs = -tuned_.wake(r) * wake->amplitude;
    const Eigen::Map<const Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> tinv(
        green.inverse(r), d, d);
    const Eigen::VectorXcd y = tinv * rhs;
    for (int s = 0; s < n; ++s) u.segment(s * d, d) = y * dft_phase(s, r, n);
  } else {
    green.apply_inverse(f->data(), u.data());
  }
  if (m == 0) return u;

  // G = P^T T^{-1} P and C = dZ(gamma) (m d x m d).
  const int md = m * d;
  Eigen::MatrixXcd g(md, md);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      const Eigen::Map<const Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
          blk(green.green(set_[i] - set_[j]), d, d);
      g.block(i * d, j * d, d, d) = blk;
    }
  }
  Eigen::MatrixXcd s = Eigen::MatrixXcd::Identity(md, md);
  Eigen::VectorXcd rhs(md);
  for (int i = 0; i < m; ++i) {
    Eigen::MatrixXcd c = d_mass_[i];
    c.diagonal() -= gamma * d_stiffness_[i];
    s.middleRows(i * d, d) += c * g.middleRows(i * d, d);
    rhs.segment(i * d, d) = c * u.segment(set_[i] * d, d);
  }
  // (I + C G) w = C P^T u.
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(s);
  const double rcond = lu.rcond();
  if (!(rcond > md * std::numeric_limits<double>::epsilon()) || !lu.matrixLU().allFinite()) {
    std::ostringstream os;
    os.precision(17);
    os << "singular system: Z(gamma) is singular to working precision at gamma = " << gamma.real()
       << (gamma.imag() < 0 ? " - " : " + ") << std::abs(gamma.imag())
       << "i (Woodbury capacitance matrix reciprocal condition " << rcond
       << "): an undamped resonance of the mistuned row";
    throw SingularSystemError(os.str());
  }
  const Eigen::VectorXcd w = lu.solve(rhs);

  // x = u - T^{-1} P w.
  const bool direct = md <= 2 * static_cast<int>(std::log2(static_cast<double>(n))) + 4;
  if (direct) {
    for (int j = 0; j < m; ++j) {
      const Eigen::VectorXcd wj = w.segment(j * d, d);
      for (int t = 0; t < n; ++t) {
        const Eigen::Map<const Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
            blk(green.green(t - set_[j]), d, d);
        u.segment(t * d, d) -= blk * wj;
      }
    }
  } else {
    Eigen::VectorXcd pw = Eigen::VectorXcd::Zero(model_.size());
    for (int j = 0; j < m; ++j) pw.segment(set_[j] * d, d) = w.segment(j * d, d);
    Eigen::VectorXcd corr(model_.size());
    green.apply_inverse(pw.data(), corr.data());
    u -= corr;
  }
  return u;
}

ForcedResponse WoodburySolver::response(const WakeExcitation& excitation,
                                        double omega_ratio) const {
  detail::check_excitation(excitation, model_.blades());
  ForcedResponse out;
  out.omega_ratio = omega_ratio;
  out.gamma = gamma_from_omega_ratio(omega_ratio);
  const Eigen::VectorXcd x = solve_impl(out.gamma, nullptr, &excitation);
  out.blades = detail::unstack(x, model_.blades(), model_.dof());
  out.waves = waves_->waves(x);
  return out;
}

std::vector<ForcedResponse> WoodburySolver::sweep(const WakeExcitation& excitation,
                                                  const std::vector<double>& omega_ratios) const {
  std::vector<ForcedResponse> out;
  out.reserve(omega_ratios.size());
  for (double w : omega_ratios) out.push_back(response(excitation, w));
  return out;
}

}  // namespace bladerow
