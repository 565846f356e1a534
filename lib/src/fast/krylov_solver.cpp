#include "bladerow/fast/krylov_solver.hpp"

#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bladerow/solvers/complex_frequency.hpp"
#include "fast/wave_output.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

void KrylovOptions::validate() const {
  if (neighbours < 0) {
    throw std::invalid_argument("KrylovOptions: neighbours must be >= 0 (got " +
                                std::to_string(neighbours) + ")");
  }
  gmres.validate();
}

std::string KrylovSummary::BriefReport() const {
  std::ostringstream os;
  os << gmres.BriefReport() << "; preconditioner q = " << neighbours << ", KLU pivot ratio "
     << pivot_ratio;
  return os.str();
}

KrylovFactor::KrylovFactor(const RowImpedance* model, TruncatedLU lu, const KrylovOptions* options,
                           int q)
    : model_(model), lu_(std::move(lu)), options_(options), gamma_(lu_.gamma()), q_(q) {}

KrylovSummary KrylovFactor::solve(const Eigen::Ref<const Eigen::VectorXcd>& f,
                                  Eigen::VectorXcd& x) const {
  if (f.size() != model_->size()) {
    throw std::invalid_argument("KrylovFactor::solve: right-hand side has length " +
                                std::to_string(f.size()) +
                                ", expected N d = " + std::to_string(model_->size()));
  }
  if (x.size() != f.size()) x = Eigen::VectorXcd::Zero(f.size());
  const std::complex<double> gamma = gamma_;
  const RowImpedance* model = model_;
  const TruncatedLU* lu = &lu_;
  const VectorMap apply_z = [model, gamma](const Eigen::Ref<const Eigen::VectorXcd>& in,
                                           Eigen::Ref<Eigen::VectorXcd> out) {
    model->apply(gamma, in, out);
  };
  const VectorMap apply_p = [lu](const Eigen::Ref<const Eigen::VectorXcd>& in,
                                 Eigen::Ref<Eigen::VectorXcd> out) {
    out = in;
    lu->solve(out);
  };
  KrylovSummary s;
  s.gmres = gmres(apply_z, apply_p, f, x, options_->gmres);
  s.neighbours = q_;
  s.pivot_ratio = lu_.pivot_ratio();
  return s;
}

void KrylovFactor::refactor(std::complex<double> gamma) {
  lu_.refactor(gamma);
  gamma_ = gamma;
}

Eigen::VectorXcd KrylovFactor::solve_truncated(const Eigen::Ref<const Eigen::VectorXcd>& f) const {
  Eigen::VectorXcd x = f;
  lu_.solve(x);
  return x;
}

KrylovSolver::KrylovSolver(const BladeRow& row, const AeroTable& table,
                           const KrylovOptions& options)
    : options_((options.validate(), options)),
      model_(row, table, options.planning),
      truncated_(model_, options.neighbours),
      waves_(std::make_shared<const detail::WaveTransform>(model_.blades(), model_.dof())) {}

KrylovFactor KrylovSolver::factor(std::complex<double> gamma) const {
  return KrylovFactor(&model_, truncated_.factorize(gamma), &options_, options_.neighbours);
}

namespace {
ForcedResponse make_response(const RowImpedance& model, const detail::WaveTransform& waves,
                             double omega_ratio, const Eigen::VectorXcd& x) {
  ForcedResponse out;
  out.omega_ratio = omega_ratio;
  out.gamma = gamma_from_omega_ratio(omega_ratio);
  out.blades = detail::unstack(x, model.blades(), model.dof());
  out.waves = waves.waves(x);
  return out;
}
}  // namespace

ForcedResponse KrylovSolver::response(const WakeExcitation& excitation, double omega_ratio,
                                      KrylovSummary* summary) const {
  const std::complex<double> gamma = gamma_from_omega_ratio(omega_ratio);
  const Eigen::VectorXcd f = -model_.wake_force(excitation);
  Eigen::VectorXcd x;
  const KrylovSummary s = factor(gamma).solve(f, x);
  if (summary != nullptr) *summary = s;
  return make_response(model_, *waves_, omega_ratio, x);
}

std::vector<ForcedResponse> KrylovSolver::sweep(const WakeExcitation& excitation,
                                                const std::vector<double>& omega_ratios,
                                                std::vector<KrylovSummary>* summaries) const {
  const Eigen::VectorXcd f = -model_.wake_force(excitation);
  std::vector<ForcedResponse> out;
  out.reserve(omega_ratios.size());
  if (summaries != nullptr) summaries->clear();
  Eigen::VectorXcd x;
  std::unique_ptr<KrylovFactor> lu;
  for (double w : omega_ratios) {
    const std::complex<double> gamma = gamma_from_omega_ratio(w);
    if (lu) {
      lu->refactor(gamma);
    } else {
      lu = std::make_unique<KrylovFactor>(factor(gamma));
    }
    const KrylovSummary s = lu->solve(f, x);
    if (summaries != nullptr) summaries->push_back(s);
    out.push_back(make_response(model_, *waves_, w, x));
  }
  return out;
}

ForcedResponse KrylovSolver::truncated_response(const WakeExcitation& excitation,
                                                double omega_ratio,
                                                double* relative_residual) const {
  const std::complex<double> gamma = gamma_from_omega_ratio(omega_ratio);
  const Eigen::VectorXcd f = -model_.wake_force(excitation);
  const Eigen::VectorXcd x = factor(gamma).solve_truncated(f);
  if (relative_residual != nullptr) {
    Eigen::VectorXcd zx(x.size());
    model_.apply(gamma, x, zx);
    *relative_residual = (zx - f).norm() / f.norm();
  }
  return make_response(model_, *waves_, omega_ratio, x);
}

}  // namespace bladerow
