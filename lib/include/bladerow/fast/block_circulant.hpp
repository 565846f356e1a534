#pragma once
// A block-circulant operator stored by its Fourier symbol and applied by FFT (FFTW, private).
//
// Convention (the same as operators/block_circulant_dense.hpp and dft_matrix.hpp): with
// beta_r = 2 pi r / N and d x d blocks, the operator C with symbol {S_r}, r = 0 .. N-1, is
//   C = E blockdiag(S_0, ..., S_{N-1}) E^{-1},   E(s, r) = e^{i beta_r s}  (Kaza & Kielb eq. 4)
//   block (s, t) of C = c_{(s - t) mod N},   c_m = (1/N) sum_r S_r e^{+i beta_r m}
// so y = C x is computed as
//   xhat_r = sum_s x_s e^{-i beta_r s}   (forward DFT, unscaled)
//   yhat_r = S_r xhat_r                  (N products of d x d blocks)
//   y_s    = (1/N) sum_r yhat_r e^{+i beta_r s}  (backward DFT, scaled by 1/N)
// in O(N d log N + N d^2). Vectors are blade-major: x = (x_0, x_1, ...), x_s in C^d (for the
// aerodynamic operator x_s = (h_s/b, alpha_s)). In wave r, blade s+1 leads blade s by beta_r
// (time dependence e^{i omega t}).
//
// The data are complex, so complex-to-complex transforms are used (a real-to-complex
// transform would only pay for real sequences). FFTW plans are made once per operator, with
// FFTW_UNALIGNED, and shared (read-only) by copies, shift solvers and inverses; planning is
// serialised by a mutex. Products de-interleave x into a per-thread work buffer (kept between
// calls: up to N d values per thread) and run in-place transforms of the d contiguous
// sequences, FFTW's fast case; perform_op may be called concurrently on one object.
//
// Models the LinearOperator concept (operators/linear_operator.hpp): C - sigma I has the
// symbol S_r - sigma I, so it is factorised and solved per r in O(N d^3) + two FFTs.
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace bladerow {

namespace detail {
class FftEngine;
}

/// How much effort FFTW spends choosing its algorithm: Estimate plans in microseconds;
/// Measure times candidate algorithms once (seconds at N ~ 1e6) for faster transforms.
enum class FftPlanning { Estimate, Measure };
/// "estimate", "measure".
std::string ToString(FftPlanning planning);
/// Inverse of ToString; throws std::invalid_argument listing the admissible names.
FftPlanning FftPlanningFromString(const std::string& name);

class BlockCirculantShiftSolver;

class BlockCirculant {
 public:
  /// symbol: N >= 1 square d x d blocks (d >= 1), all finite; std::invalid_argument otherwise.
  explicit BlockCirculant(const std::vector<Eigen::MatrixXcd>& symbol,
                          FftPlanning planning = FftPlanning::Estimate);

  int blades() const { return n_; }      ///< N
  int block_size() const { return d_; }  ///< d
  Eigen::Index rows() const { return static_cast<Eigen::Index>(n_) * d_; }
  Eigen::Index cols() const { return rows(); }

  /// S_r, r = 0 .. N-1.
  std::vector<Eigen::MatrixXcd> symbol() const;
  Eigen::MatrixXcd symbol_block(int r) const;

  /// y = C x (lengths N d; x and y must not overlap).
  void perform_op(const Eigen::Ref<const Eigen::VectorXcd>& x,
                  Eigen::Ref<Eigen::VectorXcd> y) const;
  /// y += C x.
  void perform_op_add(const Eigen::Ref<const Eigen::VectorXcd>& x,
                      Eigen::Ref<Eigen::VectorXcd> y) const;
  Eigen::VectorXcd apply(const Eigen::Ref<const Eigen::VectorXcd>& x) const;

  /// C - sigma I (symbol S_r - sigma I), sharing the FFT plans.
  BlockCirculant shifted(std::complex<double> sigma) const;
  /// C^{-1} (symbol S_r^{-1}); SingularSystemError if some S_r is singular to working
  /// precision (criterion of BlockCirculantShiftSolver).
  BlockCirculant inverse() const;
  /// Factorises C - sigma I per r (LinearOperator concept).
  BlockCirculantShiftSolver shift_solver(std::complex<double> sigma) const;

  /// The influence blocks c_m, m = 0 .. N-1 (inverse DFT of the symbol, by FFT).
  std::vector<Eigen::MatrixXcd> columns() const;
  /// The dense (N d) x (N d) matrix (tests; O(N^2 d^2) memory).
  Eigen::MatrixXcd to_dense() const;

  /// Internal: the flat symbol, block r row-major at [r d^2, (r+1) d^2).
  const std::vector<std::complex<double>>& flat_symbol() const { return sym_; }

 private:
  friend class BlockCirculantShiftSolver;
  void apply_impl(const Eigen::Ref<const Eigen::VectorXcd>& x, Eigen::Ref<Eigen::VectorXcd> y,
                  bool accumulate) const;
  BlockCirculant(int n, int d, std::vector<std::complex<double>> flat,
                 std::shared_ptr<const detail::FftEngine> fft);
  int n_ = 0;
  int d_ = 0;
  std::vector<std::complex<double>> sym_;
  std::shared_ptr<const detail::FftEngine> fft_;
};

/// (C - sigma I)^{-1} by the per-r inverses (S_r - sigma I)^{-1}. Singular to working
/// precision (SingularSystemError) when for some r
///   1 / (||(S_r - sigma I)^{-1}||_1 (max_r' ||S_r'||_1 + |sigma|)) <= N d eps,
/// the criterion of DenseShiftSolver with the block norms in place of the full matrix's.
class BlockCirculantShiftSolver {
 public:
  BlockCirculantShiftSolver(const BlockCirculant& op, std::complex<double> sigma);

  /// (C - sigma I)^{-1} b, column by column (b has N d rows).
  Eigen::MatrixXcd solve(const Eigen::Ref<const Eigen::MatrixXcd>& b) const;
  std::complex<double> shift() const { return sigma_; }
  /// min over r of the reciprocal condition above.
  double rcond() const { return rcond_; }
  /// The inverse as an operator (symbol (S_r - sigma I)^{-1}).
  const BlockCirculant& inverse_operator() const { return inverse_; }

 private:
  std::complex<double> sigma_;
  double rcond_ = 0.0;
  BlockCirculant inverse_;
};

}  // namespace bladerow
