#include "bladerow/operators/dft_matrix.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bladerow {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;

void check_sizes(const char* where, int blades, int dofs) {
  if (blades < 1 || dofs < 1) {
    throw std::invalid_argument(std::string(where) + ": blades and dofs must be >= 1 (got " +
                                std::to_string(blades) + ", " + std::to_string(dofs) + ")");
  }
}
}  // namespace

std::complex<double> dft_phase(long long s, long long r, int blades) {
  if (blades < 1) throw std::invalid_argument("dft_phase: blades must be >= 1");
  long long m = (s * r) % blades;
  if (m < 0) m += blades;
  return std::polar(1.0, kTwoPi * static_cast<double>(m) / static_cast<double>(blades));
}

Eigen::MatrixXcd dft_matrix(int blades, int dofs) {
  check_sizes("dft_matrix", blades, dofs);
  Eigen::MatrixXcd e = Eigen::MatrixXcd::Zero(blades * dofs, blades * dofs);
  for (int s = 0; s < blades; ++s) {
    for (int r = 0; r < blades; ++r) {
      const std::complex<double> phase = dft_phase(s, r, blades);  // E(s, r), eq. (4)
      for (int j = 0; j < dofs; ++j) e(s * dofs + j, r * dofs + j) = phase;
    }
  }
  return e;
}

Eigen::MatrixXcd dft_matrix_inverse(int blades, int dofs) {
  check_sizes("dft_matrix_inverse", blades, dofs);
  return dft_matrix(blades, dofs).adjoint() / static_cast<double>(blades);
}

}  // namespace bladerow
