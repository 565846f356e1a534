#include "aero/resolution.hpp"

#include "bladerow/aero/admissible_domain.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace bladerow::detail {

namespace {

constexpr double kModeFactor = 18.0;

void require_finite(double v, const char* name) {
  if (!std::isfinite(v)) {
    std::ostringstream os;
    os << name << " must be finite (got " << v << ")";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

int default_terms(double gap_semichords, double stagger, double k) {
  const double h = gap_semichords * std::cos(stagger);
  const double rho = h + std::sqrt(1.0 + h * h);
  const double n = std::max(kModeFactor / std::log(rho), 16.0) + 2.0 * k;
  return std::clamp(static_cast<int>(std::ceil(n)), 16, 256);
}

int resolve_terms(const AeroOptions& options, double gap_semichords, double stagger, double k) {
  return options.terms > 0 ? options.terms : default_terms(gap_semichords, stagger, k);
}

void check_cascade_input(const CascadeGeometry& geometry, double k, double beta,
                         double elastic_axis, const AeroOptions& options, double k_max) {
  // The admissible domain first (it covers non-finite values too), so that the message is the
  // check's, as the tool prints it; the older checks below remain as a second line.
  require_domain(check_aero_domain(geometry, k, elastic_axis, options, k_max));
  geometry.validate();
  options.validate();
  require_finite(k, "k (reduced frequency)");
  if (k <= 0.0) {
    std::ostringstream os;
    os << "k (reduced frequency) must be > 0 (got " << k << ")";
    throw std::invalid_argument(os.str());
  }
  require_finite(beta, "beta (interblade phase angle)");
  require_finite(elastic_axis, "elastic_axis (a)");
}

}  // namespace bladerow::detail
