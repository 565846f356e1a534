#pragma once
// Flutter speed against a swept parameter: how the paper presents figs. 6, 10, 11 and 12.
//
// A row factory builds the blade row for each parameter value; each row gets a full flutter
// search (flutter_search.hpp), all sharing one AeroCache, so the aerodynamic tables of the
// common k grid are computed once for the whole sweep (the tables are about one reference
// axis; an elastic-axis sweep shares them too, aero_cache.hpp).
#include <functional>
#include <string>
#include <vector>

#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

using RowFactory = std::function<BladeRow(double value)>;

struct SweepPoint {
  double value = 0.0;      ///< the parameter
  FlutterSummary summary;  ///< the search at that value
};

/// One search per value, in order. Throws what the factory or the search throws.
std::vector<SweepPoint> flutter_sweep(const std::vector<double>& values, const RowFactory& make_row,
                                      AeroCache& aero, const FlutterOptions& options = {});

/// The parameters of the paper's figures, as factories on a base row.
///  * AlternatingMistuning: omega_alpha,s (1 +- delta/2), even/odd (structure/mistuning.hpp;
///    value = delta, e.g. 0.01 for the paper's "1 %").
///  * Damping: zeta_h = zeta_alpha = value on every blade.
///  * ElasticAxis: a = value on every blade with the centre of gravity and the inertia about
///    it held fixed (structure/blade_properties.hpp's move_elastic_axis).
///  * BendingFrequency: omega_h,s = value * omega0 (omega0 = reference_frequency(base)).
enum class SweptParameter { AlternatingMistuning, Damping, ElasticAxis, BendingFrequency };

/// "alternating-mistuning", "damping", "elastic-axis", "bending-frequency".
std::string ToString(SweptParameter parameter);
SweptParameter SweptParameterFromString(const std::string& name);

/// The factory for `parameter` on `base` (copied).
RowFactory parameter_row_factory(const BladeRow& base, SweptParameter parameter);

}  // namespace bladerow
