#pragma once
// Internal: the tuned part's inverse at one gamma, T(gamma)^{-1}, by its symbol and by its
// "Green's function" blocks (the blade-space columns of T^{-1}):
//   Tinv_r = T_r(gamma)^{-1},   g_m = (1/N) sum_r Tinv_r e^{+i beta_r m},  m = 0 .. N-1,
// so block (s, t) of T^{-1} is g_{(s - t) mod N} (operators/block_circulant_dense.hpp), and
// U^T T^{-1} U for a blade selection U is read off the g_m. One backward FFT of the d^2 entry
// sequences gives every g_m: O(d^2 N log N).
#include <complex>
#include <memory>
#include <vector>

#include "bladerow/fast/tuned_symbol.hpp"
#include "fast/fft_engine.hpp"

namespace bladerow::detail {

/// The FFT plans of a TunedGreen (made once per solver, shared by per-call workspaces).
struct GreenPlans {
  GreenPlans(int n, int d);
  std::shared_ptr<const FftEngine> vector;  ///< d interleaved sequences
  std::shared_ptr<const FftEngine> blocks;  ///< d^2 interleaved sequences
};

/// A per-call workspace (O(N d^2) memory); `tuned` and `plans` must outlive it.
class TunedGreen {
 public:
  TunedGreen(const TunedSymbol& tuned, const GreenPlans& plans);

  /// Tinv_r at gamma (throws SingularSystemError when some T_r(gamma) is singular to working
  /// precision); with `green`, also every g_m.
  void evaluate(std::complex<double> gamma, bool green);

  int blades() const { return n_; }
  int dofs() const { return d_; }
  const std::complex<double>* inverse(int r) const {
    return inverse_.data() + static_cast<std::size_t>(r) * d_ * d_;
  }
  const std::complex<double>* green(int m) const {
    return green_.data() + static_cast<std::size_t>(((m % n_) + n_) % n_) * d_ * d_;
  }
  /// y = T^{-1} x by FFT (x, y: N d, distinct).
  void apply_inverse(const std::complex<double>* x, std::complex<double>* y) const;
  /// The forward/backward engine over d interleaved sequences.
  const FftEngine& vector_fft() const { return *plans_->vector; }

 private:
  const TunedSymbol* tuned_;
  const GreenPlans* plans_;
  int n_, d_;
  std::vector<std::complex<double>> inverse_;
  std::vector<std::complex<double>> green_;
};

}  // namespace bladerow::detail
