#pragma once
// One entry point per request for every fast path, with the path chosen by choose_solver
// (solver_choice.hpp) unless FastOptions::solver forces one. A forced path that does not apply
// (Tuned for a mistuned row, Woodbury for mistuned elastic axes, Truncated or Schur for an
// eigen request, ...) throws std::invalid_argument naming why.
#include <optional>
#include <string>
#include <vector>

#include "bladerow/fast/krylov_solver.hpp"
#include "bladerow/fast/least_stable_eigen.hpp"
#include "bladerow/fast/secular_eigen.hpp"
#include "bladerow/fast/solver_choice.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/solvers/forced_response.hpp"

namespace bladerow {

struct FastOptions {
  SolverChoice solver = SolverChoice::Auto;
  std::optional<BladeProperties> reference;  ///< Woodbury / secular reference blade
  KrylovOptions krylov;                      ///< Krylov and Truncated responses
  SecularEigenOptions secular;               ///< Woodbury eigenvalues (reference from above)
  LeastStableOptions least_stable;           ///< count, Arnoldi settings (Krylov)

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct FastSummary {
  SolverPlan plan;                    ///< what ran, and why
  std::vector<KrylovSummary> krylov;  ///< one per frequency (Krylov)
  double truncated_residual = 0.0;    ///< ||Z x + F|| / ||F|| (Truncated)
  SecularEigenSummary secular;        ///< (Woodbury eigenvalues)
  LeastStableSummary least_stable;    ///< (Krylov least stable)

  std::string BriefReport() const;
};

ForcedResponse fast_response(const BladeRow& row, const AeroTable& table,
                             const WakeExcitation& excitation, double omega_ratio,
                             const FastOptions& options = {}, FastSummary* summary = nullptr);

std::vector<ForcedResponse> fast_sweep(const BladeRow& row, const AeroTable& table,
                                       const WakeExcitation& excitation,
                                       const std::vector<double>& omega_ratios,
                                       const FastOptions& options = {},
                                       FastSummary* summary = nullptr);

/// Every eigenvalue (Tuned, Woodbury = secular, Dense), least stable first.
EigenResult fast_eigen(const BladeRow& row, const AeroTable& table, const FastOptions& options = {},
                       FastSummary* summary = nullptr);

/// The options.least_stable.count least stable modes (Tuned, Woodbury, Krylov, Dense).
EigenResult fast_least_stable(const BladeRow& row, const AeroTable& table,
                              const FastOptions& options = {}, FastSummary* summary = nullptr);

}  // namespace bladerow
