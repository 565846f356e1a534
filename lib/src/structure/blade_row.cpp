#include "bladerow/structure/blade_row.hpp"

#include <stdexcept>
#include <string>

#include "bladerow/structure/admissible_structure.hpp"
#include "structure/validation.hpp"

namespace bladerow {

void BladeRow::validate() const {
  if (blades.size() < 2) {
    throw std::invalid_argument("BladeRow: number of blades N must be >= 2 (got " +
                                std::to_string(blades.size()) + ")");
  }
  for (std::size_t s = 0; s < blades.size(); ++s) {
    try {
      blades[s].validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("BladeRow: blade " + std::to_string(s) + ": " + e.what());
    }
  }
  if (omega0) detail::require_positive("BladeRow: ", "omega0", *omega0);
  // The admissible domain of every solver (admissible_structure.hpp).
  if (const DomainCheck c = check_row_domain(*this); !c)
    throw std::invalid_argument("BladeRow: " + c.message);
}

BladeRow make_tuned_row(int blades, const BladeProperties& blade, DofModel dof) {
  if (blades < 2) {
    throw std::invalid_argument("make_tuned_row: number of blades N must be >= 2 (got " +
                                std::to_string(blades) + ")");
  }
  BladeRow row;
  row.blades.assign(static_cast<std::size_t>(blades), blade);
  row.dof = dof;
  row.validate();
  return row;
}

double reference_frequency(const BladeRow& row) {
  if (row.omega0) return *row.omega0;
  if (row.blades.empty()) throw std::invalid_argument("reference_frequency: empty row");
  double sum = 0.0;
  for (const auto& blade : row.blades) sum += blade.omega_alpha;
  return sum / static_cast<double>(row.blades.size());
}

bool is_tuned(const BladeRow& row) {
  for (const auto& blade : row.blades) {
    if (blade != row.blades.front()) return false;
  }
  return true;
}

bool has_common_elastic_axis(const BladeRow& row) {
  for (const auto& blade : row.blades) {
    if (blade.a != row.blades.front().a) return false;
  }
  return true;
}

}  // namespace bladerow
