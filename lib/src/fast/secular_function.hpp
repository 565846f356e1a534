#pragma once
// Internal: the secular function of eigen_secular (bladerow/fast/secular_eigen.hpp) at one
// gamma, for a row of N blades with m mistuned ones (Z = T + P dZ P^T, woodbury_solver.hpp):
//   S(gamma) = I + dZ G,  G = P^T T^{-1} P,
//   S' = -dK G + dZ G',  G' = P^T T^{-1} K_0 T^{-1} P,
//   p'/p = sum_k 1 / (gamma - lambda_k) - sum_deflated count / (gamma - lambda) + trace(S^{-1} S').
// G and G' are read off the symbols of T^{-1} and T^{-1} K_0 T^{-1} at the distinct blade
// differences s_i - s_j of the mistuned set only: by direct sums, or by one backward FFT when
// there are more than about 2 log2 N of them.
#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

#include "bladerow/fast/woodbury_solver.hpp"
#include "fast/block_kernels.hpp"
#include "fast/fft_engine.hpp"

namespace bladerow::detail {

// The secular function's pieces at one gamma. `ws` must outlive it.
class SecularFunction {
 public:
  /// poles: the N d tuned eigenvalues lambda_k; deflated: the persisting ones (count each).
  SecularFunction(const WoodburySolver& ws, std::vector<cd> poles,
                  std::vector<std::pair<cd, int>> defl);

  // p'/p at gamma (deflated); false if T(gamma) is exactly singular there.
  bool log_derivative(cd gamma, cd* out);

  // S(gamma) (after evaluate).
  const Eigen::MatrixXcd& s() const { return s_; }

  bool evaluate(cd gamma);

 private:
  // out[k] = (1/N) sum_r sym_r e^{i beta_r diffs_[k]} for every distinct difference.
  void green_at_differences(const std::vector<cd>& sym, std::vector<cd>& out);

  const WoodburySolver& ws_;
  int n_, d_, m_;
  std::vector<cd> poles_;
  std::vector<std::pair<cd, int>> deflated_;
  std::vector<int> diffs_;
  std::vector<int> diff_index_;
  bool use_fft_ = false;
  std::unique_ptr<FftEngine> fft_;
  std::vector<cd> twiddle_, tinv_, dtinv_, g_, dg_, full_;
  Eigen::MatrixXcd s_, ds_;
};

}  // namespace bladerow::detail
