#include "bladerow/fast/mistuned_set.hpp"

#include <map>
#include <stdexcept>
#include <tuple>

namespace bladerow {

namespace {
using Key = std::tuple<double, double, double, double, double, double, double, double>;
Key key(const BladeProperties& b) {
  return {b.mu, b.r_alpha, b.x_alpha, b.a, b.omega_h, b.omega_alpha, b.zeta_h, b.zeta_alpha};
}
}  // namespace

BladeProperties most_common_blade(const BladeRow& row) {
  if (row.blades.empty()) throw std::invalid_argument("most_common_blade: the row is empty");
  std::map<Key, std::pair<int, int>> count;  // key -> (count, first index)
  for (int s = 0; s < row.size(); ++s) {
    auto [it, inserted] = count.try_emplace(key(row.blades[s]), 0, s);
    ++it->second.first;
  }
  int best = -1, best_count = 0;
  for (const auto& [k, v] : count) {
    if (v.first > best_count || (v.first == best_count && v.second < best)) {
      best_count = v.first;
      best = v.second;
    }
  }
  return row.blades[static_cast<std::size_t>(best)];
}

std::vector<int> mistuned_blades(const BladeRow& row, const BladeProperties& reference) {
  std::vector<int> out;
  for (int s = 0; s < row.size(); ++s) {
    if (row.blades[s] != reference) out.push_back(s);
  }
  return out;
}

}  // namespace bladerow
