#include "bladerow/aero_source.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/aero/subsonic_source.hpp"
#include "bladerow/flutter/aero_cache.hpp"
#include "facade/checks.hpp"

namespace bladerow {
namespace detail {

struct AeroSourceState {
  std::string name;
  std::optional<CascadeGeometry> geometry;  // Whitehead, subsonic
  std::optional<double> mach;               // subsonic
  AeroOptions options;
  AeroTableFn user;                 // user tables
  std::vector<double> breakpoints;  // user tables: where they are not smooth in k

  struct Key {
    int blades = 0;
    double axis = 0.0, k_min = 0.0, k_max = 0.0;
    bool operator==(const Key& o) const {
      return blades == o.blades && axis == o.axis && k_min == o.k_min && k_max == o.k_max;
    }
  };
  std::optional<Key> direct_key, flutter_key;
  std::optional<AeroCache> direct, flutter;
};

}  // namespace detail

AeroSource::AeroSource() = default;

AeroSource AeroSource::whitehead(const CascadeGeometry& geometry, const AeroOptions& options) {
  AeroSource s;
  s.state_ = std::make_shared<detail::AeroSourceState>();
  s.state_->name = "whitehead";
  s.state_->geometry = geometry;
  s.state_->options = options;
  return s;
}

AeroSource AeroSource::subsonic(const CascadeGeometry& geometry, double mach,
                                const AeroOptions& options) {
  if (!std::isfinite(mach) || mach < 0.0 || mach >= 1.0) {
    throw std::invalid_argument("AeroSource::subsonic: mach = " + detail::number(mach) +
                                " is outside the subsonic range [0, 1) (no supersonic theory)");
  }
  AeroSource s = whitehead(geometry, options);
  s.state_->name = "subsonic";
  s.state_->mach = mach;
  return s;
}

AeroSource AeroSource::tables(AeroTableFn fn, std::string name, std::vector<double> breakpoints) {
  if (!fn) throw std::invalid_argument("AeroSource::tables: the table function is empty");
  for (const double b : breakpoints) {
    if (!std::isfinite(b)) {
      throw std::invalid_argument("AeroSource::tables: breakpoints must be finite (got " +
                                  detail::number(b) + ")");
    }
  }
  AeroSource s;
  s.state_ = std::make_shared<detail::AeroSourceState>();
  s.state_->name = std::move(name);
  s.state_->user = std::move(fn);
  std::sort(breakpoints.begin(), breakpoints.end());
  s.state_->breakpoints = std::move(breakpoints);
  return s;
}

std::vector<double> AeroSource::breakpoints(int blades, double k_min, double k_max) const {
  std::vector<double> out;
  if (!state_) return out;
  if (state_->user) {
    for (const double b : state_->breakpoints) {
      if (b > k_min && b < k_max) out.push_back(b);
    }
    return out;
  }
  if (!state_->mach || !state_->geometry || blades < 1) return out;
  return row_resonant_frequencies(*state_->geometry, blades, *state_->mach, k_min, k_max);
}

std::string AeroSource::name() const {
  return state_ ? state_->name : "none";
}

std::optional<CascadeGeometry> AeroSource::geometry() const {
  return state_ ? state_->geometry : std::nullopt;
}

std::optional<double> AeroSource::mach() const {
  if (!state_ || !state_->geometry) return std::nullopt;
  return state_->mach.value_or(0.0);
}

AeroOptions AeroSource::options() const {
  return state_ ? state_->options : AeroOptions{};
}

namespace {
detail::AeroSourceState& require(const std::shared_ptr<detail::AeroSourceState>& s) {
  if (!s) throw std::invalid_argument("problem.aero: no aerodynamic source (AeroSource is empty)");
  return *s;
}
}  // namespace

AeroCache& AeroSource::direct_cache(int blades, double axis) {
  detail::AeroSourceState& s = require(state_);
  const detail::AeroSourceState::Key key{blades, axis, 0.0, 0.0};
  if (!s.direct || !(s.direct_key == key)) {
    s.direct.reset();
    if (s.mach) {
      SubsonicOptions o;
      o.terms = s.options.terms;
      s.direct.emplace(subsonic_aero(*s.geometry, blades, axis, *s.mach, o));
    } else if (s.geometry) {
      s.geometry->validate();
      s.direct.emplace(*s.geometry, blades, axis, s.options);
    } else {
      s.direct.emplace(s.user);
    }
    s.direct_key = key;
  }
  return *s.direct;
}

const AeroTable& AeroSource::table(int blades, double axis, double k) {
  return direct_cache(blades, axis).table(k);
}

AeroCache& AeroSource::flutter_tables(int blades, double axis, double k_min, double k_max) {
  detail::AeroSourceState& s = require(state_);
  // User tables: one cache for all; subsonic: direct tables (aero_source.hpp: no interpolant).
  if (!s.geometry || s.mach) return direct_cache(blades, axis);
  const detail::AeroSourceState::Key key{blades, axis, k_min, k_max};
  if (!s.flutter || !(s.flutter_key == key)) {
    s.flutter.reset();
    s.geometry->validate();
    s.flutter.emplace(
        interpolated_whitehead_aero(*s.geometry, blades, axis, k_min, k_max, s.options));
    s.flutter_key = key;
  }
  return *s.flutter;
}

int AeroSource::evaluations() const {
  if (!state_) return 0;
  return (state_->direct ? state_->direct->evaluations() : 0) +
         (state_->flutter ? state_->flutter->evaluations() : 0);
}

}  // namespace bladerow
