#include "bladerow/fast/krylov_solver.hpp"

#include <algorithm>
#include <exception>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>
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
  if (threads < 1) {
    throw std::invalid_argument("KrylovOptions: threads must be >= 1 (got " +
                                std::to_string(threads) + ")");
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
  const std::size_t count = omega_ratios.size();
  std::vector<ForcedResponse> out(count);
  std::vector<KrylovSummary> stats(count);
  // One chunk [begin, end): its own factor, warm starts from the chunk's previous frequency.
  const auto run = [&](std::size_t begin, std::size_t end) {
    Eigen::VectorXcd x;
    std::unique_ptr<KrylovFactor> lu;
    for (std::size_t i = begin; i < end; ++i) {
      const std::complex<double> gamma = gamma_from_omega_ratio(omega_ratios[i]);
      if (lu) {
        lu->refactor(gamma);
      } else {
        lu = std::make_unique<KrylovFactor>(factor(gamma));
      }
      stats[i] = lu->solve(f, x);
      out[i] = make_response(model_, *waves_, omega_ratios[i], x);
    }
  };
  const std::size_t chunks = std::min<std::size_t>(static_cast<std::size_t>(options_.threads),
                                                   std::max<std::size_t>(count, 1));
  if (chunks <= 1) {
    run(0, count);
  } else {
    // Products, FFTs and KLU solves are safe from several threads with distinct factors and
    // buffers (block_circulant.hpp, fast/fft_engine.hpp; each KLU factor has its own common).
    std::vector<std::exception_ptr> errors(chunks);
    std::vector<std::thread> pool;
    for (std::size_t c = 1; c < chunks; ++c) {
      pool.emplace_back([&, c] {
        try {
          run(c * count / chunks, (c + 1) * count / chunks);
        } catch (...) {
          errors[c] = std::current_exception();
        }
      });
    }
    try {
      run(0, count / chunks);
    } catch (...) {
      errors[0] = std::current_exception();
    }
    for (auto& t : pool) t.join();
    for (const auto& e : errors) {
      if (e) std::rethrow_exception(e);
    }
  }
  if (summaries != nullptr) *summaries = std::move(stats);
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
