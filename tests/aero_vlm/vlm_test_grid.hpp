#pragma once
// Test-size switch: under the sanitizers (CMake option BLADEROW_SANITIZE, which defines
// BLADEROW_VLM_REDUCED_GRID for this target) the expensive sweeps run a subset, unless
// BLADEROW_VLM_FULL=1 is set in the environment.
#include <cstdlib>
#include <string>

namespace vlm {

inline bool full_grid() {
#ifdef BLADEROW_VLM_REDUCED_GRID
  const char* env = std::getenv("BLADEROW_VLM_FULL");
  return env != nullptr && std::string(env) == "1";
#else
  return true;
#endif
}

}  // namespace vlm
