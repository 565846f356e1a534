#pragma once
// Root locus: the aeroelastic eigenvalues of a blade row over a range of reduced frequency k,
// each branch followed continuously from one k to the next (branch_tracking.hpp), never
// re-sorted by magnitude.
//
// Each point of a branch is gamma = (omega0/omega)^2 (eq. 10-11) and the complex frequency
// i omega/omega0 = i/sqrt(gamma) = mu_bar + i nu_bar, nu_bar > 0 (eq. 12,
// solvers/complex_frequency.hpp): the mode grows (flutter) when mu_bar > 0. Along a branch the
// speed is V/(b omega0) = nu_bar / k (eq. 13).
//
// The locus is traced from k_max down to k_min (low speed to high speed); branch b is the
// b-th mode the eigen-solver returns at k_max (for the built-in solvers: least stable first
// there). The aerodynamic table of each k is computed once (AeroCache) and serves every branch.
#include <complex>
#include <string>
#include <vector>

#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/branch_tracking.hpp"
#include "bladerow/flutter/eigen_strategy.hpp"
#include "bladerow/flutter/k_grid.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

struct RootLocusOptions {
  double k_min = 0.05;  ///< > 0
  double k_max = 3.0;   ///< > k_min
  int k_points = 60;    ///< initial grid points, both ends included, >= 2
  KSpacing spacing = KSpacing::Logarithmic;
  BranchTrackingOptions tracking;
  EigenStrategy eigen = make_eigen_strategy(EigenBackend::Automatic);
  /// k where the tables are not smooth (a subsonic source's acoustic resonances): the grid
  /// gets a point just beside each (b (1 - 1e-6), k_grid.hpp). The façade's solve_flutter fills
  /// it for AeroSource::subsonic; set it when passing subsonic tables to find_flutter directly.
  std::vector<double> breakpoints;
  /// Store every mode shape at every k (RootLocus::modes); memory ~ (N d) (2N) 16 bytes per k.
  bool keep_modes = false;

  /// False (and a message naming the field and its range) when a field is out of range.
  bool IsValid(std::string* error) const;
  /// Throws std::invalid_argument with IsValid's message.
  void validate() const;
};

/// One branch at one k.
struct BranchPoint {
  std::complex<double> gamma;  ///< (omega0/omega)^2
  ComplexFrequency frequency;  ///< mu_bar, nu_bar (eq. 12)
  int dominant_r = 0;          ///< argmax_r |Y_r| of the mode (eigenmode.hpp)
  bool ambiguous = false;      ///< this step's match was accepted while ambiguous
};

struct RootLocus {
  std::vector<double> k;                         ///< ascending, initial grid + inserted points
  int branches = 0;                              ///< tracked modes (N d for the dense solvers)
  std::vector<std::vector<BranchPoint>> points;  ///< points[i][b]: branch b at k[i]
  std::vector<std::vector<Eigenmode>> modes;     ///< modes[i][b], only with keep_modes

  int eigen_solves = 0;     ///< eigenproblems solved (>= k.size(): rejected trial steps count)
  int inserted_points = 0;  ///< points added by step halving
  int ambiguous_steps = 0;  ///< steps accepted at the minimum step while still ambiguous
  double eigen_seconds = 0.0;
  double aero_seconds = 0.0;  ///< aerodynamic tables computed during this call

  /// The branch b as a function of k (ascending): its mu_bar / nu_bar / speed nu_bar / k.
  std::vector<double> mu_bar(int branch) const;
  std::vector<double> nu_bar(int branch) const;
  std::vector<double> speed(int branch) const;
};

/// Traces the locus of `row` with tables from `aero` (one table per k, shared by all
/// branches). Throws std::invalid_argument for invalid options or row, std::runtime_error if
/// the eigen-solver fails or returns a different number of modes at some k.
RootLocus compute_root_locus(const BladeRow& row, AeroCache& aero,
                             const RootLocusOptions& options = {});

}  // namespace bladerow
