#include "bladerow/operators/block_circulant_dense.hpp"

#include <stdexcept>
#include <string>

#include "bladerow/operators/dft_matrix.hpp"

namespace bladerow {

namespace {
Eigen::Index check_symbol(const std::vector<Eigen::MatrixXcd>& symbol) {
  if (symbol.empty()) throw std::invalid_argument("block-circulant symbol must not be empty");
  const Eigen::Index d = symbol.front().rows();
  for (std::size_t r = 0; r < symbol.size(); ++r) {
    if (symbol[r].rows() != d || symbol[r].cols() != d || d == 0) {
      throw std::invalid_argument("block-circulant symbol: block " + std::to_string(r) +
                                  " is not " + std::to_string(d) + " x " + std::to_string(d));
    }
  }
  return d;
}
}  // namespace

std::vector<Eigen::MatrixXcd> block_circulant_columns(const std::vector<Eigen::MatrixXcd>& symbol) {
  const Eigen::Index d = check_symbol(symbol);
  const int n = static_cast<int>(symbol.size());
  std::vector<Eigen::MatrixXcd> c(symbol.size(), Eigen::MatrixXcd::Zero(d, d));
  for (int m = 0; m < n; ++m) {
    for (int r = 0; r < n; ++r) c[m] += symbol[r] * dft_phase(r, m, n);
    c[m] /= static_cast<double>(n);
  }
  return c;
}

Eigen::MatrixXcd dense_block_circulant(const std::vector<Eigen::MatrixXcd>& symbol) {
  const std::vector<Eigen::MatrixXcd> c = block_circulant_columns(symbol);
  const Eigen::Index d = c.front().rows();
  const int n = static_cast<int>(c.size());
  Eigen::MatrixXcd out(n * d, n * d);
  for (int s = 0; s < n; ++s) {
    for (int t = 0; t < n; ++t) out.block(s * d, t * d, d, d) = c[((s - t) % n + n) % n];
  }
  return out;
}

std::vector<Eigen::MatrixXcd> block_circulant_symbol(const Eigen::MatrixXcd& matrix, int dofs) {
  if (dofs < 1 || matrix.rows() != matrix.cols() || matrix.rows() % dofs != 0 ||
      matrix.rows() == 0) {
    throw std::invalid_argument(
        "block_circulant_symbol: matrix must be square with a size that "
        "is a positive multiple of dofs");
  }
  const int n = static_cast<int>(matrix.rows() / dofs);
  std::vector<Eigen::MatrixXcd> symbol(static_cast<std::size_t>(n),
                                       Eigen::MatrixXcd::Zero(dofs, dofs));
  for (int r = 0; r < n; ++r) {
    for (int m = 0; m < n; ++m) {
      symbol[r] += matrix.block(m * dofs, 0, dofs, dofs) * dft_phase(-r, m, n);
    }
  }
  return symbol;
}

}  // namespace bladerow
