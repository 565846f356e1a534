#pragma once
// The admissible domain of the aerodynamic inputs: where Whitehead's coefficients, as this
// library computes them (whitehead.hpp, aero_interpolant.hpp; docs/aero.md), are accurate and
// cost bounded memory and time. Every aerodynamic entry point checks it
// (cascade_coefficients, cascade_coefficients_all, AeroInterpolant); the command-line tool
// calls the same functions so that it rejects up front what the library would reject.
//
// The ranges, and where they come from (measured on this implementation, see docs/aero.md
// "Admissible domain"; the unit tests in tests/aero/test_admissible_domain.cpp evaluate just
// inside and just outside each bound):
//
//   k (reduced frequency omega b / V)     [1e-6, 40]
//       Below 1e-6 the sub-leading parts of the beta = 0 coefficients lose digits (they
//       cancel against terms of size 1/k^2: k l_hh at k = 1e-10 is off by 3e-6, at 1e-12 by
//       3e-4; at 1e-6 by < 1e-9); below ~1e-154 the 1/k^2 coefficients overflow (inf/nan).
//       Above 40 the isolated limit (s/c = 1e5) departs from Theodorsen/Sears: 1.7e-11 at
//       k = 30, 8e-9 at 40, 8e-8 at 50, 7e-5 at 100, 2e-2 at 200 (independent of the number
//       of pressure modes); from k ~ 1900 the isolated upstream quadrature has no rule at all
//       ("gauss_legendre: order out of range").
//   gap_chord s/c                          [0.02, 1e5], and the normal gap below
//       1e5: the isolated limit (Theodorsen/Sears to < 1e-8); wider rows add nothing.
//   normal gap (s/c) cos(stagger)          >= 0.02 (2 % of the chord)
//       The pressure is analytic in a strip of half-width s cos(stagger) around the chord;
//       the default resolution is capped at 256 pressure modes, and at the cap the relative
//       error is 7e-15 at a normal gap of 0.03 chords, 8e-11 at 0.02, 2e-4 at 0.01, and the
//       coefficients are NaN below ~0.005 (s/c = 0.005 unstaggered).
//   stagger                                |stagger| <= 88 deg
//       The near-upstream quadrature's panels are no longer than the normal gap, and its
//       length grows like 1/sqrt(cos(stagger)): nodes ~ 16/cos^2 at low k (13,000 at 88 deg,
//       52,000 at 89 deg, 14.7 million at 89.99 deg, where the 16-byte kernel block of
//       nodes x 256 modes exhausted memory: std::bad_alloc after ~470 MB).
//   near-upstream work (geometry and k together)   nodes <= 131072 and nodes x modes <= 2^23
//       A wide gap at a low k needs a long near region (L = min(s/cos, max(4, 3
//       sqrt(s/(k cos))))): unstaggered, the lowest admissible k is 6.7e-3 at s/c = 1e5
//       (1.1e5 nodes at k = 0.01), 6.7e-4 at s/c = 1e4, 1e-6 from s/c = 1000 down. The check
//       names k and gives the lowest admissible k for the geometry. The bound keeps one
//       interblade phase angle under ~8 MB (near velocities, far moments) and ~0.4 s to build
//       (measured: s/c = 1e5, k = 0.0068, 56 phase angles: 21 s, 19 MB).
//   elastic_axis a                          |a| <= 100 semichords (50 chords)
//       The coefficients about a grow like a^2 (overflow near 1e154); the bound keeps the
//       cancellation in l_aa below 1e4 x the round-off of the mid-chord coefficients.
//   terms (AeroOptions)                     0 (the default resolution) or [4, 512]
//   blades (cascade_coefficients_all, AeroInterpolant)   [1, 2^20]
//   beta                                    any finite value (2 pi periodic)
#include <string>

#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/aero/whitehead.hpp"

namespace bladerow {

/// The bounds above, as numbers (one place; the tool prints them).
struct AeroDomain {
  static constexpr double k_min = 1e-6;
  static constexpr double k_max = 40.0;
  static constexpr double gap_chord_min = 0.02;
  static constexpr double gap_chord_max = 1e5;
  static constexpr double normal_gap_min = 0.02;  ///< (s/c) cos(stagger)
  static constexpr double stagger_max_deg = 88.0;
  static constexpr double elastic_axis_max = 100.0;  ///< |a|, semichords
  static constexpr int terms_min = 4;                ///< or 0 (default)
  static constexpr int terms_max = 512;
  static constexpr int blades_max = 1 << 20;
  static constexpr int near_nodes_max = 131072;     ///< near-upstream quadrature nodes
  static constexpr double near_work_max = 8388608;  ///< nodes x pressure modes (2^23)
};

/// The outcome of a domain check: ok, or the first offending field.
struct DomainCheck {
  bool ok = true;
  std::string field;    ///< "k", "gap_chord", "stagger", "elastic_axis", "terms", "blades", ...
  double value = 0.0;   ///< the offending value (stagger in degrees)
  std::string range;    ///< the admissible range, in words, e.g. "[1e-06, 40]"
  std::string message;  ///< one line: "k = 1e+06 is outside the admissible range [1e-06, 40]
                        ///< (...)"
  explicit operator bool() const { return ok; }
};

/// Geometry alone: s/c, stagger, the normal gap (stagger in radians in the struct; the
/// reported value is in degrees).
DomainCheck check_geometry_domain(const CascadeGeometry& geometry);

/// One reduced frequency on a geometry (also its near-upstream work, with the default or
/// options.terms pressure modes), an elastic axis, the options. k_max >= k is the largest k that
/// shares the discretisation (AeroInterpolant: the whole range [k, k_max]); 0 means k itself.
DomainCheck check_aero_domain(const CascadeGeometry& geometry, double k, double elastic_axis,
                              const AeroOptions& options = {}, double k_max = 0.0);

/// The number of blades of a row table, [1, AeroDomain::blades_max].
DomainCheck check_blades_domain(long blades);

/// Throws std::invalid_argument(check.message) unless check.ok.
void require_domain(const DomainCheck& check);

/// The lowest admissible k for the geometry (the near-upstream work bound; at least
/// AeroDomain::k_min), with options.terms modes; k_max > 0: the lowest k_min of a range
/// [k_min, k_max] on one discretisation (AeroInterpolant). +inf if no k is admissible.
double lowest_admissible_k(const CascadeGeometry& geometry, const AeroOptions& options = {},
                           double k_max = 0.0);

}  // namespace bladerow
