#include "bladerow/structure/mistuning.hpp"

#include <stdexcept>

#include "bladerow/structure/random_normal.hpp"
#include "structure/validation.hpp"

namespace bladerow {

std::string ToString(MistuningScale scale) {
  return scale == MistuningScale::Relative ? "relative" : "absolute";
}

MistuningScale MistuningScaleFromString(const std::string& name) {
  if (name == "relative") return MistuningScale::Relative;
  if (name == "absolute") return MistuningScale::Absolute;
  throw std::invalid_argument("mistuning scale must be relative or absolute (got '" + name + "')");
}

std::string ToString(MistuningKind kind) {
  switch (kind) {
    case MistuningKind::None:
      return "none";
    case MistuningKind::Alternating:
      return "alternating";
    case MistuningKind::RandomNormal:
      return "random-normal";
    case MistuningKind::RogueBlade:
      return "rogue-blade";
    case MistuningKind::Explicit:
      return "explicit";
  }
  throw std::invalid_argument("MistuningKind: unknown enumerator");
}

MistuningKind MistuningKindFromString(const std::string& name) {
  for (MistuningKind k :
       {MistuningKind::None, MistuningKind::Alternating, MistuningKind::RandomNormal,
        MistuningKind::RogueBlade, MistuningKind::Explicit}) {
    if (name == ToString(k)) return k;
  }
  throw std::invalid_argument(
      "mistuning kind must be one of none, alternating, random-normal, rogue-blade, explicit "
      "(got '" +
      name + "')");
}

namespace {
void require_blades(const char* where, int blades) {
  if (blades < 1) {
    throw std::invalid_argument(std::string(where) + ": blades must be >= 1 (got " +
                                std::to_string(blades) + ")");
  }
}

void require_size(const char* where, const BladeRow& row, std::size_t size) {
  if (size != row.blades.size()) {
    throw std::invalid_argument(std::string(where) + ": expected one value per blade (N = " +
                                std::to_string(row.blades.size()) + "), got " +
                                std::to_string(size));
  }
}
}  // namespace

std::vector<double> alternating_deviations(int blades, double delta) {
  require_blades("alternating_deviations", blades);
  detail::require_finite("alternating_deviations: ", "delta", delta);
  std::vector<double> d(static_cast<std::size_t>(blades));
  for (int s = 0; s < blades; ++s) d[s] = (s % 2 == 0 ? 0.5 : -0.5) * delta;
  return d;
}

std::vector<double> random_normal_deviations(int blades, double sigma, std::uint64_t seed) {
  require_blades("random_normal_deviations", blades);
  detail::require_non_negative("random_normal_deviations: ", "sigma", sigma);
  std::vector<double> d = standard_normal_sequence(seed, blades);
  for (double& v : d) v *= sigma;
  return d;
}

std::vector<double> rogue_blade_deviations(int blades, int blade, double delta) {
  require_blades("rogue_blade_deviations", blades);
  detail::require_finite("rogue_blade_deviations: ", "delta", delta);
  if (blade < 0 || blade >= blades) {
    throw std::invalid_argument("rogue_blade_deviations: blade must satisfy 0 <= blade < " +
                                std::to_string(blades) + " (got " + std::to_string(blade) + ")");
  }
  std::vector<double> d(static_cast<std::size_t>(blades), 0.0);
  d[blade] = delta;
  return d;
}

BladeRow apply_deviations(const BladeRow& row, BladeField field,
                          const std::vector<double>& deviations, MistuningScale scale) {
  require_size("apply_deviations", row, deviations.size());
  BladeRow out = row;
  for (std::size_t s = 0; s < out.blades.size(); ++s) {
    detail::require_finite("apply_deviations: ", "deviation", deviations[s]);
    const double nominal = get_field(out.blades[s], field);
    const double value = scale == MistuningScale::Relative ? nominal * (1.0 + deviations[s])
                                                           : nominal + deviations[s];
    set_field(out.blades[s], field, value);
  }
  out.validate();
  return out;
}

BladeRow set_blade_values(const BladeRow& row, BladeField field,
                          const std::vector<double>& values) {
  require_size("set_blade_values", row, values.size());
  BladeRow out = row;
  for (std::size_t s = 0; s < out.blades.size(); ++s) set_field(out.blades[s], field, values[s]);
  out.validate();
  return out;
}

void MistuningSpec::validate(int blades) const {
  const std::string where = "MistuningSpec (" + ToString(kind) + "): ";
  switch (kind) {
    case MistuningKind::None:
      return;
    case MistuningKind::Alternating:
      detail::require_finite(where, "level", level);
      return;
    case MistuningKind::RandomNormal:
      detail::require_non_negative(where, "level (sigma)", level);
      return;
    case MistuningKind::RogueBlade:
      detail::require_finite(where, "level", level);
      if (blade < 0 || blade >= blades) {
        throw std::invalid_argument(where + "blade must satisfy 0 <= blade < " +
                                    std::to_string(blades) + " (got " + std::to_string(blade) +
                                    ")");
      }
      return;
    case MistuningKind::Explicit:
      if (static_cast<int>(values.size()) != blades) {
        throw std::invalid_argument(
            where + "values must hold one value per blade (N = " + std::to_string(blades) +
            "), got " + std::to_string(values.size()));
      }
      for (double v : values) detail::require_finite(where, "values[]", v);
      return;
  }
}

BladeRow apply_mistuning(const BladeRow& row, const MistuningSpec& spec) {
  const int n = row.size();
  spec.validate(n);
  switch (spec.kind) {
    case MistuningKind::None:
      return row;
    case MistuningKind::Alternating:
      return apply_deviations(row, spec.field, alternating_deviations(n, spec.level), spec.scale);
    case MistuningKind::RandomNormal:
      return apply_deviations(row, spec.field, random_normal_deviations(n, spec.level, spec.seed),
                              spec.scale);
    case MistuningKind::RogueBlade:
      return apply_deviations(row, spec.field, rogue_blade_deviations(n, spec.blade, spec.level),
                              spec.scale);
    case MistuningKind::Explicit:
      return set_blade_values(row, spec.field, spec.values);
  }
  return row;
}

}  // namespace bladerow
