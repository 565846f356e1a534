// [arrangement]: the order of the case's measured blades around the disk (arrangement_schema.hpp)
// that minimises the objective, by the library's swap search (arrangement/arrangement.hpp:
// low-rank swap evaluations, annealing or greedy descent, the final order re-solved densely).
//   arrangement.csv              slot,blade,mu,r_alpha,x_alpha,a,omega_h,omega_alpha,zeta_h,
//                                zeta_alpha  (blade = the input row placed in the slot)
//   arrangement_summary.csv      order,objective,value  (given / best-random / optimised)
//   arrangement_history.csv      evaluation,current_cost,best_cost
//   arrangement_eigenvalues.csv  order,k,mode,mu_bar,nu_bar      (least-stable: before/after)
//   arrangement_response.csv     order,R,omega_ratio,amplitude   (response: before/after)
#include "analysis_registry.hpp"
#include "arrangement_tables.hpp"
#include "bladerow/analysis.hpp"
#include "csv_writer.hpp"

namespace bladerow::cli {
namespace {

const std::vector<std::string> kSummaryColumns = {"order", "objective", "value"};
const std::vector<std::string> kHistoryColumns = {"evaluation", "current_cost", "best_cost"};
const std::vector<std::string> kEigenColumns = {"order", "k", "mode", "mu_bar", "nu_bar"};
const std::vector<std::string> kResponseColumns = {"order", "R", "omega_ratio", "amplitude"};

bool present(const RunSpec& run) {
  return run.arrangement.has_value();
}

void read(Reader& r, const Scope& s, RunSpec& run, bool& ok) {
  read_arrangement(r, s, run, ok);
}

double units(const RunSpec& run) {
  const ArrangementAnalysis& a = *run.arrangement;
  return static_cast<double>(a.evaluations + a.random_orders + 2);
}

ArrangementObjective objective_of(const ArrangementAnalysis& a) {
  switch (a.objective) {
    case ObjectiveKind::LeastStable:
      return ArrangementObjective::least_stable(a.k);
    case ObjectiveKind::FlutterSpeed:
      return ArrangementObjective::flutter_speed();
    case ObjectiveKind::Response:
      break;
  }
  FrequencyBand band;
  band.omega_min = a.omega_min;
  band.omega_max = a.omega_max;
  band.points = a.points;
  return ArrangementObjective::response(a.k.front(), a.engine_orders, band);
}

Problem problem_of(const RunSpec& run, const BladeRow& row) {
  Problem p{row, aero_source(run)};
  if (run.flutter) p.k_range = flutter_range(run.flutter->range);
  return p;
}

/// The search with the tool's progress (stage line, units per evaluation, Ctrl-C stops it).
ArrangementResult search(const AnalysisContext& ctx, Problem& p) {
  const ArrangementAnalysis& a = *ctx.run.arrangement;
  ArrangementConstraints c;
  c.fixed_slots = a.fixed_slots;
  c.unbalance_limit = a.unbalance_limit;
  ArrangementOptions o;
  o.method = a.search;
  o.seed = a.seed;
  o.evaluations = a.evaluations;
  o.random_orders = a.random_orders;
  o.swap = a.swap;
  long long reported = 0;
  const std::string stage = stage_prefix(ctx.run) + "arrangement: ";
  o.progress = [&](const ArrangementProgress& pr) {
    ctx.progress.stage(stage + std::to_string(pr.evaluations) + "/" + std::to_string(pr.budget) +
                       " swaps, best cost " + format_double(pr.best));
    ctx.progress.advance(static_cast<double>(pr.evaluations - reported));
    reported = pr.evaluations;
    return !interrupt_requested();
  };
  ctx.progress.stage(stage + "given order and " + std::to_string(a.random_orders) +
                     " random orders");
  ArrangementResult r = optimise_arrangement(p, objective_of(a), c, o);
  rethrow_interrupt();
  if (!r.IsSolutionUsable())
    throw std::runtime_error("[arrangement]: " + ToString(r.status) + ": " + r.message);
  ctx.progress.advance(static_cast<double>(a.random_orders + 2));
  return r;
}

void write_summary(const std::string& dir, ObjectiveKind kind, const ArrangementResult& r) {
  CsvWriter csv(table_path(dir, "arrangement_summary.csv"), kSummaryColumns);
  const auto row = [&](const char* order, const ArrangementValue& v) {
    csv.add(std::string(order)).add(ToString(kind));
    add_margin(csv, v.terms.empty() ? v.cost : v.terms.front());
    csv.end_row();
  };
  row("given", r.given);
  if (r.random_orders > 0) row("best-random", r.best_random);
  row("optimised", r.optimised);
  csv.close();
}

void write_history(const std::string& dir, const ArrangementResult& r) {
  CsvWriter csv(table_path(dir, "arrangement_history.csv"), kHistoryColumns);
  for (const HistoryPoint& h : r.history) {
    csv.add(static_cast<long>(h.evaluations));
    add_margin(csv, h.current);
    add_margin(csv, h.best);
    csv.end_row();
  }
  csv.close();
}

/// Every eigenvalue of the given and the optimised row at each k (the root loci before/after).
void write_eigenvalues(const std::string& dir, Problem& p, const ArrangementAnalysis& a,
                       const ArrangementResult& r) {
  CsvWriter csv(table_path(dir, "arrangement_eigenvalues.csv"), kEigenColumns);
  const BladeRow given = p.row;
  for (const auto& [order, row] :
       {std::pair<const char*, const BladeRow*>{"given", &given}, {"optimised", &r.row}}) {
    p.row = *row;
    for (const double k : a.k) {
      const ModesResult m = solve_all_modes(p, k);
      if (!m.IsSolutionUsable())
        throw std::runtime_error("[arrangement] eigenvalues: " + m.BriefReport());
      for (std::size_t i = 0; i < m.modes.modes.size(); ++i) {
        const ComplexFrequency& f = m.modes.modes[i].frequency;
        csv.add(std::string(order)).add(k).add(static_cast<int>(i)).add(f.mu_bar).add(f.nu_bar);
        csv.end_row();
      }
    }
  }
  p.row = given;
  csv.close();
}

/// The largest blade amplitude over the band, given and optimised row (response curves).
void write_responses(const std::string& dir, Problem& p, const ArrangementAnalysis& a,
                     const ArrangementResult& r) {
  CsvWriter csv(table_path(dir, "arrangement_response.csv"), kResponseColumns);
  p.band = {a.omega_min, a.omega_max, a.points};
  const BladeRow given = p.row;
  const int column = p.row.dof == DofModel::BendingOnly ? 0 : 1;
  for (const auto& [order, row] :
       {std::pair<const char*, const BladeRow*>{"given", &given}, {"optimised", &r.row}}) {
    p.row = *row;
    for (const int e : a.engine_orders) {
      WakeExcitation w;
      w.engine_order = e;
      const SweepResult s = solve_response_sweep(p, a.k.front(), w);
      if (!s.IsSolutionUsable())
        throw std::runtime_error("[arrangement] response: " + s.BriefReport());
      const std::vector<double> omega = p.band.ratios();
      for (std::size_t i = 0; i < s.responses.size(); ++i) {
        const double amp = s.responses[i].blades.col(column).cwiseAbs().maxCoeff();
        csv.add(std::string(order)).add(e).add(omega[i]).add(amp);
        csv.end_row();
      }
    }
  }
  p.row = given;
  csv.close();
}

void value_json(JsonWriter& j, const char* key, const ArrangementValue& v) {
  j.begin_object(key).value("cost", v.cost);
  j.begin_array("terms");
  for (const double t : v.terms) j.value("", t);
  j.end_array().end_object();
}

void result_json(JsonWriter& j, const ArrangementAnalysis& a, const ArrangementResult& r,
                 double given_unbalance) {
  j.value("status", ToString(r.status)).value("message", r.message);
  j.value("method", ToString(a.search) + " over pairwise swaps, each evaluated by " +
                        ToString(a.swap) +
                        " low-rank updates of the current decomposition; every accepted state "
                        "re-decomposed densely, the final order re-solved from scratch");
  j.value("seed", std::to_string(a.seed)).value("budget", static_cast<long>(a.evaluations));
  j.value("evaluations", static_cast<long>(r.evaluations));
  j.value("accepted", static_cast<long>(r.accepted));
  j.value("rejected_unbalance", static_cast<long>(r.rejected_unbalance));
  j.value("uncertified_evaluations", static_cast<long>(r.uncertified));
  j.value("fallbacks", static_cast<long>(r.fallbacks));
  j.value("refused_on_recheck", static_cast<long>(r.refused));
  j.value("search_cost", r.search_cost).value("recheck_difference", r.recheck_difference);
  j.value("max_accept_difference", r.max_accept_difference);
  j.value("random_orders", r.random_orders);
  value_json(j, "given", r.given);
  if (r.random_orders > 0) value_json(j, "best_random", r.best_random);
  value_json(j, "optimised", r.optimised);
  j.begin_array("fixed_slots");
  for (const int s : a.fixed_slots) j.value("", s);
  j.end_array();
  if (a.unbalance_limit)
    j.value("unbalance_limit", *a.unbalance_limit);
  else
    j.null("unbalance_limit");
  j.value("unbalance_given", given_unbalance).value("unbalance", r.unbalance);
  j.value("feasible", r.feasible).value("seconds", r.seconds);
}

std::string run(const AnalysisContext& ctx, JsonWriter& j) {
  const ArrangementAnalysis& a = *ctx.run.arrangement;
  Problem p = problem_of(ctx.run, ctx.row);
  const ArrangementResult r = search(ctx, p);
  ctx.progress.stage(stage_prefix(ctx.run) + "arrangement: tables");
  write_arrangement_table(table_path(ctx.dir, "arrangement.csv"), ctx.row, r.blade_of_slot);
  write_summary(ctx.dir, a.objective, r);
  write_history(ctx.dir, r);
  std::vector<std::string> tables = {"arrangement.csv", "arrangement_summary.csv",
                                     "arrangement_history.csv"};
  if (a.objective == ObjectiveKind::LeastStable) {
    write_eigenvalues(ctx.dir, p, a, r);
    tables.push_back("arrangement_eigenvalues.csv");
  } else if (a.objective == ObjectiveKind::Response) {
    write_responses(ctx.dir, p, a, r);
    tables.push_back("arrangement_response.csv");
  }
  std::vector<double> masses;
  for (const BladeProperties& b : ctx.row.blades) masses.push_back(b.mu);
  j.begin_object("arrangement");
  j.value("objective", ToString(a.objective));
  result_json(j, a, r, unbalance(masses, given_order(ctx.row.size())));
  tables_json(j, tables);
  j.end_object();
  return "";
}

void describe(JsonWriter& j) {
  describe_table(j, "arrangement.csv", "the optimised arrangement: slot -> measured blade",
                 {{"slot", "s = 0 .. N-1, the position around the disk"},
                  {"blade", "the input row (of the case's explicit table) placed in slot s"},
                  {"mu", "its properties, as blades.csv"}});
  describe_table(j, "arrangement_summary.csv", "the objective of three orders",
                 {{"order", "given | best-random | optimised"},
                  {"objective", "least-stable | flutter-speed | response"},
                  {"value",
                   "least-stable: largest mu_bar over the k values; flutter-speed: "
                   "V_F/(b omega0) (empty: no flutter in the k range); response: the "
                   "largest blade amplitude over the mean-blade tuned row's"}});
  describe_table(j, "arrangement_history.csv", "the search's convergence",
                 {{"evaluation", "swap evaluations so far"},
                  {"current_cost",
                   "cost of the current state (minimised; flutter-speed: "
                   "1/V_F)"},
                  {"best_cost", "best cost so far"}});
  describe_table(j, "arrangement_eigenvalues.csv", "every eigenvalue, given and optimised",
                 {{"order", "given | optimised"}, {"mu_bar", "> 0 unstable"}});
  describe_table(j, "arrangement_response.csv", "largest blade amplitude over the band",
                 {{"order", "given | optimised"}, {"amplitude", "max_s |alpha_s| per w/V"}});
}

}  // namespace

const Analysis& arrangement_analysis() {
  static const Analysis a{"arrangement",
                          {"arrangement.csv", "arrangement_summary.csv", "arrangement_history.csv",
                           "arrangement_eigenvalues.csv", "arrangement_response.csv"},
                          present,
                          read,
                          units,
                          run,
                          nullptr,
                          describe};
  return a;
}

}  // namespace bladerow::cli
