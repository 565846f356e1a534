#pragma once
// The eigen-solve of `[modes]` at one k: every mode (no `count`) or the `count` least stable,
// by the path docs/app.md "Solvers" states:
//  * all modes: the flutter engine's eigen-solver (tuned per-r blocks or the dense E-matrix /
//    physical form), or the secular equation with solver.method = "woodbury";
//  * count: the library's least-stable choice (fast/solver_choice.hpp: tuned symbol, Woodbury,
//    dense for N d <= 400, else shift-invert Arnoldi, fast/least_stable_eigen.hpp) or the forced
//    one; e-matrix / physical / dense solve every mode densely and keep the first `count`.
// A Woodbury choice whose every-mode result would not fit in solver.memory_limit_gib (it solves
// all N d roots with their modes) is replaced by shift-invert Arnoldi.
#include <string>

#include "bladerow/fast/least_stable_eigen.hpp"
#include "bladerow/fast/secular_eigen.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "case.hpp"
#include "flutter_engine.hpp"

namespace bladerow::cli {

/// What ran at one k, for results.json.
struct ModesReport {
  std::string path;    ///< "tuned", "dense-e-matrix", "dense-physical", "woodbury", "krylov", ...
  std::string reason;  ///< why (the library's reason, "solver.method", ...)
  /// The returned modes are provably the least stable of the row: every eigenvalue was
  /// computed (tuned, dense, secular with its completeness check), or shift-invert Arnoldi
  /// certified them (LeastStableSummary::certified).
  bool certified = false;
  bool has_least_stable = false;  ///< `least_stable` filled (shift-invert Arnoldi ran)
  LeastStableSummary least_stable;
  bool has_secular = false;  ///< `secular` filled (the secular equation ran)
  SecularEigenSummary secular;
};

/// The modes of `run`'s [modes] at k (least stable first; `count` of them when set).
EigenResult solve_modes(const RunSpec& run, const BladeRow& row, FlutterEngine& engine, double k,
                        ModesReport& report);

}  // namespace bladerow::cli
