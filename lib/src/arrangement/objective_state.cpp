#include "arrangement/objective_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "bladerow/analysis.hpp"
#include "structure/mean_blade.hpp"

namespace bladerow::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string term_name(std::size_t i) {
  return "objective.terms[" + std::to_string(i) + "]";
}

// The field-wise mean of the measured blades on their common axis (required; the mean of the
// equal a_s could differ from them by rounding): the tuned reference of the amplification.
BladeProperties mean_blade_on_axis(const BladeRow& row) {
  BladeProperties m = mean_blade(row);
  m.a = row.blades.front().a;
  return m;
}

double axis_of(const BladeRow& row) {
  return row.blades.front().a;
}

double flutter_speed(Problem& problem, const BladeRow& row, const AnalysisOptions& options) {
  Problem p = problem;
  p.row = row;
  const FlutterResult r = solve_flutter(p, options);
  if (!r.IsSolutionUsable()) {
    throw std::runtime_error("flutter-speed objective: the flutter search failed: " + r.message);
  }
  const std::optional<double> v = r.flutter_speed();
  return v ? *v : kInf;
}

double max_ratio(const std::vector<double>& peaks, const std::vector<double>& reference) {
  double best = 0.0;
  for (std::size_t e = 0; e < peaks.size(); ++e) best = std::max(best, peaks[e] / reference[e]);
  return best;
}

BladeRow swapped(const BladeRow& row, int a, int b) {
  BladeRow r = row;
  std::swap(r.blades[static_cast<std::size_t>(a)], r.blades[static_cast<std::size_t>(b)]);
  return r;
}

}  // namespace

void validate_objective(const Problem& problem, const ArrangementObjective& objective) {
  if (objective.terms.empty()) throw std::invalid_argument("objective.terms is empty");
  const int n = problem.row.size();
  for (std::size_t i = 0; i < objective.terms.size(); ++i) {
    const ObjectiveTerm& t = objective.terms[i];
    if (!(t.weight > 0.0) || !std::isfinite(t.weight)) {
      throw std::invalid_argument(term_name(i) + ".weight = " + std::to_string(t.weight) +
                                  " must be > 0 and finite");
    }
    for (double k : t.k) {
      if (!(k > 0.0) || !std::isfinite(k)) {
        throw std::invalid_argument(term_name(i) + ".k = " + std::to_string(k) +
                                    " must be > 0 and finite");
      }
    }
    if (t.kind == ObjectiveKind::LeastStable && t.k.empty()) {
      throw std::invalid_argument(term_name(i) + ".k: least-stable needs at least one k");
    }
    if (t.kind == ObjectiveKind::Response) {
      if (t.k.size() != 1) {
        throw std::invalid_argument(term_name(i) + ".k: response needs exactly one k (got " +
                                    std::to_string(t.k.size()) + ")");
      }
      if (t.engine_orders.empty()) {
        throw std::invalid_argument(term_name(i) + ".engine_orders is empty");
      }
      for (int e : t.engine_orders) {
        if (e < 0 || e >= n) {
          throw std::invalid_argument(term_name(i) + ".engine_orders: " + std::to_string(e) +
                                      " is outside [0, " + std::to_string(n) + ")");
        }
      }
      (void)t.band.ratios();  // throws naming the band's field
    }
  }
  if (!has_common_elastic_axis(problem.row)) {
    throw std::invalid_argument(
        "problem.row: the blades' elastic axes a differ (the arrangement needs a common axis)");
  }
}

double objective_cost(const ArrangementObjective& objective, const std::vector<double>& terms) {
  double cost = 0.0;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const ObjectiveTerm& t = objective.terms[i];
    const double c = t.kind == ObjectiveKind::FlutterSpeed
                         ? (std::isinf(terms[i]) ? 0.0 : 1.0 / terms[i])
                         : terms[i];
    cost += t.weight * c;
  }
  return cost;
}

ArrangementValue dense_value(Problem& problem, const ArrangementObjective& objective,
                             const BladeRow& row, const AnalysisOptions& flutter_options) {
  ArrangementValue value;
  const int n = row.size();
  for (const ObjectiveTerm& t : objective.terms) {
    if (t.kind == ObjectiveKind::LeastStable) {
      double best = -kInf;
      for (double k : t.k) {
        const AeroTable& table = problem.aero.table(n, axis_of(row), k);
        const PhysicalAero aero = physical_aero(row, table, k);
        best = std::max(best, dense_max_mu_bar(row, table, aero));
      }
      value.terms.push_back(best);
    } else if (t.kind == ObjectiveKind::Response) {
      const double k = t.k.front();
      const PhysicalAero aero = physical_aero(row, problem.aero.table(n, axis_of(row), k), k);
      const std::vector<double> ratios = t.band.ratios();
      const BladeRow tuned = make_tuned_row(n, mean_blade_on_axis(row), row.dof);
      value.terms.push_back(max_ratio(dense_response_peaks(row, aero, t.engine_orders, ratios),
                                      dense_response_peaks(tuned, aero, t.engine_orders, ratios)));
    } else {
      value.terms.push_back(flutter_speed(problem, row, flutter_options));
    }
  }
  value.cost = objective_cost(objective, value.terms);
  return value;
}

struct ObjectiveState::Term {
  ObjectiveTerm spec;
  std::vector<AeroTable> tables;    // LeastStable: per k; Response: the one k
  std::vector<PhysicalAero> aeros;  // idem
  std::vector<EigenSwapState> eigen;
  std::unique_ptr<ResponseSwapState> response;
  std::vector<double> reference;  // Response: the tuned mean-blade peaks per engine order
  std::vector<double> ratios;
  double value = 0.0;
};

ObjectiveState::ObjectiveState(Problem& problem, const ArrangementObjective& objective,
                               const ArrangementOptions& options, std::vector<int> blade_of_slot)
    : problem_(&problem),
      objective_(objective),
      options_(options),
      order_(std::move(blade_of_slot)),
      row_(arranged_row(problem.row, order_)) {
  build_terms();
}

ObjectiveState::~ObjectiveState() = default;
ObjectiveState::ObjectiveState(ObjectiveState&&) noexcept = default;
ObjectiveState& ObjectiveState::operator=(ObjectiveState&&) noexcept = default;

void ObjectiveState::build_terms() {
  const int n = row_.size();
  value_.terms.clear();
  for (const ObjectiveTerm& spec : objective_.terms) {
    auto term = std::make_unique<Term>();
    term->spec = spec;
    if (spec.kind == ObjectiveKind::LeastStable) {
      term->value = -kInf;
      for (double k : spec.k) {
        term->tables.push_back(problem_->aero.table(n, axis_of(row_), k));
        term->aeros.push_back(physical_aero(row_, term->tables.back(), k));
        term->eigen.emplace_back(row_, term->tables.back(), term->aeros.back());
        term->value = std::max(term->value, term->eigen.back().max_mu_bar());
      }
    } else if (spec.kind == ObjectiveKind::Response) {
      const double k = spec.k.front();
      term->tables.push_back(problem_->aero.table(n, axis_of(row_), k));
      term->aeros.push_back(physical_aero(row_, term->tables.back(), k));
      term->ratios = spec.band.ratios();
      const BladeRow tuned = make_tuned_row(n, mean_blade_on_axis(row_), row_.dof);
      term->reference =
          dense_response_peaks(tuned, term->aeros.back(), spec.engine_orders, term->ratios);
      term->response = std::make_unique<ResponseSwapState>(row_, term->aeros.back(),
                                                           spec.engine_orders, term->ratios);
      term->value = max_ratio(term->response->peaks(), term->reference);
    } else {
      term->value = flutter_speed(*problem_, row_, options_.flutter);
    }
    value_.terms.push_back(term->value);
    terms_.push_back(std::move(term));
  }
  value_.cost = objective_cost(objective_, value_.terms);
}

ArrangementValue ObjectiveState::evaluate_swap(int slot_a, int slot_b,
                                               EvaluationCounters& counters) {
  ArrangementValue value;
  EigenSwapOptions eo;
  eo.candidates = options_.candidates;
  eo.all_roots = options_.swap == SwapEvaluation::AllRoots;
  for (const auto& term : terms_) {
    if (term->spec.kind == ObjectiveKind::LeastStable) {
      double best = -kInf;
      for (std::size_t i = 0; i < term->eigen.size(); ++i) {
        if (options_.swap == SwapEvaluation::Dense) {
          best = std::max(best, dense_max_mu_bar(swapped(row_, slot_a, slot_b), term->tables[i],
                                                 term->aeros[i]));
          continue;
        }
        const EigenSwapResult r = term->eigen[i].evaluate_swap(slot_a, slot_b, eo);
        if (eo.all_roots ? !r.certified : !r.converged) {
          ++counters.fallbacks;
          best = std::max(best, dense_max_mu_bar(swapped(row_, slot_a, slot_b), term->tables[i],
                                                 term->aeros[i]));
        } else {
          if (!eo.all_roots) ++counters.uncertified;
          best = std::max(best, r.mu_bar);
        }
      }
      value.terms.push_back(best);
    } else if (term->spec.kind == ObjectiveKind::Response) {
      value.terms.push_back(
          max_ratio(term->response->evaluate_swap(slot_a, slot_b), term->reference));
    } else {
      value.terms.push_back(
          flutter_speed(*problem_, swapped(row_, slot_a, slot_b), options_.flutter));
    }
  }
  value.cost = objective_cost(objective_, value.terms);
  return value;
}

bool ObjectiveState::accept(int slot_a, int slot_b, const ArrangementValue& proposal,
                            EvaluationCounters& counters,
                            const std::function<bool(double)>& decide) {
  const BladeRow row = swapped(row_, slot_a, slot_b);
  // The eigen terms' dense re-check first: nothing changes if the decision is no.
  std::vector<std::vector<EigenSwapState>> fresh(terms_.size());
  std::vector<double> values = proposal.terms;
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    const Term& term = *terms_[t];
    if (term.spec.kind != ObjectiveKind::LeastStable) continue;
    double best = -kInf;
    for (std::size_t i = 0; i < term.eigen.size(); ++i) {
      fresh[t].emplace_back(row, term.tables[i], term.aeros[i]);
      best = std::max(best, fresh[t].back().max_mu_bar());
    }
    counters.max_accept_difference =
        std::max(counters.max_accept_difference, std::abs(best - proposal.terms[t]));
    values[t] = best;
  }
  if (!decide(objective_cost(objective_, values))) {
    ++counters.refused;
    return false;
  }
  std::swap(order_[static_cast<std::size_t>(slot_a)], order_[static_cast<std::size_t>(slot_b)]);
  row_ = row;
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    Term& term = *terms_[t];
    if (term.spec.kind == ObjectiveKind::LeastStable) {
      term.eigen = std::move(fresh[t]);
    } else if (term.spec.kind == ObjectiveKind::Response) {
      if (options_.recheck_accepted) {
        term.response = std::make_unique<ResponseSwapState>(row_, term.aeros.front(),
                                                            term.spec.engine_orders, term.ratios);
      } else {
        term.response->apply_swap(slot_a, slot_b);
      }
      values[t] = max_ratio(term.response->peaks(), term.reference);
      if (options_.recheck_accepted) {
        counters.max_accept_difference =
            std::max(counters.max_accept_difference, std::abs(values[t] - proposal.terms[t]));
      }
    }
    term.value = values[t];
    value_.terms[t] = term.value;
  }
  value_.cost = objective_cost(objective_, value_.terms);
  return true;
}

}  // namespace bladerow::detail
