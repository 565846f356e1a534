#include "bladerow/structure/dof_model.hpp"

#include <stdexcept>

namespace bladerow {

std::string ToString(DofModel dof) {
  switch (dof) {
    case DofModel::Coupled:
      return "coupled";
    case DofModel::TorsionOnly:
      return "torsion-only";
    case DofModel::BendingOnly:
      return "bending-only";
  }
  throw std::invalid_argument("DofModel: unknown enumerator");
}

DofModel DofModelFromString(const std::string& name) {
  if (name == "coupled") return DofModel::Coupled;
  if (name == "torsion-only" || name == "torsion") return DofModel::TorsionOnly;
  if (name == "bending-only" || name == "bending") return DofModel::BendingOnly;
  throw std::invalid_argument("dof must be one of coupled, torsion-only, bending-only (got '" +
                              name + "')");
}

int dofs_per_blade(DofModel dof) {
  return dof == DofModel::Coupled ? 2 : 1;
}

int full_dof_index(DofModel dof, int local) {
  if (local < 0 || local >= dofs_per_blade(dof)) {
    throw std::invalid_argument("full_dof_index: local index out of range");
  }
  switch (dof) {
    case DofModel::Coupled:
      return local;
    case DofModel::TorsionOnly:
      return 1;
    case DofModel::BendingOnly:
      return 0;
  }
  return 0;
}

}  // namespace bladerow
