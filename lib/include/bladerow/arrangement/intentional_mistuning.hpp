#pragma once
// Intentional mistuning design: the smallest amplitude of a mistuning pattern that makes a
// tuned row stable (Kaza & Kielb 1981, sec. IV.B and fig. 6: alternating mistuning raises the
// flutter speed of Rotor 12 and stabilises the row of fig. 4), and the best pattern of a family
// within an amplitude budget.
//
// Patterns (deviations d_s of one blade field, applied as structure/mistuning.hpp's
// apply_deviations: Relative f_s (1 + d_s), Absolute f_s + d_s). The amplitude A is a
// peak-to-peak level, the paper's "percent of mistuning": A = 0.01 is 1 %.
//  * Alternating:  d_s = +A/2 on even s, -A/2 on odd s (structure/mistuning.hpp's
//    alternating_deviations; the paper's 1.005 / 0.995 for 1 %).
//  * KLevel(K):    d_s = A (1/2 - j/(K-1)), j = s mod K: K equally spaced levels from +A/2 to
//    -A/2 repeating around the disk (K = 2 is Alternating). When K does not divide N the last
//    group is short.
//  * Sinusoidal(p, phi): d_s = (A/2) cos(2 pi p s / N + phi), p in [1, N/2]: one harmonic of
//    the blade index (p = N/2, phi = 0 is Alternating).
// omega0 stays the row's rule (structure/blade_row.hpp: the mean omega_alpha unless set).
//
// Margin (positive: the criterion holds), from full solves of the mistuned row:
//  * LeastStable: m(A) = -max over the k values of the least stable mu_bar (all N d
//    eigenvalues at each k, solve_all_modes; mu_bar > 0 unstable, solvers/complex_frequency.hpp,
//    eq. 12). Stable at every k when m > 0.
//  * FlutterSpeed: m(A) = V_F(A) - V (V_F/(b omega0) = nu_bar_F/k_F, eq. 13, of the flutter
//    search over `range`); +inf when no branch crosses and all are stable over the range,
//    -inf when a branch is already unstable at k_max (the flutter speed lies below the range).
//    Flutter-free up to speed V when m > 0 (V_F = V exactly counts as not flutter-free).
//
// The threshold (find_threshold_amplitude): the margins at A_i = i A_max / scan_points,
// i = 0 .. scan_points, in increasing order until the first A_i with m > 0; then bisection on
// [A_{i-1}, A_i] until its width is <= tolerance. `amplitude` is the stable end of the final
// bracket. What it is not: a stable window of A narrower than one scan step below the first
// stable grid point is not seen, so the result is the smallest stable amplitude on the scan
// grid's resolution. Certification: the two ends of the final bracket are solved again by the
// dense E-matrix formulation (solvers/e_matrix_system.hpp, Method::DenseEMatrix), an
// independent assembly and eigen-solve; `certified` when it gives the same signs.
#include <functional>
#include <string>
#include <vector>

#include "bladerow/aero_source.hpp"
#include "bladerow/method.hpp"
#include "bladerow/problem.hpp"
#include "bladerow/structure/blade_field.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "bladerow/summary.hpp"

namespace bladerow {

enum class PatternFamily {
  Alternating,  ///< +A/2, -A/2 around the disk
  KLevel,       ///< K equally spaced levels repeating
  Sinusoidal    ///< one harmonic p of the blade index
};
/// "alternating", "k-level", "sinusoidal".
std::string ToString(PatternFamily family);
/// Inverse of ToString; std::invalid_argument otherwise.
PatternFamily PatternFamilyFromString(const std::string& name);

struct MistuningPattern {
  PatternFamily family = PatternFamily::Alternating;
  int levels = 2;      ///< KLevel: K >= 2
  int harmonic = 1;    ///< Sinusoidal: p in [1, N/2]
  double phase = 0.0;  ///< Sinusoidal: phi in radians
  BladeField field = BladeField::OmegaAlpha;
  MistuningScale scale = MistuningScale::Relative;

  /// "alternating", "k-level K=3", "sinusoidal p=5 phi=0".
  std::string name() const;
  /// Throws std::invalid_argument naming the field when it does not fit a row of `blades`.
  void validate(int blades) const;
};

/// d_s of `pattern` at amplitude A for a row of `blades` blades (the conventions above).
std::vector<double> pattern_deviations(const MistuningPattern& pattern, int blades,
                                       double amplitude);
/// The tuned row with the pattern at amplitude A applied (validated by the library).
BladeRow apply_pattern(const BladeRow& tuned, const MistuningPattern& pattern, double amplitude);

/// Every pattern of the standard families on a row of `blades`: Alternating, KLevel for
/// K = 3 .. max_levels (K <= blades), Sinusoidal for p = 1 .. N/2 - 1 (p = N/2 is
/// Alternating) with phi = 0, all of `field` and `scale`.
std::vector<MistuningPattern> standard_patterns(int blades, int max_levels, BladeField field,
                                                MistuningScale scale);

enum class DesignObjective { LeastStable, FlutterSpeed };
/// "least-stable", "flutter-speed".
std::string ToString(DesignObjective objective);

/// What the design must achieve (the margin above).
struct DesignTarget {
  DesignObjective objective = DesignObjective::LeastStable;
  std::vector<double> k;  ///< LeastStable: every k > 0
  double speed = 0.0;     ///< FlutterSpeed: V/(b omega0) > 0
  FlutterRange range;     ///< FlutterSpeed: the search's k range

  /// Throws std::invalid_argument naming the field when it is out of range.
  void validate() const;
};

struct DesignOptions {
  double amplitude_max = 0.1;         ///< the largest amplitude tried (the budget), > 0
  int scan_points = 20;               ///< grid steps of [0, amplitude_max], >= 1
  double tolerance = 1e-7;            ///< width of the final bracket, > 0
  Method method = Method::Automatic;  ///< the solves of the search (façade Method)
  bool certify = true;                ///< re-solve the bracket ends by the dense E-matrix path
  /// Called after every margin evaluation (amplitude, margin): progress.
  std::function<void(double, double)> on_evaluation;

  void validate() const;
};

/// One margin evaluation of the search.
struct DesignEvaluation {
  double amplitude = 0.0;
  double margin = 0.0;
};

struct ThresholdResult : Summary {
  MistuningPattern pattern;
  /// A stable amplitude <= amplitude_max was found (false is a result: the budget is too
  /// small on the scan grid; amplitude is then amplitude_max and unstable).
  bool found = false;
  bool stable_tuned = false;  ///< the margin at A = 0 is already positive: amplitude = 0
  double amplitude = 0.0;     ///< the threshold: the stable end of the final bracket
  double lower = 0.0;         ///< the unstable end (lower < amplitude, width <= tolerance)
  double margin_lower = 0.0, margin_upper = 0.0;
  /// The dense E-matrix margins at lower and amplitude, and whether their signs agree with the
  /// search's (margin_lower <= 0 < margin_upper). Not computed (certified false) without
  /// DesignOptions::certify.
  bool certified = false;
  double dense_margin_lower = 0.0, dense_margin_upper = 0.0;
  int solves = 0;  ///< margin evaluations (each a full solve per k, or one flutter search)
  std::vector<DesignEvaluation> history;  ///< in the order evaluated
};

/// The margin of one row (the definitions above) by `method`; throws std::runtime_error with
/// the façade's message when the solve is not usable.
double design_margin(const BladeRow& row, AeroSource& aero, const DesignTarget& target,
                     Method method);

/// The smallest amplitude of `pattern` on `tuned` that makes the margin positive (above).
/// Misuse (invalid target, options or pattern) throws std::invalid_argument; a failed solve is
/// reported in status/message (Status::Failed, the façade's message).
ThresholdResult find_threshold_amplitude(const BladeRow& tuned, AeroSource& aero,
                                         const MistuningPattern& pattern,
                                         const DesignTarget& target,
                                         const DesignOptions& options = {});

struct PatternCandidate {
  MistuningPattern pattern;
  double margin = 0.0;  ///< at A = amplitude_max (the budget)
};

struct BestPatternResult : Summary {
  std::vector<PatternCandidate> candidates;  ///< in the order given
  int best = -1;                             ///< index of the largest margin at the budget
  /// The best pattern's threshold when it is stable at the budget (its search on
  /// [0, amplitude_max]); found = false otherwise.
  ThresholdResult threshold;
};

/// Every candidate at the budget options.amplitude_max, the best (largest margin), and its
/// threshold amplitude.
BestPatternResult best_pattern(const BladeRow& tuned, AeroSource& aero,
                               const std::vector<MistuningPattern>& candidates,
                               const DesignTarget& target, const DesignOptions& options = {});

}  // namespace bladerow
