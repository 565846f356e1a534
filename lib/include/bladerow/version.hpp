#pragma once
// bladerow: aeroelastic stability and forced response of mistuned blade rows.
#include <string>

namespace bladerow {

/// Library version as "MAJOR.MINOR.PATCH".
std::string version();

}  // namespace bladerow
