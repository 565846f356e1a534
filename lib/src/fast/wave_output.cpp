#include "fast/wave_output.hpp"

#include <algorithm>
#include <stdexcept>

#include "bladerow/operators/dft_matrix.hpp"
#include "fast/fft_engine.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow::detail {

Eigen::MatrixXcd wave_blades(const Eigen::VectorXcd& y, int r, int n, DofModel dof) {
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(n, 2);
  const int d = dofs_per_blade(dof);
  for (int s = 0; s < n; ++s) {
    const std::complex<double> phase = dft_phase(s, r, n);
    for (int j = 0; j < d; ++j) out(s, full_dof_index(dof, j)) = y(j) * phase;
  }
  return out;
}

Eigen::MatrixXcd single_wave(const Eigen::VectorXcd& y, int r, int n, DofModel dof) {
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(n, 2);
  for (int j = 0; j < dofs_per_blade(dof); ++j) out(r, full_dof_index(dof, j)) = y(j);
  return out;
}

Eigen::VectorXcd normalise_like_mode(const Eigen::VectorXcd& y) {
  const double max_abs = y.cwiseAbs().maxCoeff();
  if (!(max_abs > 0.0)) throw std::runtime_error("normalise_like_mode: zero vector");
  for (Eigen::Index j = 0; j < y.size(); ++j) {
    if (std::abs(y(j)) >= (1.0 - 1e-9) * max_abs) {
      return y * (std::conj(y(j)) / (std::abs(y(j)) * max_abs));
    }
  }
  return y / max_abs;
}

Eigen::MatrixXcd waves_of(const Eigen::VectorXcd& x, int n, DofModel dof) {
  // Y_r = (1/N) sum_s X_s e^{-i beta_r s} (dft_matrix.hpp): a forward DFT over the blades.
  const int d = dofs_per_blade(dof);
  const FftEngine engine(n, d);
  Eigen::VectorXcd y(x.size());
  engine.forward(x.data(), y.data());
  y /= static_cast<double>(n);
  return unstack(y, n, dof);
}

}  // namespace bladerow::detail

namespace bladerow::detail {

WaveTransform::WaveTransform(int n, DofModel dof)
    : n_(n), dof_(dof), engine_(std::make_unique<FftEngine>(n, dofs_per_blade(dof))) {}

WaveTransform::~WaveTransform() = default;

Eigen::MatrixXcd WaveTransform::waves(const Eigen::VectorXcd& x) const {
  Eigen::VectorXcd y(x.size());
  engine_->forward(x.data(), y.data());
  y /= static_cast<double>(n_);
  return unstack(y, n_, dof_);
}

}  // namespace bladerow::detail
