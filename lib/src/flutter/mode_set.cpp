#include "flutter/mode_set.hpp"

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace bladerow::detail {

ModeSet solve_modes(const BladeRow& row, AeroCache& aero, const EigenStrategy& eigen, double k,
                    int expected_modes, SolveCounters& counters) {
  const AeroTable& table = aero.table(k);
  const auto start = std::chrono::steady_clock::now();
  EigenResult result = eigen.solve(row, table);
  counters.eigen_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++counters.eigen_solves;
  const int n = static_cast<int>(result.modes.size());
  if (n == 0 || (expected_modes > 0 && n != expected_modes)) {
    std::ostringstream os;
    os << "eigen strategy '" << eigen.name << "' returned " << n << " modes at k = " << k;
    if (expected_modes > 0) os << ", expected " << expected_modes << " (as at the first k)";
    throw std::runtime_error(os.str());
  }
  ModeSet set;
  set.k = k;
  const Eigen::Index length = result.modes.front().blades.size();
  set.vectors.resize(length, n);
  set.gamma.reserve(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const Eigenmode& m = result.modes[static_cast<std::size_t>(j)];
    const double norm = m.blades.norm();
    if (m.blades.size() != length || !(norm > 0.0) || !std::isfinite(norm)) {
      std::ostringstream os;
      os << "eigen strategy '" << eigen.name << "': mode " << j << " at k = " << k
         << " has no finite, non-zero blade amplitudes of size " << length;
      throw std::runtime_error(os.str());
    }
    set.gamma.push_back(m.gamma);
    set.vectors.col(j) = Eigen::Map<const Eigen::VectorXcd>(m.blades.data(), length) / norm;
  }
  set.modes = std::move(result.modes);
  return set;
}

ModeSet reorder(ModeSet set, const std::vector<int>& order) {
  ModeSet out;
  out.k = set.k;
  out.vectors.resize(set.vectors.rows(), static_cast<Eigen::Index>(order.size()));
  for (std::size_t b = 0; b < order.size(); ++b) {
    const auto j = static_cast<std::size_t>(order[b]);
    out.gamma.push_back(set.gamma[j]);
    out.vectors.col(static_cast<Eigen::Index>(b)) = set.vectors.col(order[b]);
    out.modes.push_back(std::move(set.modes[j]));
  }
  return out;
}

}  // namespace bladerow::detail
