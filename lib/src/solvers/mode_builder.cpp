#include "solvers/mode_builder.hpp"

#include <algorithm>
#include <stdexcept>

namespace bladerow::detail {

std::complex<double> mode_normalisation(const Eigen::MatrixXcd& blades) {
  double max_abs = 0.0;
  for (Eigen::Index s = 0; s < blades.rows(); ++s) {
    for (Eigen::Index j = 0; j < blades.cols(); ++j)
      max_abs = std::max(max_abs, std::abs(blades(s, j)));
  }
  if (!(max_abs > 0.0)) throw std::runtime_error("mode_normalisation: zero eigenvector");
  for (Eigen::Index s = 0; s < blades.rows(); ++s) {
    for (Eigen::Index j = 0; j < blades.cols(); ++j) {
      const std::complex<double> z = blades(s, j);
      if (std::abs(z) >= (1.0 - 1e-9) * max_abs) return std::conj(z) / (std::abs(z) * max_abs);
    }
  }
  return 1.0 / max_abs;  // not reached
}

Eigenmode make_eigenmode(std::complex<double> gamma, Eigen::MatrixXcd blades,
                         Eigen::MatrixXcd waves) {
  const std::complex<double> c = mode_normalisation(blades);
  Eigenmode mode;
  mode.gamma = gamma;
  mode.frequency = frequency_from_gamma(gamma);
  mode.blades = c * blades;
  mode.waves = c * waves;
  mode.wave_content = mode.waves.rowwise().norm();
  Eigen::Index r = 0;
  mode.wave_content.maxCoeff(&r);
  mode.dominant_r = static_cast<int>(r);
  return mode;
}

void sort_least_stable_first(std::vector<Eigenmode>& modes) {
  std::stable_sort(modes.begin(), modes.end(), [](const Eigenmode& x, const Eigenmode& y) {
    if (x.frequency.mu_bar != y.frequency.mu_bar) return x.frequency.mu_bar > y.frequency.mu_bar;
    return x.frequency.nu_bar > y.frequency.nu_bar;
  });
}

}  // namespace bladerow::detail
