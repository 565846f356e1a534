#include "bladerow/structure/blade_field.hpp"

#include <stdexcept>

namespace bladerow {

std::string ToString(BladeField field) {
  switch (field) {
    case BladeField::Mu:
      return "mu";
    case BladeField::RAlpha:
      return "r_alpha";
    case BladeField::XAlpha:
      return "x_alpha";
    case BladeField::ElasticAxis:
      return "a";
    case BladeField::OmegaH:
      return "omega_h";
    case BladeField::OmegaAlpha:
      return "omega_alpha";
    case BladeField::ZetaH:
      return "zeta_h";
    case BladeField::ZetaAlpha:
      return "zeta_alpha";
  }
  throw std::invalid_argument("BladeField: unknown enumerator");
}

BladeField BladeFieldFromString(const std::string& name) {
  for (BladeField f :
       {BladeField::Mu, BladeField::RAlpha, BladeField::XAlpha, BladeField::ElasticAxis,
        BladeField::OmegaH, BladeField::OmegaAlpha, BladeField::ZetaH, BladeField::ZetaAlpha}) {
    if (name == ToString(f)) return f;
  }
  if (name == "elastic_axis") return BladeField::ElasticAxis;
  throw std::invalid_argument(
      "blade property must be one of mu, r_alpha, x_alpha, a, omega_h, omega_alpha, zeta_h, "
      "zeta_alpha (got '" +
      name + "')");
}

namespace {
double& field_ref(BladeProperties& blade, BladeField field) {
  switch (field) {
    case BladeField::Mu:
      return blade.mu;
    case BladeField::RAlpha:
      return blade.r_alpha;
    case BladeField::XAlpha:
      return blade.x_alpha;
    case BladeField::ElasticAxis:
      return blade.a;
    case BladeField::OmegaH:
      return blade.omega_h;
    case BladeField::OmegaAlpha:
      return blade.omega_alpha;
    case BladeField::ZetaH:
      return blade.zeta_h;
    case BladeField::ZetaAlpha:
      return blade.zeta_alpha;
  }
  throw std::invalid_argument("BladeField: unknown enumerator");
}
}  // namespace

double get_field(const BladeProperties& blade, BladeField field) {
  BladeProperties copy = blade;
  return field_ref(copy, field);
}

void set_field(BladeProperties& blade, BladeField field, double value) {
  field_ref(blade, field) = value;
}

}  // namespace bladerow
