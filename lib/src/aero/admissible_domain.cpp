#include "bladerow/aero/admissible_domain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "aero/resolution.hpp"
#include "aero/upstream_rule.hpp"

namespace bladerow {

namespace {

constexpr double kDegree = M_PI / 180.0;

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

DomainCheck fail(const std::string& field, const std::string& label, double value,
                 const std::string& range, const std::string& why) {
  DomainCheck c;
  c.ok = false;
  c.field = field;
  c.value = value;
  c.range = range;
  c.message = label + " = " + num(value);
  if (!std::isfinite(value)) {
    c.message += " must be finite";
    if (!range.empty()) c.message += ", in " + range;
  } else {
    c.message += " is outside the admissible range " + range;
  }
  if (!why.empty()) c.message += " (" + why + ")";
  return c;
}

// Near-upstream quadrature nodes and nodes x modes for the discretisation of [k_lo, k_hi]
// (the modes of k_hi, as AeroInterpolant; k_lo = k_hi for one k).
struct NearWork {
  double nodes = 0.0, work = 0.0;
  bool ok() const {
    return nodes <= AeroDomain::near_nodes_max && work <= AeroDomain::near_work_max;
  }
};

NearWork near_work(const CascadeGeometry& g, double k_lo, double k_hi, const AeroOptions& o) {
  const double s = 2.0 * g.gap_chord;
  NearWork w;
  w.nodes = detail::upstream_rule_nodes(s, g.stagger, k_lo, k_hi);
  w.work = w.nodes * detail::resolve_terms(o, s, g.stagger, k_hi);
  return w;
}

std::string range_text(double lo, double hi) {
  return "[" + num(lo) + ", " + num(hi) + "]";
}

// v rounded up to 3 significant digits (a printed lower bound that is itself admissible).
double round_up(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return v;
  const double scale = std::pow(10.0, std::floor(std::log10(v)) - 2.0);
  return std::ceil(v / scale * (1.0 - 1e-15)) * scale;
}

}  // namespace

DomainCheck check_geometry_domain(const CascadeGeometry& geometry) {
  using D = AeroDomain;
  const double sc = geometry.gap_chord;
  if (!(std::isfinite(sc) && D::gap_chord_min <= sc && sc <= D::gap_chord_max)) {
    return fail("gap_chord", "gap_chord (s/c)", sc, range_text(D::gap_chord_min, D::gap_chord_max),
                sc > 0.0 && sc < D::gap_chord_min
                    ? "blades closer than 2 % of the chord: the pressure "
                      "modes do not resolve the neighbours"
                    : (sc > D::gap_chord_max ? "beyond s/c = 1e5 the row is "
                                               "an isolated airfoil"
                                             : ""));
  }
  const double deg = geometry.stagger / kDegree;
  if (!(std::isfinite(deg) && std::abs(deg) <= D::stagger_max_deg)) {
    return fail("stagger", "stagger [deg]", deg,
                range_text(-D::stagger_max_deg, D::stagger_max_deg),
                std::isfinite(deg) && std::abs(deg) < 90.0
                    ? "near +-90 deg the upstream quadrature grows like 1/cos^2(stagger)"
                    : "");
  }
  const double normal = sc * std::cos(geometry.stagger);
  if (normal < D::normal_gap_min) {
    DomainCheck c = fail("gap_chord", "gap_chord (s/c)", sc,
                         ">= " + num(D::normal_gap_min / std::cos(geometry.stagger)) +
                             " at stagger " + num(deg) + " deg",
                         "the normal gap (s/c) cos(stagger) = " + num(normal) +
                             " must be >= " + num(D::normal_gap_min) +
                             ": closer blades are not resolved by 256 pressure modes");
    return c;
  }
  return {};
}

DomainCheck check_blades_domain(long blades) {
  if (blades < 1 || blades > AeroDomain::blades_max) {
    return fail("blades", "blades (N)", static_cast<double>(blades),
                "[1, " + std::to_string(AeroDomain::blades_max) + "]", "");
  }
  return {};
}

DomainCheck check_aero_domain(const CascadeGeometry& geometry, double k, double elastic_axis,
                              const AeroOptions& options, double k_max) {
  using D = AeroDomain;
  if (DomainCheck g = check_geometry_domain(geometry); !g) return g;
  if (options.terms != 0 && !(D::terms_min <= options.terms && options.terms <= D::terms_max)) {
    return fail("terms", "terms (AeroOptions.terms, pressure modes)", options.terms,
                "0 (default) or [" + std::to_string(D::terms_min) + ", " +
                    std::to_string(D::terms_max) + "]",
                "");
  }
  const auto k_why = [](double v) -> std::string {
    if (v < D::k_min)
      return "below 1e-6 the beta = 0 coefficients lose digits to 1/k^2 cancellation";
    if (v > D::k_max) return "above 40 the isolated limit departs from Theodorsen/Sears by > 1e-8";
    return "";
  };
  if (!(std::isfinite(k) && D::k_min <= k && k <= D::k_max))
    return fail("k", "k (reduced frequency)", k, range_text(D::k_min, D::k_max), k_why(k));
  const double k_hi = k_max > 0.0 || std::isnan(k_max) ? k_max : k;
  if (!(std::isfinite(k_hi) && k <= k_hi && k_hi <= D::k_max))
    return fail("k", "k_max (reduced frequency)", k_hi, range_text(k, D::k_max), k_why(k_hi));
  if (!(std::isfinite(elastic_axis) && std::abs(elastic_axis) <= D::elastic_axis_max)) {
    return fail("elastic_axis", "elastic_axis (a, semichords)", elastic_axis,
                range_text(-D::elastic_axis_max, D::elastic_axis_max),
                "the moment coefficients grow like a^2");
  }
  const NearWork w = near_work(geometry, k, k_hi, options);
  if (!w.ok()) {
    const double lowest = lowest_admissible_k(geometry, options, k_max > 0.0 ? k_hi : 0.0);
    std::ostringstream why;
    why << "at s/c = " << num(geometry.gap_chord) << ", stagger " << num(geometry.stagger / kDegree)
        << " deg the near-upstream quadrature would need " << num(w.nodes) << " nodes ("
        << num(w.work) << " node x mode pairs; at most " << D::near_nodes_max << " and "
        << num(D::near_work_max) << ")";
    if (std::isfinite(lowest)) {
      return fail("k", "k (reduced frequency)", k, range_text(round_up(lowest), D::k_max) + " here",
                  why.str());
    }
    return fail("gap_chord", "gap_chord (s/c)", geometry.gap_chord, "a narrower gap",
                why.str() + " for every k");
  }
  return {};
}

double lowest_admissible_k(const CascadeGeometry& geometry, const AeroOptions& options,
                           double k_max) {
  using D = AeroDomain;
  if (!check_geometry_domain(geometry)) return std::numeric_limits<double>::infinity();
  const auto ok = [&](double k) {
    return near_work(geometry, k, std::max(k, k_max), options).ok();
  };
  if (ok(D::k_min)) return D::k_min;
  // The work falls with k at low k (the near region shortens like k^-1/2); scan in ln k for
  // the first admissible k, then bisect the step before it.
  const int steps = 200;
  const double t0 = std::log(D::k_min), t1 = std::log(D::k_max);
  double lo = D::k_min;
  for (int i = 1; i <= steps; ++i) {
    const double k = std::exp(t0 + (t1 - t0) * i / steps);
    if (ok(k)) {
      double hi = k;
      for (int it = 0; it < 60 && hi > lo * (1.0 + 1e-12); ++it) {
        const double mid = std::sqrt(lo * hi);
        (ok(mid) ? hi : lo) = mid;
      }
      return hi;
    }
    lo = k;
  }
  return std::numeric_limits<double>::infinity();
}

void require_domain(const DomainCheck& check) {
  if (!check.ok) throw std::invalid_argument(check.message);
}

}  // namespace bladerow
