#pragma once
// The forced-response path of `[response]` for one row at one k: chosen once, built once, and
// used for the frequency grid and the peak search alike (docs/app.md "Solvers").
//
// Path:
//  * solver.method automatic / auto: the library's choice (fast/solver_choice.hpp,
//    choose_solver with the sweep's cost model): the tuned symbol, Woodbury, GMRES + KLU
//    (Krylov), the Schur-form sweep or, for tiny rows, the dense physical LU. The number of
//    frequencies the model weighs is every solve of the analysis (all engine orders' grids and
//    the peak searches), since one Schur form serves them all;
//  * a forced library path: tuned, woodbury, krylov, schur, truncated (the last an
//    approximation whose exact residual is reported);
//  * e-matrix / physical / dense: the dense formulation (solvers/), one LU per frequency.
//
// Resonances for the grid's refinement: every eigenvalue where that is cheap or already paid
// for (the tuned symbol's; the Schur form's when it is the path or N d <=
// kAllResonancesMaxUnknowns; the dense eigen-solve of a dense path). Larger rows on the Woodbury /
// Krylov / truncated paths have none (has_resonances() false): the analysis then refines around the
// local maxima of its uniform grid instead.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bladerow/fast/solver_choice.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/complex_frequency.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/wake_excitation.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "case.hpp"

namespace bladerow::cli {

/// Rows up to this many unknowns N d get every eigenvalue (one Schur form, < ~2 s) for the
/// refinement of the response grid; the Schur-form sweep has the same bound (solver_choice.hpp).
inline constexpr int kAllResonancesMaxUnknowns = 512;

/// What ran, for results.json.
struct ResponseReport {
  std::string path;    ///< "tuned", "woodbury", "krylov", "schur", "truncated", "dense",
                       ///< "dense-e-matrix", "dense-physical"
  std::string reason;  ///< the library's reason, "forced by solver.method", ...
  int mistuned = 0;    ///< m of the plan (library paths)
  long solves = 0;     ///< frequencies solved (grid and peak searches)
  // Krylov: the GMRES solves.
  int max_gmres_iterations = 0;
  double max_gmres_residual = 0.0;  ///< worst true relative residual ||Z x + F|| / ||F||
  long gmres_not_converged = 0;
  // Truncated: the approximation's worst exact residual.
  double max_truncated_residual = 0.0;
};

class ResponseSolver {
 public:
  /// Computes the resonances where they are cheap (see above); nothing else yet.
  ResponseSolver(const BladeRow& row, const AeroTable& table, const RunSpec& run);
  ~ResponseSolver();
  ResponseSolver(const ResponseSolver&) = delete;
  ResponseSolver& operator=(const ResponseSolver&) = delete;

  bool has_resonances() const;
  /// Every eigenvalue's mu_bar, nu_bar (when has_resonances()).
  const std::vector<ComplexFrequency>& resonances() const;
  /// Where they came from ("tuned symbol", "Schur form", "dense eigen-solve", "none").
  const std::string& resonance_source() const;

  /// Chooses the path for `solves` frequencies in all (automatic) and builds it. Once.
  void prepare(long solves);

  /// One frequency / every frequency (in order), through the prepared path.
  ForcedResponse response(const WakeExcitation& excitation, double omega_ratio);
  std::vector<ForcedResponse> sweep(const WakeExcitation& excitation,
                                    const std::vector<double>& omega_ratios);

  const ResponseReport& report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bladerow::cli
