#include "flutter/spectral_model.hpp"

#include <stdexcept>
#include <string>

#include "bladerow/structure/dof_model.hpp"
#include "flutter/spectral_model_impl.hpp"

namespace bladerow::detail {

std::vector<ModeSet> SpectralModel::solve_all(double k, const AeroTable& table) const {
  std::vector<ModeSet> out;
  out.reserve(static_cast<std::size_t>(groups()));
  for (int g = 0; g < groups(); ++g) out.push_back(solve(g, k, table));
  return out;
}

int mistuning_period(const BladeRow& row) {
  const int n = row.size();
  for (int p = 1; p < n; ++p) {
    if (n % p != 0) continue;
    bool periodic = true;
    for (int s = p; s < n && periodic; ++s) {
      periodic =
          row.blades[static_cast<std::size_t>(s)] == row.blades[static_cast<std::size_t>(s % p)];
    }
    if (periodic) return p;
  }
  return n;
}

int mistuned_blade_count(const BladeRow& row) {
  // Boyer-Moore majority vote, O(N): the only candidate for a blade shared by more than half
  // the row (then it is also the most common blade, the secular solver's reference).
  std::size_t candidate = 0;
  int votes = 0;
  for (std::size_t i = 0; i < row.blades.size(); ++i) {
    if (votes == 0) {
      candidate = i;
      votes = 1;
    } else {
      votes += row.blades[i] == row.blades[candidate] ? 1 : -1;
    }
  }
  int m = 0;
  for (const BladeProperties& b : row.blades) m += b == row.blades[candidate] ? 0 : 1;
  return 2 * m < row.size() ? m : row.size();
}

bool secular_applies(const BladeRow& row) {
  const int d = dofs_per_blade(row.dof);
  return has_common_elastic_axis(row) && row.size() * d <= kSecularLimit &&
         mistuned_blade_count(row) * d <= kSecularUnknowns;
}

std::unique_ptr<SpectralModel> make_spectral_model(const BladeRow& row,
                                                   const EigenStrategy& strategy) {
  if (!strategy.backend) return make_strategy_model(row, strategy);
  switch (*strategy.backend) {
    case EigenBackend::DenseEMatrix:
      return make_strategy_model(row, strategy);
    case EigenBackend::DensePhysical:
      return make_dense_physical_model(row);
    case EigenBackend::Tuned: {
      if (mistuning_period(row) != 1) {
        throw std::invalid_argument(
            "eigen backend 'tuned': the row is mistuned; use 'periodic', 'dense-physical', "
            "'dense-e-matrix' or 'automatic'");
      }
      return make_periodic_model(row, 1);
    }
    case EigenBackend::Periodic: {
      const int p = mistuning_period(row);
      if (p == row.size()) {
        throw std::invalid_argument(
            "eigen backend 'periodic': the blades of this row repeat "
            "with no period below N = " +
            std::to_string(row.size()) + "; use 'dense-physical', 'dense-e-matrix' or 'automatic'");
      }
      return make_periodic_model(row, p);
    }
    case EigenBackend::LeastStable:
      return make_least_stable_model(row, LeastStableOptions{});
    case EigenBackend::Secular: {
      if (!has_common_elastic_axis(row)) {
        throw std::invalid_argument(
            "eigen backend 'secular': the blades' elastic axes differ; use 'dense-physical', "
            "'least-stable' or 'automatic'");
      }
      return make_secular_model(row);
    }
    case EigenBackend::Automatic: {
      const int p = mistuning_period(row);
      if (p < row.size()) return make_periodic_model(row, p);
      if (row.size() * dofs_per_blade(row.dof) > kDenseEigenLimit) {
        if (secular_applies(row)) return make_secular_model(row);
        return make_least_stable_model(row, LeastStableOptions{});
      }
      return make_dense_physical_model(row);
    }
  }
  throw std::invalid_argument("make_spectral_model: unknown EigenBackend");
}

EigenResult all_modes(const SpectralModel& model, double k, const AeroTable& table) {
  EigenResult result;
  for (int g = 0; g < model.groups(); ++g) {
    const ModeSet set = model.solve(g, k, table);
    for (int j = 0; j < set.size(); ++j) {
      result.modes.push_back(
          model.mode(g, table, set.gamma[static_cast<std::size_t>(j)], set.vectors.col(j)));
    }
  }
  return result;
}

}  // namespace bladerow::detail
