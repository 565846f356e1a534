// optimise_arrangement (arrangement/arrangement.hpp): greedy descents with restarts or
// simulated annealing over pairwise swaps of the free slots, on detail::ObjectiveState.
//
// Random numbers: counter-based (statistics/counter_random.hpp), stream id 1 for the random
// orders, 2 for the search's proposals and acceptance draws, 3 + i for greedy restart i's
// start order; every draw is counter_uniform({sample_seed(seed, id), draw, 0, 0}), so a seed
// fixes the whole search (bit for bit on one platform, time budgets aside).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include "arrangement/objective_state.hpp"
#include "bladerow/operators/singular_system_error.hpp"
#include "bladerow/statistics/counter_random.hpp"

namespace bladerow {

namespace {

using Clock = std::chrono::steady_clock;
using cd = std::complex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

class Stream {
 public:
  Stream(std::uint64_t seed, std::uint64_t id) : seed_(sample_seed(seed, id)) {}
  double uniform() { return counter_uniform(CounterKey{seed_, count_++, 0, 0}); }
  /// Uniform in [0, m).
  int below(int m) { return std::min(static_cast<int>((1.0 - uniform()) * m), m - 1); }

 private:
  std::uint64_t seed_;
  std::uint64_t count_ = 0;
};

struct Setup {
  std::vector<int> free;  // slots that may move
  std::vector<double> masses;
  std::optional<double> limit;
  std::vector<cd> phase;  // e^{2 pi i s / N}
};

Setup make_setup(const Problem& problem, const ArrangementConstraints& c) {
  const int n = problem.row.size();
  Setup s;
  std::vector<char> fixed(static_cast<std::size_t>(n), 0);
  for (std::size_t i = 0; i < c.fixed_slots.size(); ++i) {
    const int slot = c.fixed_slots[i];
    const std::string field =
        "arrangement.fixed_slots[" + std::to_string(i) + "] = " + std::to_string(slot);
    if (slot < 0 || slot >= n) {
      throw std::invalid_argument(field + " is not a slot (0 .. " + std::to_string(n - 1) + ")");
    }
    if (fixed[static_cast<std::size_t>(slot)]) throw std::invalid_argument(field + " repeats");
    fixed[static_cast<std::size_t>(slot)] = 1;
  }
  for (int slot = 0; slot < n; ++slot) {
    if (!fixed[static_cast<std::size_t>(slot)]) s.free.push_back(slot);
  }
  if (c.masses.empty()) {
    for (const auto& b : problem.row.blades) s.masses.push_back(b.mu);
  } else {
    if (static_cast<int>(c.masses.size()) != n) {
      throw std::invalid_argument("arrangement.masses has " + std::to_string(c.masses.size()) +
                                  " values, the row " + std::to_string(n) + " blades");
    }
    for (std::size_t i = 0; i < c.masses.size(); ++i) {
      if (!(c.masses[i] > 0.0) || !std::isfinite(c.masses[i])) {
        throw std::invalid_argument("arrangement.masses[" + std::to_string(i) + "] = " +
                                    std::to_string(c.masses[i]) + " must be > 0 and finite");
      }
    }
    s.masses = c.masses;
  }
  if (c.unbalance_limit && !(*c.unbalance_limit >= 0.0 && std::isfinite(*c.unbalance_limit))) {
    throw std::invalid_argument("arrangement.unbalance_limit = " +
                                std::to_string(*c.unbalance_limit) + " must be >= 0 and finite");
  }
  s.limit = c.unbalance_limit;
  const double pi = std::acos(-1.0);
  for (int slot = 0; slot < n; ++slot) s.phase.push_back(std::polar(1.0, 2.0 * pi * slot / n));
  return s;
}

cd unbalance_sum(const Setup& setup, const std::vector<int>& order) {
  cd u = 0.0;
  for (std::size_t s = 0; s < order.size(); ++s) {
    u += setup.masses[static_cast<std::size_t>(order[s])] * setup.phase[s];
  }
  return u;
}

bool feasible(const Setup& setup, cd u) {
  return !setup.limit || std::abs(u) <= *setup.limit;
}

// A random order of the free slots (Fisher-Yates), redrawn until feasible (<= tries draws).
std::optional<std::vector<int>> random_order(const Setup& setup, int n, Stream& rng, int tries) {
  for (int t = 0; t < tries; ++t) {
    std::vector<int> order = given_order(n);
    for (std::size_t i = setup.free.size(); i > 1; --i) {
      const std::size_t j = static_cast<std::size_t>(rng.below(static_cast<int>(i)));
      std::swap(order[static_cast<std::size_t>(setup.free[i - 1])],
                order[static_cast<std::size_t>(setup.free[j])]);
    }
    if (feasible(setup, unbalance_sum(setup, order))) return order;
  }
  return std::nullopt;
}

// The shared state of one search: budgets, counters, the best feasible order, history.
struct Search {
  Search(Problem& p, const ArrangementObjective& obj, const ArrangementOptions& o, const Setup& s,
         ArrangementResult& r)
      : problem(p), objective(obj), options(o), setup(s), result(r) {}
  Problem& problem;
  const ArrangementObjective& objective;
  const ArrangementOptions& options;
  const Setup& setup;
  ArrangementResult& result;
  Clock::time_point start = Clock::now();
  detail::EvaluationCounters counters;
  std::vector<int> best_order;
  double best_cost = kInf;
  bool stopped = false;

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  bool budget_left() const {
    if (stopped) return false;
    if (options.evaluations > 0 && result.evaluations >= options.evaluations) return false;
    return !(options.seconds > 0.0 && elapsed() >= options.seconds);
  }
  // Fraction of the budget used (annealing schedule).
  double used() const {
    double f = 0.0;
    if (options.evaluations > 0) f = static_cast<double>(result.evaluations) / options.evaluations;
    if (options.seconds > 0.0) f = std::max(f, elapsed() / options.seconds);
    return std::min(f, 1.0);
  }
  void note(const detail::ObjectiveState& st, cd u, int restart) {
    const double cost = st.value().cost;
    const bool better = feasible(setup, u) && cost < best_cost;
    if (better) {
      best_cost = cost;
      best_order = st.order();
    }
    const bool tick = result.evaluations % options.progress_every == 0;
    if (better || tick) result.history.push_back({result.evaluations, cost, best_cost});
    if (tick && options.progress) {
      const ArrangementProgress p{result.evaluations, options.evaluations, elapsed(), restart, cost,
                                  best_cost};
      if (!options.progress(p)) stopped = true;
    }
  }
  // Draws a swap of two free slots holding different blades that the unbalance limit allows
  // (while the state is infeasible: only swaps that lower the unbalance). False: none drawn.
  bool propose(Stream& rng, const detail::ObjectiveState& st, cd u, int& a, int& b, cd& u_new) {
    const int f = static_cast<int>(setup.free.size());
    a = setup.free[static_cast<std::size_t>(rng.below(f))];
    b = setup.free[static_cast<std::size_t>(rng.below(f - 1))];
    if (b == a) b = setup.free.back();
    const auto& row = st.row();
    if (row.blades[static_cast<std::size_t>(a)] == row.blades[static_cast<std::size_t>(b)]) {
      return false;
    }
    const double ma = setup.masses[static_cast<std::size_t>(st.order()[a])];
    const double mb = setup.masses[static_cast<std::size_t>(st.order()[b])];
    u_new = u + (mb - ma) * (setup.phase[static_cast<std::size_t>(a)] -
                             setup.phase[static_cast<std::size_t>(b)]);
    const bool ok = feasible(setup, u) ? feasible(setup, u_new) : std::abs(u_new) < std::abs(u);
    if (!ok) ++result.rejected_unbalance;
    return ok;
  }
  // Free-slot pairs: the greedy stall default; 100 times that many draws in a row without a
  // proposal end a search (equal blades everywhere, or the unbalance limit).
  long long pairs() const {
    const auto f = static_cast<long long>(setup.free.size());
    return f * (f - 1) / 2;
  }
  // propose() until a proposal is drawn (true) or the budget is spent or 100 max(pairs, 1)
  // draws in a row gave none (false).
  bool next_proposal(Stream& rng, const detail::ObjectiveState& st, cd u, int& a, int& b,
                     cd& u_new) {
    const long long limit = 100 * std::max(pairs(), 1LL);
    for (long long idle = 0; idle < limit && budget_left(); ++idle) {
      if (propose(rng, st, u, a, b, u_new)) return true;
    }
    return false;
  }
  // Evaluates the proposal a <-> b and accepts it when accept(delta cost, u) says so (always
  // while the state is infeasible), u one uniform draw per proposal. A swap value is exact or,
  // for Candidates, a lower bound of the exact one (its roots are exact eigenvalues), so a
  // refusal on it stands; an acceptance is decided again on the dense re-check with the same
  // u (ObjectiveState::accept). True when accepted.
  template <typename Accept>
  bool step(detail::ObjectiveState& st, Stream& rng, int a, int b, cd& u, cd u_new, Accept accept) {
    const ArrangementValue v = st.evaluate_swap(a, b, counters);
    ++result.evaluations;
    const double draw = rng.uniform();
    const double current = st.value().cost;
    const bool infeasible = !feasible(setup, u);
    if (!infeasible && !accept(v.cost - current, draw)) return false;
    const bool take = st.accept(
        a, b, v, counters, [&](double cost) { return infeasible || accept(cost - current, draw); });
    if (take) {
      u = u_new;
      ++result.accepted;
    }
    return take;
  }
};

// Greedy descents: the first from the given order, `restarts` more from random feasible
// orders; a descent ends after `stall` proposals in a row without improvement.
void run_greedy(Search& search, std::vector<int> start) {
  const auto& o = search.options;
  const long long stall = o.stall > 0 ? o.stall : std::max(search.pairs(), 1LL);
  Stream rng(o.seed, 2);
  const int n = search.problem.row.size();
  for (int restart = 0; restart <= o.restarts && search.budget_left(); ++restart) {
    if (restart > 0) {
      Stream start_rng(o.seed, 3 + static_cast<std::uint64_t>(restart));
      auto order = random_order(search.setup, n, start_rng, 50);
      if (!order) break;
      start = *order;
    }
    detail::ObjectiveState st(search.problem, search.objective, o, start);
    cd u = unbalance_sum(search.setup, st.order());
    search.note(st, u, restart);
    long long fails = 0;
    int a = 0, b = 0;
    cd u_new;
    while (fails < stall && search.next_proposal(rng, st, u, a, b, u_new)) {
      const double tol = 1e-14 * std::max(1.0, std::abs(st.value().cost));
      const bool took =
          search.step(st, rng, a, b, u, u_new, [&](double delta, double) { return delta < -tol; });
      fails = took ? 0 : fails + 1;
      search.note(st, u, restart);
    }
  }
}

// Simulated annealing from the given order: T = T0 ratio^(budget used), Metropolis
// acceptance exp(-delta / T); T0 automatic from 20 trial swaps (counted as evaluations).
void run_annealing(Search& search, std::vector<int> start) {
  const auto& o = search.options;
  Stream rng(o.seed, 2);
  detail::ObjectiveState st(search.problem, search.objective, o, std::move(start));
  cd u = unbalance_sum(search.setup, st.order());
  search.note(st, u, 0);
  double t0 = o.initial_temperature;
  if (!(t0 > 0.0)) {
    double sum = 0.0;
    int count = 0;
    for (int trial = 0; trial < 20 * 100 && count < 20 && search.budget_left(); ++trial) {
      int a = 0, b = 0;
      cd u_new;
      if (!search.propose(rng, st, u, a, b, u_new)) continue;
      const ArrangementValue v = st.evaluate_swap(a, b, search.counters);
      ++search.result.evaluations;
      sum += std::abs(v.cost - st.value().cost);
      ++count;
    }
    t0 = count > 0 && sum > 0.0 ? sum / count : 1e-12 * std::max(1.0, std::abs(st.value().cost));
  }
  int a = 0, b = 0;
  cd u_new;
  while (search.next_proposal(rng, st, u, a, b, u_new)) {
    const double t = t0 * std::pow(o.final_temperature_ratio, search.used());
    search.step(st, rng, a, b, u, u_new, [&](double delta, double draw) {
      return delta <= 0.0 || draw < std::exp(-delta / t);
    });
    search.note(st, u, 0);
  }
}

void random_orders(Search& search, const std::vector<int>& given) {
  ArrangementResult& r = search.result;
  r.best_random.cost = std::numeric_limits<double>::quiet_NaN();
  Stream rng(search.options.seed, 1);
  const int n = search.problem.row.size();
  const long long tries = 50LL * search.options.random_orders;
  for (long long t = 0; t < tries && r.random_orders < search.options.random_orders; ++t) {
    auto order = random_order(search.setup, n, rng, 1);
    if (!order) continue;
    ++r.random_orders;
    const ArrangementValue v =
        detail::dense_value(search.problem, search.objective,
                            arranged_row(search.problem.row, *order), search.options.flutter);
    if (r.random_orders == 1 || v.cost < r.best_random.cost) {
      r.best_random = v;
      r.best_random_order = *order;
    }
  }
  if (r.random_orders == 0) r.best_random_order = given;
}

void run_search(Problem& problem, const ArrangementObjective& objective,
                const ArrangementConstraints& constraints, const ArrangementOptions& options,
                ArrangementResult& r) {
  std::string error;
  if (!problem.IsValid(&error)) throw std::invalid_argument(error);
  options.validate();
  detail::validate_objective(problem, objective);
  const Setup setup = make_setup(problem, constraints);
  const int n = problem.row.size();
  const std::vector<int> given = given_order(n);
  r.given = detail::dense_value(problem, objective, problem.row, options.flutter);
  Search search(problem, objective, options, setup, r);
  random_orders(search, given);
  search.start = Clock::now();
  if (setup.free.size() < 2) {
    detail::ObjectiveState st(problem, objective, options, given);
    search.note(st, unbalance_sum(setup, given), 0);
  } else if (options.method == SearchMethod::Greedy) {
    run_greedy(search, given);
  } else {
    run_annealing(search, given);
  }
  r.uncertified = search.counters.uncertified;
  r.fallbacks = search.counters.fallbacks;
  r.refused = search.counters.refused;
  r.max_accept_difference = search.counters.max_accept_difference;
  r.feasible = !search.best_order.empty();
  r.blade_of_slot = r.feasible ? search.best_order : given;
  r.search_cost = r.feasible ? search.best_cost : r.given.cost;
  r.row = arranged_row(problem.row, r.blade_of_slot);
  r.optimised = detail::dense_value(problem, objective, r.row, options.flutter);  // fresh
  r.recheck_difference = std::abs(r.search_cost - r.optimised.cost);
  r.unbalance = std::abs(unbalance_sum(setup, r.blade_of_slot));
  r.history.push_back({r.evaluations, r.search_cost, r.search_cost});
  const bool exact = r.recheck_difference <= 1e-10 * std::max(1.0, std::abs(r.optimised.cost));
  r.status = exact && r.feasible ? Status::Converged : Status::NotConverged;
  r.message = "cost " + std::to_string(r.given.cost) + " (given) -> " +
              std::to_string(r.optimised.cost) + " (optimised) after " +
              std::to_string(r.evaluations) + " swap evaluations, " + std::to_string(r.accepted) +
              " accepted";
  if (!r.feasible) r.message += "; no order met the unbalance limit";
  if (!exact) r.message += "; the re-check differs by " + std::to_string(r.recheck_difference);
  if (search.stopped) r.message += "; stopped by the progress callback";
}

}  // namespace

ArrangementResult optimise_arrangement(Problem& problem, const ArrangementObjective& objective,
                                       const ArrangementConstraints& constraints,
                                       const ArrangementOptions& options) {
  const Clock::time_point t0 = Clock::now();
  ArrangementResult r;
  r.path = "arrangement-" + ToString(options.swap);
  r.reason = ToString(options.method);
  try {
    run_search(problem, objective, constraints, options, r);
  } catch (const std::invalid_argument& e) {
    r.status = Status::InvalidInput;
    r.message = e.what();
  } catch (const std::out_of_range& e) {
    r.status = Status::InvalidInput;
    r.message = e.what();
  } catch (const std::domain_error& e) {
    r.status = Status::InvalidInput;
    r.message = e.what();
  } catch (const SingularSystemError& e) {
    r.status = Status::Singular;
    r.message = e.what();
  } catch (const std::bad_alloc&) {
    r.status = Status::OutOfMemory;
    r.message = "out of memory";
  } catch (const std::exception& e) {
    r.status = Status::Failed;
    r.message = e.what();
  } catch (...) {
    r.status = Status::Failed;
    r.message = "unknown exception";
  }
  if (r.blade_of_slot.empty()) r.blade_of_slot = given_order(problem.row.size());
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace bladerow
