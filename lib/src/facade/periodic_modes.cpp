#include "facade/periodic_modes.hpp"

#include <algorithm>
#include <vector>

#include "flutter/spectral_model.hpp"

namespace bladerow::detail {

EigenResult periodic_modes(const BladeRow& row, double k, const AeroTable& table, int count) {
  const std::unique_ptr<SpectralModel> model =
      make_spectral_model(row, make_eigen_strategy(EigenBackend::Periodic));
  const std::vector<ModeSet> sets = model->solve_all(k, table);
  struct Ref {
    std::size_t set;
    Eigen::Index j;
    ComplexFrequency f;
  };
  std::vector<Ref> refs;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    for (int j = 0; j < sets[s].size(); ++j) {
      refs.push_back({s, j, sets[s].frequency[static_cast<std::size_t>(j)]});
    }
  }
  // eigenmode.hpp's order: mu_bar descending, ties by nu_bar descending.
  std::stable_sort(refs.begin(), refs.end(), [](const Ref& a, const Ref& b) {
    return a.f.mu_bar != b.f.mu_bar ? a.f.mu_bar > b.f.mu_bar : a.f.nu_bar > b.f.nu_bar;
  });
  const std::size_t keep =
      count < 0 ? refs.size() : std::min(refs.size(), static_cast<std::size_t>(count));
  EigenResult out;
  out.modes.reserve(keep);
  for (std::size_t i = 0; i < keep; ++i) {
    const ModeSet& set = sets[refs[i].set];
    out.modes.push_back(model->mode(set.group, table,
                                    set.gamma[static_cast<std::size_t>(refs[i].j)],
                                    set.vectors.col(refs[i].j)));
  }
  return out;
}

}  // namespace bladerow::detail
