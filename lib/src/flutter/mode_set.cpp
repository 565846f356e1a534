#include "flutter/mode_set.hpp"

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace bladerow::detail {

namespace {
void check_count(const SpectralModel& model, const ModeSet& set, int expected) {
  const int n = set.size();
  if (n == 0 || (expected > 0 && n != expected)) {
    std::ostringstream os;
    os << "eigen solver '" << model.path() << "' returned " << n << " modes";
    if (model.groups() > 1) os << " in group " << set.group;
    os << " at k = " << set.k;
    if (expected > 0) os << ", expected " << expected << " (as at the first k)";
    throw std::runtime_error(os.str());
  }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

std::vector<ModeSet> solve_row(const SpectralModel& model, AeroCache& aero, double k,
                               const std::vector<int>& expected, SolveCounters& counters) {
  const AeroTable& table = aero.table(k);
  const auto start = std::chrono::steady_clock::now();
  std::vector<ModeSet> sets = model.solve_all(k, table);
  counters.eigen_seconds += seconds_since(start);
  ++counters.eigen_solves;
  for (std::size_t g = 0; g < sets.size(); ++g) {
    check_count(model, sets[g], expected.empty() ? 0 : expected[g]);
  }
  return sets;
}

ModeSet solve_group(const SpectralModel& model, const AeroTable& table, int group, double k,
                    int expected, SolveCounters& counters) {
  const auto start = std::chrono::steady_clock::now();
  ModeSet set = model.solve(group, k, table);
  counters.eigen_seconds += seconds_since(start);
  ++counters.eigen_solves;
  check_count(model, set, expected);
  return set;
}

ModeSet reorder(ModeSet set, const std::vector<int>& order) {
  ModeSet out;
  out.k = set.k;
  out.group = set.group;
  out.vectors.resize(set.vectors.rows(), static_cast<Eigen::Index>(order.size()));
  for (std::size_t b = 0; b < order.size(); ++b) {
    const auto j = static_cast<std::size_t>(order[b]);
    out.gamma.push_back(set.gamma[j]);
    out.frequency.push_back(set.frequency[j]);
    out.dominant_r.push_back(set.dominant_r[j]);
    out.vectors.col(static_cast<Eigen::Index>(b)) = set.vectors.col(order[b]);
  }
  return out;
}

}  // namespace bladerow::detail
