#pragma once
// Forced response of a row with every blade mistuned (large N): GMRES (gmres.hpp) on the
// exact FFT-applied impedance Z(gamma) (row_impedance.hpp), right-preconditioned by the sparse
// LU of the truncated impedance Z_q(gamma) (truncated_impedance.hpp: q nearest neighbours each
// side plus the exact block-diagonal mistuning).
//
// Per frequency: one KLU numeric factorisation, O(N (2q+1) d^2) non-zeros, reusing the
// symbolic analysis, then k GMRES iterations at one FFT product (O(N log N)) and one sparse
// triangular solve each. The result satisfies ||Z x + F_wake|| <= tolerance ||F_wake||, the
// TRUE residual of the exact operator (the preconditioner only changes the iteration count);
// the forward error is at most cond(Z) times that. Mistuned elastic axes are supported (the
// FFT operator carries the per-blade axis transforms).
//
// The truncated matrix alone (no Krylov) is offered as an approximation: x_q = -Z_q^{-1} F,
// whose error is reported as the exact residual ||Z x_q + F|| / ||F||.
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "bladerow/fast/gmres.hpp"
#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/fast/truncated_impedance.hpp"
#include "bladerow/solvers/forced_response.hpp"

namespace bladerow {

namespace detail {
class WaveTransform;
}

struct KrylovOptions {
  /// q, >= 0: aerodynamic blocks kept each side in the preconditioner. 1 by default: at
  /// Rotor-12 spacing (s/c = 0.534) q = 1 needs one GMRES iteration more than q = 2 (8 vs 7 at
  /// N = 2^20, 5.5 vs 4.9 at N = 56) but its LU has 40 % fewer non-zeros, so a frequency costs
  /// ~20 % less (bench/RESULTS.md); raise it for rows whose influence decays slowly.
  int neighbours = 1;
  GmresOptions gmres;  ///< tolerance on the true relative residual (default 1e-12)
  /// Threads of a sweep, >= 1: the frequencies are cut into this many contiguous chunks, each
  /// solved in order by its own thread with its own KLU factor (a chunk's first frequency
  /// starts GMRES from zero). 1: the calling thread alone. Single solves ignore it.
  int threads = 1;
  FftPlanning planning = FftPlanning::Estimate;

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct KrylovSummary {
  GmresSummary gmres;
  int neighbours = 0;
  double pivot_ratio = 0.0;  ///< KLU's min/max |u_ii| of the preconditioner

  std::string BriefReport() const;
};

/// Z(gamma) and the LU of Z_q(gamma) at one gamma: solves with GMRES to the options' tolerance.
class KrylovFactor {
 public:
  /// x = Z(gamma)^{-1} f; `x` holds the initial guess on entry (zero if empty / wrong size).
  KrylovSummary solve(const Eigen::Ref<const Eigen::VectorXcd>& f, Eigen::VectorXcd& x) const;
  /// x_q = Z_q(gamma)^{-1} f (the truncated approximation).
  Eigen::VectorXcd solve_truncated(const Eigen::Ref<const Eigen::VectorXcd>& f) const;
  /// x <- Z_q(gamma)^{-1} x in place (the preconditioner alone, for other Krylov drivers).
  void precondition(Eigen::Ref<Eigen::VectorXcd> x) const { lu_.solve(x); }
  std::complex<double> gamma() const { return gamma_; }
  /// Moves to a new gamma by re-factorising Z_q in place (TruncatedLU::refactor).
  void refactor(std::complex<double> gamma);

 private:
  friend class KrylovSolver;
  KrylovFactor(const RowImpedance* model, TruncatedLU lu, const KrylovOptions* options, int q);
  const RowImpedance* model_;
  TruncatedLU lu_;
  const KrylovOptions* options_;
  std::complex<double> gamma_;
  int q_;
};

class KrylovSolver {
 public:
  KrylovSolver(const BladeRow& row, const AeroTable& table, const KrylovOptions& options = {});

  const RowImpedance& model() const { return model_; }
  const TruncatedImpedance& truncated() const { return truncated_; }
  const KrylovOptions& options() const { return options_; }

  /// Factorises Z_q(gamma) (SingularSystemError if singular). The factor refers to this
  /// solver, which must outlive it.
  KrylovFactor factor(std::complex<double> gamma) const;

  /// Z X = -F_wake at omega/omega0 = omega_ratio.
  ForcedResponse response(const WakeExcitation& excitation, double omega_ratio,
                          KrylovSummary* summary = nullptr) const;
  /// Every ratio; each frequency re-factorises Z_q with the previous pivot order and starts
  /// GMRES from the previous frequency's solution (within a chunk when options().threads > 1;
  /// the results are in the order of omega_ratios either way). An exception in any chunk is
  /// rethrown after every thread has finished, and nothing is returned.
  std::vector<ForcedResponse> sweep(const WakeExcitation& excitation,
                                    const std::vector<double>& omega_ratios,
                                    std::vector<KrylovSummary>* summaries = nullptr) const;
  /// The truncated approximation x_q = -Z_q^{-1} F_wake; *relative_residual (if given) gets
  /// ||Z x_q + F|| / ||F|| with the exact FFT operator.
  ForcedResponse truncated_response(const WakeExcitation& excitation, double omega_ratio,
                                    double* relative_residual = nullptr) const;

 private:
  KrylovOptions options_;
  RowImpedance model_;
  TruncatedImpedance truncated_;
  std::shared_ptr<const detail::WaveTransform> waves_;
};

}  // namespace bladerow
