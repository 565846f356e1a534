#pragma once
// A row of N >= 2 blades (Kaza & Kielb 1981, sec. II.B): blade s = 0 .. N-1, blade s+1 next to
// blade s in the direction in which the interblade phase angle advances (aero/
// cascade_geometry.hpp). Geometry and flow (gap/chord, stagger, k) are shared and live with the
// aerodynamic coefficient table (solvers/aero_table.hpp), not here.
//
// Reference frequency omega0 (eq. 11, sec. IV.B): "the arithmetic mean of the uncoupled
// torsional frequencies of all the blades", unless the user sets it. Every frequency ratio
// (gamma_h,s = omega_h,s/omega0, gamma_alpha,s = omega_alpha,s/omega0, the eigenvalue
// gamma = (omega0/omega)^2, the forcing frequency omega/omega0) is relative to it. The rule
// holds for BendingOnly rows too; set omega0 to use another reference there.
#include <optional>
#include <vector>

#include "bladerow/structure/blade_properties.hpp"
#include "bladerow/structure/dof_model.hpp"

namespace bladerow {

struct BladeRow {
  std::vector<BladeProperties> blades;  ///< blade s = blades[s]
  DofModel dof = DofModel::Coupled;     ///< degrees of freedom kept per blade
  std::optional<double> omega0;         ///< reference frequency; unset: mean of omega_alpha

  int size() const { return static_cast<int>(blades.size()); }

  /// Throws std::invalid_argument: N < 2, any blade invalid (message names the blade and the
  /// field), omega0 set but not positive and finite.
  void validate() const;
};

/// N identical blades.
BladeRow make_tuned_row(int blades, const BladeProperties& blade, DofModel dof);

/// omega0: the user's value, or the arithmetic mean of omega_alpha over the blades.
double reference_frequency(const BladeRow& row);

/// True when every blade equals blade 0 field by field.
bool is_tuned(const BladeRow& row);

/// True when every blade has blade 0's elastic axis a.
bool has_common_elastic_axis(const BladeRow& row);

}  // namespace bladerow
