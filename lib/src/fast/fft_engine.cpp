#include "fast/fft_engine.hpp"

#include <fftw3.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace bladerow::detail {

namespace {
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

struct FftEngine::Plans {
  fftw_plan forward = nullptr;
  fftw_plan backward = nullptr;
};

FftEngine::FftEngine(int n, int howmany, FftRigour rigour, FftLayout layout)
    : n_(n), howmany_(howmany), layout_(layout), plans_(std::make_unique<Plans>()) {
  if (n < 1 || howmany < 1) {
    throw std::invalid_argument("FftEngine: n and howmany must be >= 1 (got " + std::to_string(n) +
                                ", " + std::to_string(howmany) + ")");
  }
  const unsigned flags =
      FFTW_UNALIGNED | (rigour == FftRigour::Measure ? FFTW_MEASURE : FFTW_ESTIMATE);
  // Scratch arrays for planning only (FFTW_MEASURE overwrites them).
  std::vector<std::complex<double>> a(static_cast<std::size_t>(n) * howmany);
  std::vector<std::complex<double>> b(a.size());
  auto* pa = reinterpret_cast<fftw_complex*>(a.data());
  auto* pb = reinterpret_cast<fftw_complex*>(b.data());
  const int dims[1] = {n};
  std::lock_guard<std::mutex> lock(planner_mutex());
  if (layout == FftLayout::Interleaved) {
    plans_->forward = fftw_plan_many_dft(1, dims, howmany, pa, nullptr, howmany, 1, pb, nullptr,
                                         howmany, 1, FFTW_FORWARD, flags);
    plans_->backward = fftw_plan_many_dft(1, dims, howmany, pa, nullptr, howmany, 1, pb, nullptr,
                                          howmany, 1, FFTW_BACKWARD, flags);
  } else {
    plans_->forward = fftw_plan_many_dft(1, dims, howmany, pa, nullptr, 1, n, pa, nullptr, 1, n,
                                         FFTW_FORWARD, flags);
    plans_->backward = fftw_plan_many_dft(1, dims, howmany, pa, nullptr, 1, n, pa, nullptr, 1, n,
                                          FFTW_BACKWARD, flags);
  }
  if (plans_->forward == nullptr || plans_->backward == nullptr) {
    if (plans_->forward) fftw_destroy_plan(plans_->forward);
    if (plans_->backward) fftw_destroy_plan(plans_->backward);
    throw std::runtime_error("FftEngine: FFTW could not create a plan for n = " +
                             std::to_string(n));
  }
}

FftEngine::~FftEngine() {
  std::lock_guard<std::mutex> lock(planner_mutex());
  fftw_destroy_plan(plans_->forward);
  fftw_destroy_plan(plans_->backward);
}

void FftEngine::forward(const std::complex<double>* in, std::complex<double>* out) const {
  // Out-of-place complex DFTs preserve their input, so the const_cast is safe.
  fftw_execute_dft(plans_->forward,
                   reinterpret_cast<fftw_complex*>(const_cast<std::complex<double>*>(in)),
                   reinterpret_cast<fftw_complex*>(out));
}

void FftEngine::backward(const std::complex<double>* in, std::complex<double>* out) const {
  fftw_execute_dft(plans_->backward,
                   reinterpret_cast<fftw_complex*>(const_cast<std::complex<double>*>(in)),
                   reinterpret_cast<fftw_complex*>(out));
}

}  // namespace bladerow::detail
