#include "bladerow/flutter/flutter_status.hpp"

#include <stdexcept>

namespace bladerow {

std::string ToString(FlutterStatus status) {
  switch (status) {
    case FlutterStatus::Flutter:
      return "flutter";
    case FlutterStatus::StableOverRange:
      return "stable-over-range";
    case FlutterStatus::UnstableAtKMax:
      return "unstable-at-k-max";
    case FlutterStatus::UnstableOverRange:
      return "unstable-over-range";
    case FlutterStatus::NotConverged:
      return "not-converged";
  }
  throw std::invalid_argument("ToString(FlutterStatus): unknown value");
}

FlutterStatus FlutterStatusFromString(const std::string& name) {
  for (FlutterStatus s :
       {FlutterStatus::Flutter, FlutterStatus::StableOverRange, FlutterStatus::UnstableAtKMax,
        FlutterStatus::UnstableOverRange, FlutterStatus::NotConverged}) {
    if (name == ToString(s)) return s;
  }
  throw std::invalid_argument(
      "FlutterStatus: '" + name +
      "' is not one of flutter, stable-over-range, unstable-at-k-max, unstable-over-range, "
      "not-converged");
}

std::string ToString(CrossingDirection direction) {
  return direction == CrossingDirection::Onset ? "onset" : "recovery";
}

CrossingDirection CrossingDirectionFromString(const std::string& name) {
  if (name == "onset") return CrossingDirection::Onset;
  if (name == "recovery") return CrossingDirection::Recovery;
  throw std::invalid_argument("CrossingDirection: '" + name + "' is not one of onset, recovery");
}

}  // namespace bladerow
