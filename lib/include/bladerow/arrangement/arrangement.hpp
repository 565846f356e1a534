#pragma once
// Blade arrangement (issue 15): place N measured blades in the N slots of a disk so that an
// objective of the aeroelastic row is best. The measured set is the problem's explicit
// per-blade table: problem.row.blades[i] is input blade i, and the given order puts blade i
// in slot i. An arrangement is a permutation `blade_of_slot` (slot s holds input blade
// blade_of_slot[s]); the arranged row is arranged_row(problem.row, blade_of_slot).
//
// Conventions (those of the layers below, docs/arrangement.md):
//  * k = omega b / V; gamma = (omega0/omega)^2, i/sqrt(gamma) = mu_bar + i nu_bar, mu_bar > 0
//    unstable (Kaza & Kielb 1981, eq. (12); solvers/complex_frequency.hpp). omega0 is the mean
//    omega_alpha of the blades (eq. 11), the same for every arrangement.
//  * Slot s is blade position s of the row (structure/blade_row.hpp): the aerodynamic
//    coupling (eq. 8-9, the block-circulant A_phys) is fixed, only the structural blocks
//    M_s, K_s (fast/row_impedance.hpp, eq. 7, 11) move with the blades.
//  * Every objective is a cost to MINIMISE, the weighted sum of its terms' costs:
//      LeastStable   max over the term's k of the largest mu_bar of all N d modes;
//      FlutterSpeed  1 / V_F with V_F/(b omega0) = nu_bar_F / k_F (eq. 13) of the critical
//                    crossing over problem.k_range (0 when no mode flutters in the range);
//      Response      max over engine orders E and the band's grid omega/omega0 of
//                    max_s |alpha_s| (|h_s/b| for BendingOnly rows; eq. 14-15, unit w/V),
//                    divided per E by the same grid maximum of the tuned row of the mean
//                    blade (field-wise mean of the measured blades): the amplification.
//  * Unbalance: |sum_s m_s e^{2 pi i s / N}| with m_s the mass of the blade in slot s
//    (ArrangementConstraints::masses; default the blades' mu = m/(pi rho b^2)).
//
// Swap evaluations (arrangement/eigen_swap.hpp, response_swap.hpp): a swap of two slots
// changes M and K in those 2 slots only, a rank <= 2d correction of the current row, so its
// objective is computed from the current state's decomposition (secular determinant for the
// eigenvalues, Woodbury for the responses) instead of a fresh solve. FlutterSpeed terms run a
// full critical flutter search per evaluation (solve_flutter). Every accepted state of the
// eigen terms is re-decomposed densely (the exact re-check); the final state is always
// re-solved from scratch (evaluate_arrangement) and compared with the search's value.
//
// Requirements: a common elastic axis (the blades may differ in every other field), the
// problem's aero source set. The calls do not throw: errors come back as Status::InvalidInput
// (naming the field, "arrangement.fixed_slots[2] = 57 is not a slot (0 .. 55)") or Failed.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bladerow/analysis_options.hpp"
#include "bladerow/problem.hpp"
#include "bladerow/summary.hpp"

namespace bladerow {

enum class ObjectiveKind {
  LeastStable,   ///< the largest mu_bar over the term's k values
  FlutterSpeed,  ///< 1 / V_F of the critical crossing over problem.k_range
  Response       ///< the forced-response amplification over engine orders and a band
};
/// "least-stable", "flutter-speed", "response" (the case file's names).
std::string ToString(ObjectiveKind kind);
/// Inverse of ToString; std::invalid_argument listing the names.
ObjectiveKind ObjectiveKindFromString(const std::string& name);

/// One term of an objective (see the conventions above for its cost).
struct ObjectiveTerm {
  ObjectiveKind kind = ObjectiveKind::LeastStable;
  double weight = 1.0;  ///< > 0, finite
  /// LeastStable: the reduced frequencies (>= 1, each admissible); Response: exactly one k.
  std::vector<double> k;
  /// Response: engine orders, each in [0, N) (>= 1 of them).
  std::vector<int> engine_orders;
  /// Response: the grid omega/omega0 (FrequencyBand::ratios()). FlutterSpeed uses
  /// problem.k_range.
  FrequencyBand band;
};

struct ArrangementObjective {
  std::vector<ObjectiveTerm> terms;  ///< >= 1; the cost is sum weight * term cost

  static ArrangementObjective least_stable(std::vector<double> k);
  static ArrangementObjective flutter_speed();
  static ArrangementObjective response(double k, std::vector<int> engine_orders,
                                       const FrequencyBand& band);
};

struct ArrangementConstraints {
  /// Slots whose blade stays as given (blade_of_slot[s] = s); each in [0, N), no repeats.
  std::vector<int> fixed_slots;
  /// |sum_s m_s e^{2 pi i s/N}| <= unbalance_limit (>= 0) for every accepted arrangement.
  /// A given order above the limit: the search first accepts only swaps that lower the
  /// unbalance until the limit holds (ArrangementResult::feasible says whether it did).
  std::optional<double> unbalance_limit;
  /// Mass of each input blade (N values, > 0); empty: the blades' mu.
  std::vector<double> masses;
};

enum class SearchMethod { Greedy, Annealing };
/// "greedy", "annealing".
std::string ToString(SearchMethod method);
SearchMethod SearchMethodFromString(const std::string& name);

/// How a swap proposal of the eigen (LeastStable) terms is evaluated (eigen_swap.hpp):
///  Candidates  the `candidates` modes of largest first-order mu_bar (and as many of largest
///              optimistic mu_bar, eigen_swap.hpp) refined exactly by the secular
///              determinant: exact eigenvalues, so their largest mu_bar is a LOWER BOUND of
///              the swapped row's (not proven equal: uncertified). A refusal on it is right;
///              an acceptance is decided again on the dense re-check of the accepted state,
///              so the search's decisions are those of exact evaluations;
///  AllRoots    every one of the N d roots (Aberth), certified by the trace identity; a
///              failed certificate falls back to a dense solve (counted);
///  Dense       a fresh dense solve per proposal (the reference).
enum class SwapEvaluation { Candidates, AllRoots, Dense };
/// "candidates", "all-roots", "dense".
std::string ToString(SwapEvaluation evaluation);
SwapEvaluation SwapEvaluationFromString(const std::string& name);

/// What the progress callback sees (every options.progress_every evaluations and at the end).
struct ArrangementProgress {
  long long evaluations = 0;  ///< swap evaluations so far
  long long budget = 0;       ///< options.evaluations (0: time budget only)
  double seconds = 0.0;       ///< wall time so far
  int restart = 0;            ///< greedy descent index / 0 for annealing
  double current = 0.0;       ///< cost of the current state
  double best = 0.0;          ///< best cost so far
};

/// AnalysisOptions with the critical flutter search (only the flutter point is needed).
AnalysisOptions default_flutter_options();

struct ArrangementOptions {
  SearchMethod method = SearchMethod::Annealing;
  std::uint64_t seed = 1;         ///< counter-based streams (statistics/counter_random.hpp)
  long long evaluations = 10000;  ///< swap-evaluation budget, >= 0 (0: seconds only)
  double seconds = 0.0;           ///< wall-time budget, >= 0 (0: none); one of the two > 0
  int restarts = 3;               ///< Greedy: descents after the first (from random orders)
  /// Greedy: a descent ends after this many proposals in a row without improvement
  /// (0: the number of free slot pairs).
  int stall = 0;
  /// Annealing: start temperature in cost units (0: automatic, the mean |delta cost| of 20
  /// trial swaps); it falls geometrically to initial * final_temperature_ratio.
  double initial_temperature = 0.0;
  double final_temperature_ratio = 1e-3;  ///< in (0, 1]
  int random_orders = 100;                ///< R: random feasible orders evaluated densely, >= 0
  SwapEvaluation swap = SwapEvaluation::Candidates;
  int candidates = 4;  ///< Candidates: m of eigen_swap.hpp (<= 2m modes refined per k), >= 1
  /// Response terms: re-solve each accepted state densely (else Woodbury-updated; the final
  /// state is always re-solved). Eigen terms are always re-decomposed densely on acceptance.
  bool recheck_accepted = false;
  int progress_every = 100;  ///< >= 1
  /// Called as stated above; return false to stop the search (result: the best so far).
  std::function<bool(const ArrangementProgress&)> progress;
  /// FlutterSpeed terms: the options of solve_flutter (default_flutter_options(): the
  /// critical search, FlutterSearchMode::Critical).
  AnalysisOptions flutter = default_flutter_options();

  /// Throws std::invalid_argument naming the field ("arrangement.evaluations = -1 ...").
  void validate() const;
};

/// The cost of one arrangement and its terms' natural values.
struct ArrangementValue {
  double cost = 0.0;          ///< sum weight * term cost (minimised)
  std::vector<double> terms;  ///< per term: max mu_bar / V_F (inf: none in range) / amplif.
};

/// One point of the convergence history.
struct HistoryPoint {
  long long evaluations = 0;
  double current = 0.0;  ///< cost of the current state after this evaluation
  double best = 0.0;     ///< best cost so far
};

struct ArrangementResult : Summary {
  std::vector<int> blade_of_slot;  ///< the optimised order (a permutation of 0 .. N-1)
  BladeRow row;                    ///< arranged_row(problem.row, blade_of_slot)
  ArrangementValue given;          ///< the given order (dense)
  ArrangementValue best_random;    ///< the best of R random feasible orders (dense; R = 0: NaN)
  std::vector<int> best_random_order;
  int random_orders = 0;            ///< R actually drawn (infeasible draws are redrawn, <= 50 R)
  ArrangementValue optimised;       ///< the final order, fresh dense solve
  double search_cost = 0.0;         ///< the search's own value of the final order
  double recheck_difference = 0.0;  ///< |search_cost - optimised.cost|, must be <= 1e-10
  /// Worst |swap evaluation - dense re-check| over the accepted states (eigen terms; and
  /// response terms with recheck_accepted).
  double max_accept_difference = 0.0;
  std::vector<HistoryPoint> history;  ///< at every new best and at the end
  long long evaluations = 0;          ///< swap evaluations done
  long long accepted = 0;
  long long rejected_unbalance = 0;  ///< proposals refused by the unbalance limit
  long long uncertified = 0;         ///< eigen swap evaluations without a certificate
  /// AllRoots (uncertified) / Candidates (not converged) evaluations redone densely.
  long long fallbacks = 0;
  /// Proposals accepted on their swap value but refused on the dense re-check (a Candidates
  /// value is a lower bound of the exact one, so the search decides on exact values).
  long long refused = 0;
  double unbalance = 0.0;  ///< of the optimised order
  bool feasible = true;    ///< the optimised order meets the unbalance limit
  /// Converged: recheck_difference <= 1e-10 (max(1, |cost|) relative) and feasible;
  /// NotConverged otherwise (the numbers are there, see message).
};

/// The search (the conventions above). Status InvalidInput names the field of a bad problem,
/// objective, constraint or option; the result's order is always a permutation that keeps
/// the fixed slots.
ArrangementResult optimise_arrangement(Problem& problem, const ArrangementObjective& objective,
                                       const ArrangementConstraints& constraints = {},
                                       const ArrangementOptions& options = {});

/// The exact value of one arrangement by fresh dense solves (the reference of every swap
/// evaluation). Throws std::invalid_argument for a bad objective or order.
ArrangementValue evaluate_arrangement(
    Problem& problem, const ArrangementObjective& objective, const std::vector<int>& blade_of_slot,
    const AnalysisOptions& flutter_options = default_flutter_options());

/// Slot s of the result holds row.blades[blade_of_slot[s]] (std::invalid_argument unless
/// blade_of_slot is a permutation of 0 .. N-1).
BladeRow arranged_row(const BladeRow& row, const std::vector<int>& blade_of_slot);

/// |sum_s masses[blade_of_slot[s]] e^{2 pi i s / N}|.
double unbalance(const std::vector<double>& masses, const std::vector<int>& blade_of_slot);

/// The identity order 0 .. n-1.
std::vector<int> given_order(int n);

}  // namespace bladerow
