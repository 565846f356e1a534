#pragma once
// Internal: the back-ends behind make_spectral_model (spectral_model.hpp).
#include <memory>

#include "bladerow/fast/least_stable_eigen.hpp"

#include "flutter/spectral_model.hpp"

namespace bladerow::detail {

/// std::out_of_range unless 0 <= group < groups.
void check_group(int group, int groups, const char* where);

/// Periodic row of period P (P | N; P = 1: tuned). The row must have that period.
std::unique_ptr<SpectralModel> make_periodic_model(const BladeRow& row, int period);

/// One group: the dense eigen-solve of H = D + G A_phys (eq. 10').
std::unique_ptr<SpectralModel> make_dense_physical_model(const BladeRow& row);

/// One group: the options.count least stable modes at every k (shift-invert Arnoldi on the
/// FFT operator, least_stable_eigen.hpp), a subset of the spectrum.
std::unique_ptr<SpectralModel> make_least_stable_model(const BladeRow& row,
                                                       const LeastStableOptions& options);

/// One group: every eigenvalue by the secular equation (fast/secular_eigen.hpp) of a row with a
/// few mistuned blades and a common elastic axis; an incomplete solve throws.
std::unique_ptr<SpectralModel> make_secular_model(const BladeRow& row);

/// One group: the modes `strategy.solve` returns (any back-end, e.g. the E-matrix reference).
std::unique_ptr<SpectralModel> make_strategy_model(const BladeRow& row,
                                                   const EigenStrategy& strategy);

}  // namespace bladerow::detail
