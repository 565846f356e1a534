#pragma once
// The options of the façade's analyses (analysis.hpp): which method, how many modes, and the
// few knobs of the flutter search and of the iterative paths a user may need, as plain structs
// with in-class defaults: the flutter search's own FlutterSearchOptions
// (flutter/flutter_search_options.hpp, the base of the layer's FlutterOptions), and
// IterativeOptions, whose defaults are fast/fast_solve.hpp's FastOptions'
// (tests/facade/test_facade_status.cpp checks that they agree). Every other knob of the
// layers keeps its default; lib/src/facade/layer_options.hpp copies these onto the layers'
// option structs. The k range comes from Problem::k_range, the eigen-solver from `method`.
#include "bladerow/flutter/flutter_search_options.hpp"
#include "bladerow/method.hpp"

namespace bladerow {

/// The iterative paths of modes and responses (method Krylov, Truncated, Woodbury).
struct IterativeOptions {
  // GMRES of the Krylov and Truncated responses (true relative residual).
  double gmres_tolerance = 1e-12;  ///< in (0, 1)
  int gmres_max_iterations = 400;  ///< matrix-vector products per frequency, >= 1
  int gmres_restart = 40;          ///< Krylov dimension per cycle, >= 1
  int neighbours = 1;              ///< aerodynamic blocks each side in the preconditioner, >= 0
  int threads = 1;                 ///< threads of a Krylov sweep, >= 1
  // The secular equation of the Woodbury eigenvalues.
  int secular_max_iterations = 200;  ///< Aberth sweeps, >= 1
  // Shift-invert Arnoldi of the Krylov least stable modes (ARPACK).
  int arnoldi_search = 0;            ///< eigenvalues near a shift; 0: max(2 count, count + 10)
  int arnoldi_subspace = 0;          ///< Arnoldi basis size; 0: max(3 search, search + 30)
  double arnoldi_tolerance = 1e-12;  ///< relative Ritz tolerance, > 0
  int arnoldi_max_restarts = 300;    ///< ARPACK update iterations, >= 1
  int arnoldi_max_shifts = 2;        ///< shift-invert runs at most, >= 1
};

struct AnalysisOptions {
  Method method = Method::Automatic;  ///< method.hpp's table
  /// solve_least_stable: modes returned, least stable first, in [1, N d].
  int count = 10;
  FlutterSearchOptions flutter;  ///< solve_flutter
  IterativeOptions iterative;    ///< modes and responses on the iterative paths
};

/// solve_matched_flutter (analysis.hpp): the iteration on the Mach number M.
struct MatchedFlutterOptions {
  double mach_max = 0.9;    ///< upper end of the search in M, in (0, 1)
  double tolerance = 1e-6;  ///< converged when |V_F(M) - M a_inf| <= tolerance * M a_inf, > 0
  int max_searches = 40;    ///< flutter searches at most (M = 0 included), >= 3
};

}  // namespace bladerow
