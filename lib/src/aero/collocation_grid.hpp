#pragma once
// detail: the chordwise collocation grid and the isolated steady operator in nodal form.
//
// theta_j = (j + 1/2) pi / M, x_j = -cos(theta_j) (j = 0..M-1), the Chebyshev (DCT-II) points.
// Unknowns are the nodal values q_j = p(theta_j) sin(theta_j) of the pressure jump p: a cosine
// polynomial of degree <= M that vanishes at theta = pi (the Kutta condition at the trailing
// edge), spanned by the Glauert basis  1 + cos(theta)  and  sin(l theta) sin(theta), l = 1..M-1.
// The midpoint rule in theta on these nodes is exact for cosine polynomials of degree < 2M, so
//   int p dx = (pi/M) sum q_j,   int p x dx = (pi/M) sum q_j x_j   exactly.
#include <Eigen/Dense>

namespace bladerow::detail {

struct CollocationGrid {
  int M = 0;
  Eigen::VectorXd theta, x;
  /// T(q, l): Glauert basis function l times sin(theta), at node q (nodal <- Glauert).
  Eigen::MatrixXd glauert_to_nodal;
  /// Steady isolated operator, nodal -> induced normal velocity at the nodes:
  ///   v = -c_0/2 + sum_l (c_l/2) cos(l theta) for Glauert coefficients c (Glauert's integrals).
  Eigen::MatrixXd isolated_steady;
  /// LU of glauert_to_nodal^T: turns a functional on the Glauert basis into nodal weights.
  Eigen::PartialPivLU<Eigen::MatrixXd> transposed_lu;
};

/// Cached (thread-safe) grid of M points, 4 <= M <= 512.
const CollocationGrid& collocation_grid(int M);

}  // namespace bladerow::detail
