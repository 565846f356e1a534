#pragma once
// The façade's problem (bladerow.hpp): the blade row, its aerodynamic source, and the ranges
// the range analyses run over. A plain struct; analysis.hpp's calls take it by reference
// (they fill the source's caches).
//
// Conventions (those of the layers below):
//  * k = omega b / V, the reduced frequency (b the semichord); low k is high speed.
//  * omega/omega0: a frequency ratio to the row's reference frequency omega0
//    (structure/blade_row.hpp: the mean omega_alpha unless set).
//  * gamma = (omega0/omega)^2, i/sqrt(gamma) = mu_bar + i nu_bar, mu_bar > 0 unstable
//    (solvers/complex_frequency.hpp); flutter speed V_F/(b omega0) = nu_bar_F / k_F (eq. 13).
#include <string>
#include <utility>
#include <vector>

#include "bladerow/aero_source.hpp"
#include "bladerow/flutter/k_grid.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// The reduced-frequency range of a flutter search (flutter/root_locus.hpp): traced from
/// k_max (low speed) down to k_min (high speed) on `points` initial grid points.
struct FlutterRange {
  double k_min = 0.05;  ///< > 0
  double k_max = 3.0;   ///< > k_min
  int points = 60;      ///< >= 2, both ends included
  KSpacing spacing = KSpacing::Logarithmic;
};

/// The forcing band of a response sweep: `points` equally spaced omega/omega0 from
/// omega_min to omega_max (both included; one point: omega_min).
struct FrequencyBand {
  double omega_min = 0.9;  ///< > 0
  double omega_max = 1.1;  ///< >= omega_min
  int points = 201;        ///< >= 1

  /// The ratios; throws std::invalid_argument naming the field when out of range.
  std::vector<double> ratios() const;
};

struct Problem {
  Problem() = default;
  Problem(BladeRow row_, AeroSource aero_) : row(std::move(row_)), aero(std::move(aero_)) {}

  BladeRow row;
  AeroSource aero;
  FlutterRange k_range;  ///< of flutter searches
  FrequencyBand band;    ///< of response sweeps

  /// Empty (the field and its range in `error`) when the row, the source and both ranges are
  /// admissible; the names are the façade's ("problem.k_range.k_min must be ...").
  bool IsValid(std::string* error) const;
};

}  // namespace bladerow
