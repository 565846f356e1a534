#pragma once
// Internal: the one place FFTW is used. Batched complex DFTs of `howmany` interleaved
// sequences of length n (element j of sequence k at index j * howmany + k, i.e. the
// blade-major stacking (h_0, alpha_0, h_1, alpha_1, ...) with howmany = d):
//   forward:  out_r = sum_s in_s e^{-2 pi i r s / n}     (FFTW_FORWARD, unscaled)
//   backward: out_s = sum_r in_r e^{+2 pi i r s / n}     (FFTW_BACKWARD, unscaled)
// Plans are made once per engine (FFTW_ESTIMATE or FFTW_MEASURE, always FFTW_UNALIGNED so the
// new-array execute interface accepts any buffer), under a process-wide mutex because the
// FFTW planner is not thread-safe; executing a plan is (FFTW manual, sec. 5.4), so one engine
// may serve several threads as long as each passes its own buffers. Input is preserved
// (out-of-place complex transforms).
#include <complex>
#include <memory>

namespace bladerow::detail {

enum class FftRigour { Estimate, Measure };

/// Interleaved: element j of sequence k at j * howmany + k (out-of-place transforms).
/// Split: sequence k contiguous at [k n, (k+1) n) (in-place transforms: in == out required),
/// which FFTW runs markedly faster for large n than the strided interleaved layout.
enum class FftLayout { Interleaved, Split };

class FftEngine {
 public:
  FftEngine(int n, int howmany, FftRigour rigour = FftRigour::Estimate,
            FftLayout layout = FftLayout::Interleaved);
  ~FftEngine();
  FftEngine(const FftEngine&) = delete;
  FftEngine& operator=(const FftEngine&) = delete;

  int size() const { return n_; }
  int howmany() const { return howmany_; }
  FftLayout layout() const { return layout_; }
  /// in, out: n * howmany values each; distinct arrays (Interleaved) or the same (Split).
  void forward(const std::complex<double>* in, std::complex<double>* out) const;
  void backward(const std::complex<double>* in, std::complex<double>* out) const;

 private:
  struct Plans;
  int n_;
  int howmany_;
  FftLayout layout_;
  std::unique_ptr<Plans> plans_;
};

}  // namespace bladerow::detail
