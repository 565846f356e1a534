#include "bladerow/flutter/aero_cache.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "structure/validation.hpp"

namespace bladerow {

AeroTableFn whitehead_aero(const CascadeGeometry& geometry, int blades, double elastic_axis,
                           const AeroOptions& options) {
  geometry.validate();
  options.validate();
  if (blades < 1) {
    throw std::invalid_argument("whitehead_aero: number of blades must be >= 1 (got " +
                                std::to_string(blades) + ")");
  }
  detail::require_finite("whitehead_aero: ", "elastic_axis", elastic_axis);
  return [geometry, blades, elastic_axis, options](double k) {
    AeroTable table;
    table.per_r = cascade_coefficients_all(geometry, k, blades, elastic_axis, options);
    table.elastic_axis = elastic_axis;
    return table;
  };
}

AeroCache::AeroCache(AeroTableFn source) : source_(std::move(source)) {
  if (!source_) throw std::invalid_argument("AeroCache: the table source is empty");
}

AeroCache::AeroCache(const CascadeGeometry& geometry, int blades, double elastic_axis,
                     const AeroOptions& options)
    : AeroCache(whitehead_aero(geometry, blades, elastic_axis, options)) {}

const AeroTable& AeroCache::table(double k) {
  detail::require_positive("AeroCache::table: ", "k", k);
  if (const AeroTable* cached = find(k)) return *cached;
  return tables_.emplace(k, compute(k)).first->second;
}

AeroTable AeroCache::evaluate(double k) {
  detail::require_positive("AeroCache::evaluate: ", "k", k);
  if (const AeroTable* cached = find(k)) return *cached;
  return compute(k);
}

const AeroTable* AeroCache::find(double k) {
  const auto found = tables_.find(k);
  if (found == tables_.end()) return nullptr;
  ++hits_;
  return &found->second;
}

AeroTable AeroCache::compute(double k) {
  const auto start = std::chrono::steady_clock::now();
  AeroTable table = source_(k);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++evaluations_;
  table.validate();
  return table;
}

void AeroCache::clear() {
  tables_.clear();
  evaluations_ = 0;
  hits_ = 0;
  seconds_ = 0.0;
}

}  // namespace bladerow
