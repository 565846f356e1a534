#include "bladerow/summary.hpp"

#include <cstdio>

namespace bladerow {

std::string ToString(Status status) {
  switch (status) {
    case Status::Converged:
      return "converged";
    case Status::NotConverged:
      return "not-converged";
    case Status::Uncertified:
      return "uncertified";
    case Status::InvalidInput:
      return "invalid-input";
    case Status::Singular:
      return "singular";
    case Status::OutOfMemory:
      return "out-of-memory";
    case Status::Failed:
      return "failed";
  }
  return "?";
}

std::string Summary::BriefReport() const {
  char time[32];
  std::snprintf(time, sizeof time, "%.3g", seconds);
  std::string out = ToString(status) + " [" + ToString(method);
  if (!path.empty() && path != ToString(method)) out += " via " + path;
  return out + "]: " + message + " (" + time + " s)";
}

}  // namespace bladerow
