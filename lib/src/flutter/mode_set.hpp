#pragma once
// Internal: the eigen-solution of one k in the form the branch tracker consumes.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/eigen_strategy.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow::detail {

struct ModeSet {
  double k = 0.0;
  std::vector<std::complex<double>> gamma;  ///< per mode
  Eigen::MatrixXcd vectors;  ///< column j: mode j's blade amplitudes (N x 2, column-major), unit
  std::vector<Eigenmode> modes;

  int size() const { return static_cast<int>(gamma.size()); }
};

/// Running cost counters of one search.
struct SolveCounters {
  int eigen_solves = 0;
  double eigen_seconds = 0.0;
};

/// Solves at k with the cached table; throws std::runtime_error for an empty result, a mode
/// without blade amplitudes, or (expected_modes > 0) a mode count other than expected_modes.
ModeSet solve_modes(const BladeRow& row, AeroCache& aero, const EigenStrategy& eigen, double k,
                    int expected_modes, SolveCounters& counters);

/// The same set with its modes in the order `order` (order[b] = index of branch b's mode).
ModeSet reorder(ModeSet set, const std::vector<int>& order);

}  // namespace bladerow::detail
