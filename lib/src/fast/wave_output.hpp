#pragma once
// Internal: writing solver output in the shapes of solvers/forced_response.hpp and
// solvers/eigenmode.hpp (N x 2 blade and wave amplitudes, a dropped DOF zero).
#include <Eigen/Core>
#include <complex>
#include <memory>

#include "bladerow/structure/dof_model.hpp"

namespace bladerow::detail {

class FftEngine;

/// N x 2 blade amplitudes of the pure wave r with amplitude y (d values): y e^{i beta_r s}.
Eigen::MatrixXcd wave_blades(const Eigen::VectorXcd& y, int r, int n, DofModel dof);
/// N x 2 wave amplitudes with only row r non-zero (= y).
Eigen::MatrixXcd single_wave(const Eigen::VectorXcd& y, int r, int n, DofModel dof);
/// y scaled so that max |y_j| = 1 and the first entry within 1e-9 of it is real positive.
Eigen::VectorXcd normalise_like_mode(const Eigen::VectorXcd& y);
/// Travelling-wave amplitudes Y = E^{-1} X of a blade-major vector x (N d) by FFT, as N x 2.
Eigen::MatrixXcd waves_of(const Eigen::VectorXcd& x, int n, DofModel dof);

/// The same with the FFT plan made once (for sweeps): Y_r = (1/N) sum_s X_s e^{-i beta_r s}.
class WaveTransform {
 public:
  WaveTransform(int n, DofModel dof);
  ~WaveTransform();
  WaveTransform(const WaveTransform&) = delete;
  WaveTransform& operator=(const WaveTransform&) = delete;
  Eigen::MatrixXcd waves(const Eigen::VectorXcd& x) const;

 private:
  int n_;
  DofModel dof_;
  std::unique_ptr<FftEngine> engine_;
};

}  // namespace bladerow::detail
