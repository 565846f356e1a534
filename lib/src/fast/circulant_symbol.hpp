#pragma once
// Internal: the mean blade's circulant symbol, shared by the circulant shift preconditioner
// (circulant_preconditioner.cpp) and the reduced one (reduced_preconditioner.cpp).
//
// Blade means M_bar = (1/N) sum_s M_s, K_bar = (1/N) sum_s K_s, and with mistuned axes the
// means of the load and motion maps L_s, R_s (identities with a common axis). The symbol of
// wave r at the shift sigma: T_r(sigma) = M_bar + L_bar A_r R_bar - sigma K_bar, A_r the
// aerodynamic operator's da x da symbol (beta_r = 2 pi r / N).
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bladerow/fast/row_impedance.hpp"

namespace bladerow::detail {

/// m mod n in [0, n) (n > 0): the wave or blade index of a circular offset.
inline int circular_index(int m, int n) {
  return ((m % n) + n) % n;
}

/// Throws SingularSystemError "singular system: CirculantPreconditioner: <what> is singular to
/// working precision at sigma = ..." (both shift preconditioners: one shift-solve path).
[[noreturn]] void throw_preconditioner_singular(const std::string& what,
                                                std::complex<double> sigma);

struct BladeMeans {
  Eigen::MatrixXcd m_bar;
  Eigen::VectorXcd k_bar;
  Eigen::MatrixXcd l_bar, r_bar;
};

/// The means above; `axes` false: L_bar = R_bar = I (a common axis).
BladeMeans blade_means(const RowImpedance& model, bool axes);

/// T_r(sigma) for r = 0 .. N-1, each d x d row-major, block r at r d^2.
std::vector<std::complex<double>> circulant_blocks(const RowImpedance& model,
                                                   const BladeMeans& mean,
                                                   std::complex<double> sigma, bool axes);

}  // namespace bladerow::detail
