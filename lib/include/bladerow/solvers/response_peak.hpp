#pragma once
// The largest blade amplitude of a forced response over a frequency interval.
//
// Undamped resonance peaks are very narrow (width ~ the aerodynamic damping, ~1e-4 in
// omega/omega0 for Rotor 12), so the search evaluates a uniform grid, then refines each of the
// best local maxima by golden-section search on max_s |X_s,dof| (eq. 15) down to `tolerance`
// in omega/omega0. The result is a local maximum of that function; with a grid finer than the
// peaks' spacing it is the global one.
#include <Eigen/Core>
#include <functional>

#include "bladerow/solvers/aeroelastic_system.hpp"
#include "bladerow/solvers/wake_excitation.hpp"

namespace bladerow {

enum class ResponseDof { Bending, Torsion };  ///< which column of (h/b, alpha) to maximise

struct PeakSearchOptions {
  ResponseDof dof = ResponseDof::Torsion;
  int grid_points = 2001;      ///< >= 3, uniform in omega/omega0 including both ends
  int refined_candidates = 6;  ///< how many of the largest grid maxima are refined, >= 1
  double tolerance = 1e-12;    ///< final bracket width in omega/omega0, > 0

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct ResponsePeak {
  double omega_ratio = 0.0;  ///< where the maximum is
  double amplitude = 0.0;    ///< max over blades of |X_s,dof| there
  int blade = 0;             ///< the blade that attains it
};

/// Peak of max_s |X_s,dof| over omega/omega0 in [lo, hi] (0 < lo < hi). A SingularSystemError
/// at a grid point propagates (an undamped exact resonance has no finite peak).
ResponsePeak find_response_peak(const AeroelasticSystem& system, const WakeExcitation& excitation,
                                double lo, double hi, const PeakSearchOptions& options = {});

/// The same search on any response function omega/omega0 -> blade amplitudes (N x 2), e.g.
/// response_tuned or a structured solver.
ResponsePeak find_response_peak(const std::function<Eigen::MatrixXcd(double)>& response, double lo,
                                double hi, const PeakSearchOptions& options = {});

}  // namespace bladerow
