#include "fast/tuned_green.hpp"

#include <limits>
#include <sstream>

#include "bladerow/operators/singular_system_error.hpp"
#include "fast/block_kernels.hpp"

namespace bladerow::detail {

GreenPlans::GreenPlans(int n, int d)
    : vector(std::make_shared<const FftEngine>(n, d)),
      blocks(std::make_shared<const FftEngine>(n, d * d)) {}

TunedGreen::TunedGreen(const TunedSymbol& tuned, const GreenPlans& plans)
    : tuned_(&tuned),
      plans_(&plans),
      n_(tuned.blades()),
      d_(tuned.dofs()),
      inverse_(static_cast<std::size_t>(n_) * d_ * d_),
      green_(inverse_.size()) {}

void TunedGreen::evaluate(std::complex<double> gamma, bool green) {
  const std::vector<cd> t = tuned_->impedance_flat(gamma);
  const double rcond = invert_blocks(n_, d_, t.data(), 0.0, inverse_.data());
  if (!(rcond > static_cast<double>(n_) * d_ * std::numeric_limits<double>::epsilon())) {
    std::ostringstream os;
    os.precision(17);
    os << "singular system: the tuned part T(gamma) of the Woodbury solver is singular to "
          "working precision at gamma = "
       << gamma.real() << (gamma.imag() < 0 ? " - " : " + ") << std::abs(gamma.imag())
       << "i (a tuned resonance without damping): use the Krylov or dense solver there";
    throw SingularSystemError(os.str());
  }
  if (!green) return;
  plans_->blocks->backward(inverse_.data(), green_.data());  // sum_r Tinv_r e^{+i beta_r m}
  const double inv_n = 1.0 / static_cast<double>(n_);
  for (cd& z : green_) z *= inv_n;
}

void TunedGreen::apply_inverse(const std::complex<double>* x, std::complex<double>* y) const {
  std::vector<cd> work(static_cast<std::size_t>(n_) * d_);
  plans_->vector->forward(x, work.data());
  multiply_blocks(n_, d_, inverse_.data(), work.data());
  plans_->vector->backward(work.data(), y);
  const double inv_n = 1.0 / static_cast<double>(n_);
  for (std::size_t i = 0; i < work.size(); ++i) y[i] *= inv_n;
}

}  // namespace bladerow::detail
