#pragma once
// The façade's analyses (bladerow.hpp): one call each, on a Problem (problem.hpp) with
// AnalysisOptions (analysis_options.hpp), returning the layer's own result beside a Summary
// (summary.hpp: status, message, which method and path ran, IsSolutionUsable()). The calls
// do not throw: invalid input, singular systems and solver failures come back as a status.
//
// Conventions: k = omega b / V; omega/omega0 relative to the row's reference frequency;
// gamma = (omega0/omega)^2, mu_bar > 0 unstable; V_F/(b omega0) = nu_bar_F / k_F (eq. 13);
// modes normalised as solvers/eigenmode.hpp states, least stable first (mu_bar descending).
//
// Built on (method.hpp maps the methods onto them):
//   solve_flutter          find_flutter(row, AeroCache&, FlutterOptions) with
//                          make_eigen_strategy(EigenBackend), tables from problem.aero
//   solve_all_modes        fast_eigen / eigen_e_matrix / the periodic blocks
//   solve_least_stable     fast_least_stable (least_stable_eigen) / the above, head kept
//   solve_forced_response  fast_response / response_e_matrix
//   solve_response_sweep   fast_sweep / sweep_response(EMatrix)
//
// The layers' own summaries (flutter/flutter_search.hpp's FlutterSummary with the root locus,
// fast/fast_solve.hpp's FastSummary with the GMRES / secular / Arnoldi records) are internal
// headers, not installed: the results hold them behind shared pointers (`search`, `fast`) for
// in-tree code (the app, the Python module, the tests); a user of the installed package reads
// the fields and accessors below.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bladerow/analysis_options.hpp"
#include "bladerow/flutter/flutter_crossing.hpp"
#include "bladerow/flutter/flutter_status.hpp"
#include "bladerow/problem.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/wake_excitation.hpp"
#include "bladerow/summary.hpp"

namespace bladerow {

struct FlutterSummary;  // flutter/flutter_search.hpp (internal)
struct FastSummary;     // fast/fast_solve.hpp (internal)

struct FlutterResult : Summary {
  /// The search's outcome (flutter, stable over the range, unstable at k_max, ...); nullopt
  /// when no search ran (the call failed before it: see status and message).
  std::optional<FlutterStatus> outcome() const;
  /// Every crossing found, by flutter speed ascending (empty when no search ran).
  const std::vector<FlutterCrossing>& crossings() const;
  /// The critical (lowest-speed onset) crossing, or nullptr.
  const FlutterCrossing* critical() const;
  /// V_F/(b omega0) of the critical crossing; nullopt when there is none or the result is not
  /// usable.
  std::optional<double> flutter_speed() const;
  /// Several lines: the search's status, every crossing, its cost ("" when no search ran).
  std::string FullReport() const;

  /// In-tree code: the search's own summary (costs, certification, the locus with
  /// FlutterSearchOptions::keep_locus); null when no search ran.
  std::shared_ptr<const FlutterSummary> search;
};

struct ModesResult : Summary {
  double k = 0.0;
  EigenResult modes;  ///< least stable first: all N d, or options.count of them
  /// In-tree code: the fast paths' summary (plan, secular / least-stable Arnoldi records);
  /// never null once a path ran.
  std::shared_ptr<const FastSummary> fast;
};

struct ResponseResult : Summary {
  double k = 0.0;
  ForcedResponse response;  ///< blade amplitudes (h_s/b, alpha_s) and waves, eq. (14)-(15)
  /// In-tree code: the fast paths' summary (plan, GMRES records, truncated residual).
  std::shared_ptr<const FastSummary> fast;
};

struct SweepResult : Summary {
  double k = 0.0;
  std::vector<ForcedResponse> responses;    ///< one per omega/omega0, in the given order
  std::shared_ptr<const FastSummary> fast;  ///< as ResponseResult::fast
};

/// The flutter search over problem.k_range (low speed k_max to high speed k_min).
FlutterResult solve_flutter(Problem& problem, const AnalysisOptions& options = {});

/// One flutter search of a matched-point iteration: V_F(M) (nullopt: no flutter in the range).
struct MatchedSearch {
  double mach = 0.0;
  std::optional<double> flutter_speed;  ///< V_F / (b omega0)
  double k = 0.0;                       ///< k_F (0 without flutter)
  double residual = 0.0;                ///< V_F - M a_inf (inf without flutter)
};

struct MatchedFlutterResult : Summary {
  /// A matched point was found: V_F(mach) = mach * a_inf within options.tolerance.
  bool matched = false;
  double mach = 0.0;            ///< the matched M (a jump: its upper end; else 0)
  double flutter_speed = 0.0;   ///< V_F / (b omega0) at `mach` (0 when neither)
  double k = 0.0;               ///< k_F at `mach`
  double speed_of_sound = 0.0;  ///< a_inf / (b omega0), as given
  /// No matched point because V_F(M) jumps (the critical crossing changes branch): V_F - M a_inf
  /// > 0 just below `mach` (V_F = speed_below) and < 0 at `mach` (V_F = flutter_speed), the
  /// jump located to 1e-4 in M. Flutter at the row's own speed starts at `mach`. Converged.
  bool jump = false;
  double speed_below = 0.0;             ///< V_F / (b omega0) just below a jump
  std::vector<MatchedSearch> searches;  ///< every search, in the order run
  FlutterResult flutter;                ///< the search at `mach` (the last one run otherwise)
};

/// Matched-point flutter (issue 16): the Mach number M at which the row flutters at its own
/// flow speed, V_F(M) = M a_inf, with a_inf = speed_of_sound = a_inf / (b omega0) (> 0) in the
/// units of V_F. problem.aero must be a Whitehead or subsonic source (its geometry and options
/// are used); each search runs solve_flutter on problem.row and problem.k_range with
/// AeroSource::whitehead at M = 0 and AeroSource::subsonic at M > 0.
/// Iteration on g(M) = V_F(M) - M a_inf: g(0) = V_F(0) > 0; M_1 = V_F(0) / a_inf (the matched
/// point if V_F did not depend on M), then secant steps (expanded by 1.5, capped at mach_max)
/// until g changes sign, then the Illinois variant of regula falsi on the bracket (superlinear,
/// the bracket kept, a bisection after two steps that did not halve it). A search without flutter
/// counts as g = +inf (V_F above the range's speeds). Converged: matched = true,
/// |g| <= tolerance M a_inf; or jump = true (V_F(M) jumps across the sign change: the bracket
/// is below 1e-4 in M and its secant slope above 1e4 a_inf); or neither: g > 0 at M = 0, at
/// mach_max and at mach_max j/8, j = 1 .. 7 (V_F(M) need not be monotone: that grid is searched
/// before concluding; a narrower window of flutter between the M searched is not excluded).
/// NotConverged: max_searches reached. A failed search (InvalidInput, e.g. a beta_r on an acoustic
/// resonance) is returned as its status.
MatchedFlutterResult solve_matched_flutter(Problem& problem, double speed_of_sound,
                                           const MatchedFlutterOptions& matched = {},
                                           const AnalysisOptions& options = {});

/// Every eigenvalue gamma and mode of the row at reduced frequency k (> 0).
ModesResult solve_all_modes(Problem& problem, double k, const AnalysisOptions& options = {});

/// The options.count least stable modes at k. Uncertified when shift-invert Arnoldi could not
/// prove that no mode outside its search discs is less stable.
ModesResult solve_least_stable(Problem& problem, double k, const AnalysisOptions& options = {});

/// The response to a wake in engine order excitation.engine_order (in [0, N)) at forcing
/// omega/omega0 = omega_ratio (> 0), with the tables of k (the paper's k-method).
ResponseResult solve_forced_response(Problem& problem, double k, const WakeExcitation& excitation,
                                     double omega_ratio, const AnalysisOptions& options = {});

/// The same over problem.band (first overload) or the given ratios (each > 0).
SweepResult solve_response_sweep(Problem& problem, double k, const WakeExcitation& excitation,
                                 const AnalysisOptions& options = {});
SweepResult solve_response_sweep(Problem& problem, double k, const WakeExcitation& excitation,
                                 const std::vector<double>& omega_ratios,
                                 const AnalysisOptions& options = {});

}  // namespace bladerow
