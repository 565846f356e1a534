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
    case EigenBackend::Automatic: {
      const int p = mistuning_period(row);
      if (p < row.size()) return make_periodic_model(row, p);
      if (row.size() * dofs_per_blade(row.dof) > kDenseEigenLimit) {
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
