#pragma once
// Thrown when a shifted system (P - gamma I) is singular to working precision, e.g. an
// undamped row forced exactly at a real eigenvalue (resonance with zero damping). The solvers
// report this instead of returning Inf/NaN.
#include <stdexcept>
#include <string>

namespace bladerow {

class SingularSystemError : public std::runtime_error {
 public:
  explicit SingularSystemError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace bladerow
