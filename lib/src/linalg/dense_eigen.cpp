#include "linalg/dense_eigen.hpp"

#include <stdexcept>
#include <vector>

#include "linalg/lapack.hpp"

namespace bladerow::detail {

using cd = std::complex<double>;

DenseEigenDecomposition dense_eigen(const Eigen::MatrixXcd& h, EigenvectorSides sides) {
  const char* caller = "dense_eigen";
  if (h.rows() != h.cols()) {
    throw std::invalid_argument("dense_eigen: the matrix must be square (got " +
                                std::to_string(h.rows()) + " x " + std::to_string(h.cols()) + ")");
  }
  if (!h.allFinite()) {
    throw std::invalid_argument("dense_eigen: the matrix has a non-finite entry (NaN or Inf)");
  }
  const int n = lapack_dimension(caller, h.rows());
  DenseEigenDecomposition out;
  out.values.resize(n);
  if (n == 0) return out;
  const bool want_right = sides != EigenvectorSides::None;
  const bool want_left = sides == EigenvectorSides::LeftAndRight;
  const char jobvl = want_left ? 'V' : 'N', jobvr = want_right ? 'V' : 'N';
  if (want_right) out.right.resize(n, n);
  if (want_left) out.left.resize(n, n);
  cd unused_vector(0.0);  // VL / VR when not referenced (leading dimension 1)
  cd* vl = want_left ? out.left.data() : &unused_vector;
  cd* vr = want_right ? out.right.data() : &unused_vector;
  const int ldvl = want_left ? n : 1, ldvr = want_right ? n : 1;
  Eigen::MatrixXcd a = h;  // overwritten by zgeev
  std::vector<double> rwork(2 * static_cast<std::size_t>(n));
  int info = 0, lwork = -1;
  cd optimal(0.0);
  const auto lock = lapack_lock();
  zgeev_(&jobvl, &jobvr, &n, a.data(), &n, out.values.data(), vl, &ldvl, vr, &ldvr, &optimal,
         &lwork, rwork.data(), &info, 1, 1);
  check_lapack_info(caller, "zgeev (workspace query)", info, "");
  lwork = std::max(1, static_cast<int>(optimal.real()));
  std::vector<cd> work(static_cast<std::size_t>(lwork));
  zgeev_(&jobvl, &jobvr, &n, a.data(), &n, out.values.data(), vl, &ldvl, vr, &ldvr, work.data(),
         &lwork, rwork.data(), &info, 1, 1);
  check_lapack_info(caller, "zgeev", info,
                    "the QR iteration did not converge: only eigenvalues info+1 .. n were found, "
                    "no eigenvectors");
  return out;
}

}  // namespace bladerow::detail
