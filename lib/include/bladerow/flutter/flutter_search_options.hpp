#pragma once
// The flutter search's own knobs: which search runs and its tolerances (flutter_search.hpp's
// FlutterOptions derives from FlutterSearchOptions and adds the root locus; the façade's
// AnalysisOptions::flutter is one, analysis_options.hpp).
#include <string>

namespace bladerow {

/// Which search runs (docs/flutter.md section 3b).
///  * AllBranches: the method of flutter_search.hpp: the whole root locus, every branch tracked,
///  every bracket
///    (with refine_all) refined; the reference, and the only mode that returns a locus and the
///    full crossing table.
///  * Critical: the critical crossing only. The k grid is scanned from k_max down with
///    eigenvalue-only solves (no vectors, no branch matching); a step is resolved with the
///    all-branch machinery (tracked on that step alone, halved where ambiguous, Brent) only when
///    an eigenvalue's class (mu_bar <= 0 / > 0) may change over it at a speed below the best
///    crossing found so far (V = nu_bar / k >= nu_bar / k_hi on the step); from the first
///    crossing on, a certificate (flutter/tail_certificate.hpp: weighted Gershgorin, i.e.
///    resolvent, bounds in the eigenbasis of one solve) proves piece by piece that no
///    eigenvalue is real with a speed below the best crossing, and the scan jumps over the
///    pieces it covers down to k_min. Needs one group holding the whole spectrum (dense-physical,
///    secular, a user strategy, the E-matrix reference). On the least-stable subset it is the
///    AllBranches locus stopped at the first grid point below which a frequency floor of the
///    whole spectrum (Bauer-Fike discs, docs/flutter.md section 3b) excludes any crossing
///    slower than the best onset. When a branch is unstable at k_max, the AllBranches search
///    runs (FlutterSummary::search says which ran).
///  * Automatic: AllBranches. (refine_all = false still returns every crossing, the others at
///    their linear estimates, which the app's flutter.csv reports; a caller that needs the
///    flutter point only, e.g. the statistics study, asks for Critical.)
enum class FlutterSearchMode { Automatic, AllBranches, Critical };

std::string ToString(FlutterSearchMode mode);
/// "automatic", "all-branches", "critical"; std::invalid_argument otherwise.
FlutterSearchMode FlutterSearchModeFromString(const std::string& name);

struct FlutterSearchOptions {
  /// All branches (Automatic, AllBranches) or the critical crossing only (Critical).
  FlutterSearchMode search = FlutterSearchMode::Automatic;
  double mu_tolerance = 1e-10;  ///< |mu_bar| at a refined crossing, > 0
  int max_iterations = 60;      ///< Brent iterations per crossing, >= 1
  int dominant_phases = 4;      ///< waves reported per crossing mode, >= 1
  /// Refine every bracket (true) or only the onset bracket of lowest estimated speed (false;
  /// the others are then reported at their linear estimate, converged = false).
  bool refine_all = true;
  /// Return the root locus in FlutterSummary::locus (the façade: FlutterResult::search).
  bool keep_locus = false;
};

}  // namespace bladerow
