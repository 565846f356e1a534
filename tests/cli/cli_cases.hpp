#pragma once
// Case-file text shared by the tool's tests.
#include <string>

namespace bladerow::clitest {

/// The small coupled test row: [row] with `blades` blades (s/c 0.8, stagger 40 deg) and [blade]
/// (mu 60, r_alpha 0.6, omega_h 0.6, omega_alpha 1) followed by `blade_extra` (more [blade]
/// lines, each ending in a newline).
inline std::string small_row(int blades, const std::string& blade_extra = "") {
  return "[row]\nblades = " + std::to_string(blades) +
         "\ngap_chord = 0.8\nstagger_deg = 40.0\ndof = \"coupled\"\n\n[blade]\nmu = 60.0\n"
         "r_alpha = 0.6\nomega_h = 0.6\nomega_alpha = 1.0\n" +
         blade_extra;
}

}  // namespace bladerow::clitest
