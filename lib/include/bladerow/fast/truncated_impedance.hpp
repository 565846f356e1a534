#pragma once
// The impedance Z(gamma) (row_impedance.hpp) with the aerodynamic coupling truncated to the q
// nearest neighbours on each side, circularly, plus the exact block-diagonal part:
//   [Z_q(gamma)]_{s,t} = delta_st (M_s - gamma K_s) + A_{s,t}   if dist(s, t) <= q,  else 0,
//   dist(s, t) = min(|s - t|, N - |s - t|),  A_{s,t} = L_s c_{s-t} R_t (the exact blocks).
// A sparse matrix with N (2q+1) d^2 non-zeros (all of A when 2q + 1 >= N), factorised by
// SuiteSparse KLU (private dependency): the sparsity pattern and KLU's symbolic analysis
// (BTF + COLAMD ordering) are done once per row ("analyse once"), the numeric LU once per gamma.
// Used as the preconditioner of the Krylov solver and, alone, as an approximation whose error
// is the truncated influence of blades farther than q (reported by the Krylov solver as the
// exact residual ||Z x + F|| / ||F||).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <memory>

#include "bladerow/fast/row_impedance.hpp"

namespace bladerow {

namespace detail {
struct KluPattern;
struct KluNumeric;
}  // namespace detail

class TruncatedLU;

class TruncatedImpedance {
 public:
  /// neighbours q >= 0 (std::invalid_argument otherwise; q >= N/2 keeps every block).
  TruncatedImpedance(const RowImpedance& model, int neighbours);

  int neighbours() const { return q_; }
  Eigen::Index size() const;
  Eigen::Index nonzeros() const;

  /// Numeric LU of Z_q(gamma); SingularSystemError when KLU finds it singular or its
  /// reciprocal pivot ratio is below N d eps.
  TruncatedLU factorize(std::complex<double> gamma) const;
  /// Z_q(gamma) as an Eigen sparse matrix (tests).
  Eigen::SparseMatrix<std::complex<double>> matrix(std::complex<double> gamma) const;

 private:
  int q_ = 0;
  std::shared_ptr<const detail::KluPattern> pattern_;
};

/// One numeric factorisation (move-only). solve() uses KLU workspace inside the factors: do
/// not call it concurrently on one object.
class TruncatedLU {
 public:
  TruncatedLU(TruncatedLU&&) noexcept;
  TruncatedLU& operator=(TruncatedLU&&) noexcept;
  ~TruncatedLU();

  /// x <- Z_q(gamma)^{-1} x (N d values).
  void solve(Eigen::Ref<Eigen::VectorXcd> x) const;
  /// Re-factorises in place at a new gamma with the previous pivot order (KLU's refactor,
  /// about 2.5 times faster than a factorisation: what a sweep does per frequency). Falls back
  /// to a full factorisation with fresh pivoting when the pivot ratio falls below 1e-3 of the
  /// previous one; SingularSystemError as factorize().
  void refactor(std::complex<double> gamma);
  std::complex<double> gamma() const { return gamma_; }
  /// KLU's cheap reciprocal condition estimate min |u_ii| / max |u_ii|.
  double pivot_ratio() const { return pivot_ratio_; }

 private:
  friend class TruncatedImpedance;
  TruncatedLU(std::shared_ptr<const detail::KluPattern> pattern, std::complex<double> gamma);
  void factor_fresh();
  std::shared_ptr<const detail::KluPattern> pattern_;
  std::unique_ptr<detail::KluNumeric> numeric_;
  std::complex<double> gamma_;
  double pivot_ratio_ = 0.0;
};

}  // namespace bladerow
