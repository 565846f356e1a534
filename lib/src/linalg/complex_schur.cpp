#include "linalg/complex_schur.hpp"

#include <stdexcept>
#include <vector>

#include "linalg/lapack.hpp"

namespace bladerow::detail {

using cd = std::complex<double>;

ComplexSchurForm complex_schur(const Eigen::MatrixXcd& h) {
  const char* caller = "complex_schur";
  if (h.rows() != h.cols()) {
    throw std::invalid_argument("complex_schur: the matrix must be square (got " +
                                std::to_string(h.rows()) + " x " + std::to_string(h.cols()) + ")");
  }
  if (!h.allFinite()) {
    throw std::invalid_argument("complex_schur: the matrix has a non-finite entry (NaN or Inf)");
  }
  const int n = lapack_dimension(caller, h.rows());
  ComplexSchurForm out;
  out.t = h;  // overwritten by T
  out.u.resize(n, n);
  if (n == 0) return out;
  Eigen::VectorXcd w(n);
  std::vector<double> rwork(static_cast<std::size_t>(n));
  int bwork = 0;  // not referenced without sorting
  int sdim = 0, info = 0, lwork = -1;
  cd optimal(0.0);
  const char jobvs = 'V', sort = 'N';
  const auto lock = lapack_lock();
  zgees_(&jobvs, &sort, nullptr, &n, out.t.data(), &n, &sdim, w.data(), out.u.data(), &n, &optimal,
         &lwork, rwork.data(), &bwork, &info, 1, 1);
  check_lapack_info(caller, "zgees (workspace query)", info, "");
  lwork = std::max(1, static_cast<int>(optimal.real()));
  std::vector<cd> work(static_cast<std::size_t>(lwork));
  zgees_(&jobvs, &sort, nullptr, &n, out.t.data(), &n, &sdim, w.data(), out.u.data(), &n,
         work.data(), &lwork, rwork.data(), &bwork, &info, 1, 1);
  check_lapack_info(caller, "zgees", info,
                    "the QR iteration did not converge: only eigenvalues info+1 .. n were found, "
                    "no Schur form");
  out.t.triangularView<Eigen::StrictlyLower>().setZero();
  return out;
}

}  // namespace bladerow::detail
