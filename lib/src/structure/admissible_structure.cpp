#include "bladerow/structure/admissible_structure.hpp"

#include <cmath>
#include <sstream>

#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

namespace {

using D = StructureDomain;

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// ok, or "LABEL = V is outside the admissible range [LO, HI] (WHY)" ("must be finite" for nan).
DomainCheck in_range(const char* field, const std::string& label, double value, double lo,
                     double hi, const char* why) {
  if (std::isfinite(value) && lo <= value && value <= hi) return {};
  DomainCheck c;
  c.ok = false;
  c.field = field;
  c.value = value;
  c.range = "[" + num(lo) + ", " + num(hi) + "]";
  c.message =
      label + " = " + num(value) +
      (std::isfinite(value) ? " is outside the admissible range " : " must be finite, in ") +
      c.range;
  if (why[0] != '\0') c.message += std::string(" (") + why + ")";
  return c;
}

}  // namespace

DomainCheck check_blade_domain(const BladeProperties& b) {
  // Plain numbers first: validate() runs this for every blade of every row (2^20 blades), so
  // a message is built only for a value outside its range.
  struct Range {
    const char* field;
    const char* label;
    double value, lo, hi;
    const char* why;
  };
  const char* freq_why = "any unit common to the row; only the ratios to omega0 enter";
  const Range ranges[] = {
      {"mu", "mu (mass ratio)", b.mu, D::mu_min, D::mu_max,
       "further out the aerodynamic and structural parts differ by > 1e10"},
      {"r_alpha", "r_alpha (radius of gyration, semichords)", b.r_alpha, D::r_alpha_min,
       D::r_alpha_max, ""},
      {"x_alpha", "x_alpha (static unbalance, semichords)", b.x_alpha, -D::x_alpha_max,
       D::x_alpha_max, ""},
      {"a", "a (elastic axis, semichords)", b.a, -AeroDomain::elastic_axis_max,
       AeroDomain::elastic_axis_max, "the moment coefficients grow like a^2"},
      {"omega_h", "omega_h", b.omega_h, D::frequency_min, D::frequency_max, freq_why},
      {"omega_alpha", "omega_alpha", b.omega_alpha, D::frequency_min, D::frequency_max, freq_why},
      {"zeta_h", "zeta_h (damping ratio)", b.zeta_h, 0.0, D::zeta_max, ""},
      {"zeta_alpha", "zeta_alpha (damping ratio)", b.zeta_alpha, 0.0, D::zeta_max, ""}};
  for (const Range& r : ranges)
    if (!(std::isfinite(r.value) && r.lo <= r.value && r.value <= r.hi))
      return in_range(r.field, r.label, r.value, r.lo, r.hi, r.why);
  // The section mass matrix [1 x; x r^2] (eq. 7, over m b^2) positive definite and not
  // nearly singular.
  const double r2 = b.r_alpha * b.r_alpha;
  if (!(r2 - b.x_alpha * b.x_alpha >= D::mass_matrix_margin * r2)) {
    DomainCheck c;
    c.ok = false;
    c.field = "x_alpha";
    c.value = b.x_alpha;
    c.range = "|x_alpha| <= r_alpha sqrt(1 - 1e-8)";
    c.message = "x_alpha = " + num(b.x_alpha) + " with r_alpha = " + num(b.r_alpha) +
                ": need r_alpha^2 - x_alpha^2 >= 1e-8 r_alpha^2 (a positive-definite section "
                "mass matrix, condition number <= 1e8)";
    return c;
  }
  return {};
}

DomainCheck check_blade_domain(const BladeProperties& b, double omega0) {
  if (DomainCheck c = check_blade_domain(b); !c) return c;
  const double rh = b.omega_h / omega0, ra = b.omega_alpha / omega0;
  const auto in = [](double v) {
    return D::frequency_ratio_min <= v && v <= D::frequency_ratio_max;
  };
  if (in(rh) && in(ra)) return {};
  const char* why = "the eigenvalues gamma = (omega0/omega)^2 would span more than 1e12";
  if (DomainCheck c = in_range("omega_h", "omega_h/omega0", b.omega_h / omega0,
                               D::frequency_ratio_min, D::frequency_ratio_max, why);
      !c)
    return c;
  return in_range("omega_alpha", "omega_alpha/omega0", b.omega_alpha / omega0,
                  D::frequency_ratio_min, D::frequency_ratio_max, why);
}

DomainCheck check_reference_frequency_domain(double omega0) {
  return in_range("omega0", "omega0 (reference frequency)", omega0, D::frequency_min,
                  D::frequency_max, "any unit common to the row");
}

DomainCheck check_forcing_frequency_domain(double omega_ratio) {
  return in_range("omega", "omega/omega0 (forcing frequency)", omega_ratio, D::forcing_ratio_min,
                  D::forcing_ratio_max, "the eigenvalue gamma = (omega0/omega)^2 scale");
}

DomainCheck check_wake_amplitude_domain(double amplitude) {
  return in_range("wake_amplitude", "wake_amplitude (w/V)", amplitude, D::wake_amplitude_min,
                  D::wake_amplitude_max, "the response is linear in it");
}

DomainCheck check_row_blades_domain(long blades) {
  return in_range("blades", "blades (N)", static_cast<double>(blades), D::blades_min, D::blades_max,
                  "");
}

DomainCheck check_row_domain(const BladeRow& row, int* blade) {
  if (blade != nullptr) *blade = -1;
  if (DomainCheck c = check_row_blades_domain(static_cast<long>(row.blades.size())); !c) return c;
  for (std::size_t s = 0; s < row.blades.size(); ++s) {
    if (DomainCheck c = check_blade_domain(row.blades[s]); !c) {
      if (blade != nullptr) *blade = static_cast<int>(s);
      c.message = "blade " + std::to_string(s) + ": " + c.message;
      return c;
    }
  }
  // omega0 after the blades: its default, the mean of omega_alpha, is finite only then.
  const double omega0 = reference_frequency(row);
  if (DomainCheck c = check_reference_frequency_domain(omega0); !c) return c;
  for (std::size_t s = 0; s < row.blades.size(); ++s) {
    if (DomainCheck c = check_blade_domain(row.blades[s], omega0); !c) {
      if (blade != nullptr) *blade = static_cast<int>(s);
      c.message = "blade " + std::to_string(s) + ": " + c.message;
      return c;
    }
  }
  return {};
}

}  // namespace bladerow
