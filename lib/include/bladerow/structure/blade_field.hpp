#pragma once
// Names for the fields of BladeProperties, so that any one of them can be mistuned
// (mistuning.hpp) and case files / the CLI parse into the same enum.
#include <string>

#include "bladerow/structure/blade_properties.hpp"

namespace bladerow {

enum class BladeField { Mu, RAlpha, XAlpha, ElasticAxis, OmegaH, OmegaAlpha, ZetaH, ZetaAlpha };

/// "mu", "r_alpha", "x_alpha", "a", "omega_h", "omega_alpha", "zeta_h", "zeta_alpha" (the
/// BladeProperties member names).
std::string ToString(BladeField field);
/// Inverse of ToString; "elastic_axis" is accepted for "a". Throws std::invalid_argument
/// listing the admissible names.
BladeField BladeFieldFromString(const std::string& name);

double get_field(const BladeProperties& blade, BladeField field);
void set_field(BladeProperties& blade, BladeField field, double value);

}  // namespace bladerow
