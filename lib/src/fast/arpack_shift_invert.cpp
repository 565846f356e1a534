#include "fast/arpack_shift_invert.hpp"

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "linalg/lapack.hpp"

// ARPACK-NG's ISO-C-binding entry points (arpack/arpack.h), declared here with
// std::complex<double>, which has the layout of C's double _Complex (both passed as two SSE
// eightbytes by value on x86-64 SysV), so that no C99 _Complex type enters C++ code.
extern "C" {
void znaupd_c(int* ido, const char* bmat, int n, const char* which, int nev, double tol,
              std::complex<double>* resid, int ncv, std::complex<double>* v, int ldv, int* iparam,
              int* ipntr, std::complex<double>* workd, std::complex<double>* workl, int lworkl,
              double* rwork, int* info);
void zneupd_c(int rvec, const char* howmny, const int* select, std::complex<double>* d,
              std::complex<double>* z, int ldz, std::complex<double> sigma,
              std::complex<double>* workev, const char* bmat, int n, const char* which, int nev,
              double tol, std::complex<double>* resid, int ncv, std::complex<double>* v, int ldv,
              int* iparam, int* ipntr, std::complex<double>* workd, std::complex<double>* workl,
              int lworkl, double* rwork, int* info);
}

namespace bladerow::detail {

namespace {
std::mutex& arpack_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

ArpackResult arpack_shift_invert(
    int n, int nev, int ncv, std::complex<double> sigma,
    const std::function<void(const std::complex<double>* x, std::complex<double>* y)>& op,
    const Eigen::VectorXcd& start, double tolerance, int max_restarts) {
  if (!(nev >= 1 && ncv >= nev + 2 && ncv <= n)) {
    throw std::invalid_argument(
        "arpack_shift_invert: need 1 <= nev, nev + 2 <= ncv <= n (got n = " + std::to_string(n) +
        ", nev = " + std::to_string(nev) + ", ncv = " + std::to_string(ncv) + ")");
  }
  using cd = std::complex<double>;
  std::lock_guard<std::mutex> lock(arpack_mutex());
  int ido = 0, info = 1;  // info = 1: use `start` as the initial residual
  std::vector<cd> resid(start.data(), start.data() + n);
  std::vector<cd> v(static_cast<std::size_t>(n) * ncv);
  std::vector<cd> workd(3 * static_cast<std::size_t>(n));
  const int lworkl = 3 * ncv * ncv + 5 * ncv;
  std::vector<cd> workl(static_cast<std::size_t>(lworkl));
  std::vector<double> rwork(static_cast<std::size_t>(ncv));
  int iparam[11] = {0};
  int ipntr[14] = {0};
  iparam[0] = 1;             // exact shifts
  iparam[2] = max_restarts;  // maximum Arnoldi update iterations
  iparam[3] = 1;             // block size
  iparam[6] = 3;             // shift-invert mode
  ArpackResult out;
  for (;;) {
    {
      const auto blas = lapack_lock();  // ARPACK calls BLAS / LAPACK (OpenBLAS, lapack.hpp)
      znaupd_c(&ido, "I", n, "LM", nev, tolerance, resid.data(), ncv, v.data(), n, iparam, ipntr,
               workd.data(), workl.data(), lworkl, rwork.data(), &info);
    }
    if (ido == -1 || ido == 1) {
      op(workd.data() + ipntr[0] - 1, workd.data() + ipntr[1] - 1);
      ++out.operator_applications;
      continue;
    }
    break;
  }
  if (info < 0) {
    throw std::runtime_error("ARPACK znaupd failed with info = " + std::to_string(info));
  }
  out.info = info;
  out.restarts = iparam[2];
  // info = 1 (maximum restarts) with no Ritz value converged: nothing to extract (zneupd would
  // fail with info = -14); the caller sees fewer values than asked and reports it.
  if (iparam[4] == 0) return out;
  std::vector<int> select(static_cast<std::size_t>(ncv), 1);
  std::vector<cd> d(static_cast<std::size_t>(nev) + 1);
  std::vector<cd> z(static_cast<std::size_t>(n) * nev);
  std::vector<cd> workev(2 * static_cast<std::size_t>(ncv));
  int info_e = 0;
  {
    const auto blas = lapack_lock();
    zneupd_c(1, "A", select.data(), d.data(), z.data(), n, sigma, workev.data(), "I", n, "LM", nev,
             tolerance, resid.data(), ncv, v.data(), n, iparam, ipntr, workd.data(), workl.data(),
             lworkl, rwork.data(), &info_e);
  }
  if (info_e == -14) return out;  // no Ritz value accurate enough (as above)
  if (info_e != 0) {
    throw std::runtime_error("ARPACK zneupd failed with info = " + std::to_string(info_e));
  }
  const int nconv = iparam[4];
  out.values.resize(nconv);
  out.vectors.resize(n, nconv);
  for (int j = 0; j < nconv; ++j) {
    out.values(j) = d[j];
    out.vectors.col(j) =
        Eigen::Map<const Eigen::VectorXcd>(z.data() + static_cast<std::size_t>(j) * n, n);
  }
  return out;
}

}  // namespace bladerow::detail
