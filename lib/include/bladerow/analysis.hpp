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
#include <optional>
#include <vector>

#include "bladerow/analysis_options.hpp"
#include "bladerow/fast/fast_solve.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/problem.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/wake_excitation.hpp"
#include "bladerow/summary.hpp"

namespace bladerow {

struct FlutterResult : Summary {
  /// The search's own summary: FlutterStatus (flutter, stable over the range, ...), every
  /// crossing by speed, critical(), costs, BriefReport()/FullReport(), the locus on request.
  FlutterSummary search;
  /// V_F/(b omega0) of the critical crossing; nullopt when there is none or the result is not
  /// usable.
  std::optional<double> flutter_speed() const;
};

struct ModesResult : Summary {
  double k = 0.0;
  EigenResult modes;  ///< least stable first: all N d, or options.count of them
  FastSummary fast;   ///< on the fast paths: plan, secular / least-stable (Arnoldi) summaries
};

struct ResponseResult : Summary {
  double k = 0.0;
  ForcedResponse response;  ///< blade amplitudes (h_s/b, alpha_s) and waves, eq. (14)-(15)
  FastSummary fast;         ///< on the fast paths: plan, GMRES summaries, truncated residual
};

struct SweepResult : Summary {
  double k = 0.0;
  std::vector<ForcedResponse> responses;  ///< one per omega/omega0, in the given order
  FastSummary fast;
};

/// The flutter search over problem.k_range (low speed k_max to high speed k_min).
FlutterResult solve_flutter(Problem& problem, const AnalysisOptions& options = {});

/// Every eigenvalue gamma and mode of the row at reduced frequency k (> 0).
ModesResult solve_all_modes(Problem& problem, double k, const AnalysisOptions& options = {});

/// The options.count least stable modes at k. Uncertified when shift-invert Arnoldi could not
/// prove that no mode outside its search discs is less stable (fast/least_stable_eigen.hpp).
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
