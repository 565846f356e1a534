#include "bladerow/flutter/flutter_sweep.hpp"

#include <cmath>
#include <stdexcept>

#include "bladerow/structure/mistuning.hpp"
#include "structure/validation.hpp"

namespace bladerow {

std::vector<SweepPoint> flutter_sweep(const std::vector<double>& values, const RowFactory& make_row,
                                      AeroCache& aero, const FlutterOptions& options) {
  if (!make_row) throw std::invalid_argument("flutter_sweep: the row factory is empty");
  options.validate();
  std::vector<SweepPoint> out;
  out.reserve(values.size());
  for (double v : values) {
    detail::require_finite("flutter_sweep: ", "parameter value", v);
    out.push_back(SweepPoint{v, find_flutter(make_row(v), aero, options)});
  }
  return out;
}

std::string ToString(SweptParameter parameter) {
  switch (parameter) {
    case SweptParameter::AlternatingMistuning:
      return "alternating-mistuning";
    case SweptParameter::Damping:
      return "damping";
    case SweptParameter::ElasticAxis:
      return "elastic-axis";
    case SweptParameter::BendingFrequency:
      return "bending-frequency";
  }
  throw std::invalid_argument("ToString(SweptParameter): unknown value");
}

SweptParameter SweptParameterFromString(const std::string& name) {
  for (SweptParameter p : {SweptParameter::AlternatingMistuning, SweptParameter::Damping,
                           SweptParameter::ElasticAxis, SweptParameter::BendingFrequency}) {
    if (name == ToString(p)) return p;
  }
  throw std::invalid_argument("SweptParameter: '" + name +
                              "' is not one of alternating-mistuning, damping, elastic-axis, "
                              "bending-frequency");
}

RowFactory parameter_row_factory(const BladeRow& base, SweptParameter parameter) {
  base.validate();
  switch (parameter) {
    case SweptParameter::AlternatingMistuning:
      return [base](double delta) {
        return apply_deviations(base, BladeField::OmegaAlpha,
                                alternating_deviations(base.size(), delta));
      };
    case SweptParameter::Damping:
      return [base](double zeta) {
        BladeRow row = base;
        for (auto& b : row.blades) b.zeta_h = b.zeta_alpha = zeta;
        row.validate();
        return row;
      };
    case SweptParameter::ElasticAxis:
      return [base](double a) {
        BladeRow row = base;
        for (auto& b : row.blades) b = move_elastic_axis(b, a);
        row.validate();
        return row;
      };
    case SweptParameter::BendingFrequency:
      return [base](double ratio) {
        BladeRow row = base;
        const double omega0 = reference_frequency(base);
        for (auto& b : row.blades) b.omega_h = ratio * omega0;
        row.validate();
        return row;
      };
  }
  throw std::invalid_argument("parameter_row_factory: unknown SweptParameter");
}

}  // namespace bladerow
