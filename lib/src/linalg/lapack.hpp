#pragma once
// Internal: the LAPACK / BLAS routines bladerow calls, from OpenBLAS (a PRIVATE dependency,
// cmake/bladerowDependencies.cmake), declared with the Fortran-77 calling convention as
// gfortran compiles them: every argument by address, COMPLEX*16 as std::complex<double> (the
// same layout), LOGICAL as int, and one hidden std::size_t length per CHARACTER argument after
// the declared ones (gfortran >= 8). Matrices column-major, leading dimensions in elements, as
// Eigen::MatrixXcd stores them. Only lib/src/linalg/*.cpp include this header; everything else
// goes through dense_eigen.hpp / complex_schur.hpp / dense_product.hpp.
#include <complex>
#include <cstddef>
#include <mutex>
#include <stdexcept>
#include <string>

extern "C" {
// All eigenvalues, optionally left / right eigenvectors (balancing, Hessenberg, QR, ztrevc3).
void zgeev_(const char* jobvl, const char* jobvr, const int* n, std::complex<double>* a,
            const int* lda, std::complex<double>* w, std::complex<double>* vl, const int* ldvl,
            std::complex<double>* vr, const int* ldvr, std::complex<double>* work, const int* lwork,
            double* rwork, int* info, std::size_t jobvl_len, std::size_t jobvr_len);
// Complex Schur form A = Z T Z^H (permutation balancing only, so Z stays unitary).
void zgees_(const char* jobvs, const char* sort, int (*select)(const std::complex<double>*),
            const int* n, std::complex<double>* a, const int* lda, int* sdim,
            std::complex<double>* w, std::complex<double>* vs, const int* ldvs,
            std::complex<double>* work, const int* lwork, double* rwork, int* bwork, int* info,
            std::size_t jobvs_len, std::size_t sort_len);
// C = alpha op(A) op(B) + beta C.
void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
            const std::complex<double>* b, const int* ldb, const std::complex<double>* beta,
            std::complex<double>* c, const int* ldc, std::size_t transa_len,
            std::size_t transb_len);
}

namespace bladerow::detail {

/// OpenBLAS's serial build is not documented to be reentrant (it is only with USE_LOCKING), and
/// the library may run its own threads: every call into it holds this lock (ARPACK's calls too,
/// arpack_shift_invert.cpp). Held only for the duration of one LAPACK / BLAS call.
std::unique_lock<std::mutex> lapack_lock();

/// A LAPACK routine that returned info != 0. info < 0: argument -info was illegal (a bug in
/// bladerow, never the user's data); info > 0: the routine's own failure (for the QR
/// iteration: eigenvalues did not converge). Derives from std::runtime_error, which the Eigen
/// paths throw for the same failures.
class LapackError : public std::runtime_error {
 public:
  LapackError(const std::string& caller, const std::string& routine, int info,
              const std::string& meaning);
  const std::string& routine() const { return routine_; }
  int info() const { return info_; }

 private:
  std::string routine_;
  int info_;
};

/// Throws LapackError(caller, routine, info, meaning) unless info == 0; `meaning` explains
/// info > 0 for that routine.
void check_lapack_info(const std::string& caller, const std::string& routine, int info,
                       const std::string& meaning);

/// The matrix dimension as LAPACK's int (std::invalid_argument beyond 46340, where n^2, the
/// workspace sizes, would overflow it).
int lapack_dimension(const std::string& caller, long long n);

}  // namespace bladerow::detail
