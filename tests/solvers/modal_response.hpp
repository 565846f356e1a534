#pragma once
// Modal superposition at fixed k, for fast frequency sweeps in the tests:
//   (P - gamma I)^{-1} b = V (Lambda - gamma I)^{-1} V^{-1} b,   X = E V (...)
// exact because P (eq. 11) does not depend on omega at fixed k (the k-method). O(n^2) per
// frequency after one eigen-decomposition instead of one LU each. Results are always confirmed
// against the dense LU solve (test_rotor12_paper.cpp).
#include <Eigen/Eigenvalues>

#include "bladerow/solvers/e_matrix_system.hpp"
#include "bladerow/structure/dof_model.hpp"

namespace bladerow::test {

class ModalResponse {
 public:
  ModalResponse(const BladeRow& row, const AeroTable& table, int engine_order) : dof_(row.dof) {
    const EMatrixSystem sys = assemble_e_matrix(row, table);
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eig(sys.P);
    blade_modes_ = sys.E * eig.eigenvectors();
    lambda_ = eig.eigenvalues();
    weights_ = eig.eigenvectors().partialPivLu().solve(sys.wake_rhs.col(engine_order));
  }

  /// N x 2 blade amplitudes (h/b, alpha) at omega/omega0 = w, unit w/V.
  Eigen::MatrixXcd operator()(double w) const {
    const Eigen::VectorXcd x =
        blade_modes_ * (weights_.array() / (lambda_.array() - 1.0 / (w * w))).matrix();
    const int d = dofs_per_blade(dof_);
    Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(x.size() / d, 2);
    for (Eigen::Index s = 0; s < out.rows(); ++s) {
      for (int j = 0; j < d; ++j) out(s, full_dof_index(dof_, j)) = x(s * d + j);
    }
    return out;
  }

 private:
  DofModel dof_;
  Eigen::MatrixXcd blade_modes_;
  Eigen::VectorXcd lambda_, weights_;
};

}  // namespace bladerow::test
