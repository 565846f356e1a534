#include "bladerow/aero/cascade_geometry.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace bladerow {

void CascadeGeometry::validate() const {
  if (!std::isfinite(gap_chord) || gap_chord <= 0.0) {
    std::ostringstream os;
    os << "gap_chord must be finite and > 0 (got " << gap_chord << ")";
    throw std::invalid_argument(os.str());
  }
  if (!std::isfinite(stagger) || std::abs(stagger) >= 0.5 * M_PI) {
    std::ostringstream os;
    os << "stagger must be finite with |stagger| < 90 deg (got " << stagger * 180.0 / M_PI
       << " deg)";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace bladerow
