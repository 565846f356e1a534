#pragma once
// Internal: ARPACK-NG's complex implicitly restarted Arnoldi (znaupd/zneupd) in shift-invert
// mode (mode 3, bmat = 'I', which = 'LM'): the nev eigenvalues of H nearest sigma, from the
// largest-magnitude eigenvalues 1/(gamma - sigma) of OP = (H - sigma I)^{-1}, given only
// y = OP x. ARPACK keeps state in Fortran SAVE variables, so calls are serialised by a mutex;
// its own BLAS / LAPACK calls (inside znaupd / zneupd, not the operator) also hold
// lapack_lock() (linalg/lapack.hpp).
#include <Eigen/Core>
#include <complex>
#include <functional>

namespace bladerow::detail {

struct ArpackResult {
  Eigen::VectorXcd values;   ///< converged eigenvalues gamma of H (not sorted)
  Eigen::MatrixXcd vectors;  ///< matching unit Ritz vectors (columns)
  int restarts = 0;          ///< Arnoldi update iterations (iparam(3) on return)
  int operator_applications = 0;
  int info = 0;  ///< znaupd's info (0 normal, 1 maximum restarts reached)
};

/// n > nev + 1; nev < ncv <= n with ncv >= nev + 2. `start` (length n) the initial residual.
ArpackResult arpack_shift_invert(
    int n, int nev, int ncv, std::complex<double> sigma,
    const std::function<void(const std::complex<double>* x, std::complex<double>* y)>& op,
    const Eigen::VectorXcd& start, double tolerance, int max_restarts);

}  // namespace bladerow::detail
