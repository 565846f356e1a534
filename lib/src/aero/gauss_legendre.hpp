#pragma once
// detail: Gauss-Legendre quadrature rules on [-1, 1], cached per order (thread-safe).
#include <vector>

namespace bladerow::detail {

struct QuadratureRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};

/// n-point Gauss-Legendre rule on [-1, 1] (Newton on P_n from Chebyshev initial guesses).
const QuadratureRule& gauss_legendre(int n);

}  // namespace bladerow::detail
