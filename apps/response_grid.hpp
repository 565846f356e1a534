#pragma once
// The frequency grids and peaks of a forced response ([response], analysis_response.cpp):
// the uniform grid, its refinement around resonances or local maxima, the per-blade maximum
// amplitude curves, the rows of response.csv / response_tuned.csv and the golden-section peak.
#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "bladerow/solvers/complex_frequency.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/response_peak.hpp"
#include "bladerow/structure/dof_model.hpp"
#include "case.hpp"
#include "csv_writer.hpp"
#include "progress.hpp"

namespace bladerow::cli {

// Golden-section tolerance of the peak search (relative to omega): 1e-13 for rows of N d <= 512
// (undamped peaks are ~|mu_j| wide), 1e-9 for larger rows without computed resonances (their
// peak searches cost a large-row solve each; (1e-9 / 1e-5)^2 = 1e-8 relative error in the
// amplitude of a peak 1e-5 wide).
inline constexpr double kPeakToleranceResonances = 1e-13;
inline constexpr double kPeakToleranceLarge = 1e-9;
// Evaluations of one refine_peak (9 grid points, 3 golden sections), for the cost model and
// the progress estimate.
inline constexpr double kPeakSolvesResonances = 50.0;
inline constexpr double kPeakSolvesLarge = 85.0;

/// The DOFs whose peaks are searched (torsion and/or bending).
inline int peak_dofs(DofModel dof) {
  return dof == DofModel::Coupled ? 2 : 1;
}

/// The uniform grid plus, with `refine`, points at nu_j + |mu_j| t around every eigenvalue j
/// whose resonance is in the range (t in 0, +-1/4, +-1/2, +-1, +-2, +-4: the undamped peaks are
/// only ~|mu_j| wide, 1e-4 of omega0 for Rotor 12, so a uniform grid alone misses them).
std::vector<double> response_grid(const ResponseAnalysis& a,
                                  const std::vector<ComplexFrequency>& modes);
/// The uniform grid alone.
std::vector<double> uniform_grid(const ResponseAnalysis& a);
/// The uniform grid plus, for a row without computed resonances, 3 points inside each of the
/// two cells beside every local maximum of the uniform grid's curves (`peaks`: indices).
std::vector<double> local_maxima_grid(const std::vector<double>& uniform,
                                      const std::vector<std::size_t>& peaks);

/// The blade amplitudes X (N x 2: h/b, alpha) at omega/omega0.
using ResponseFn = std::function<Eigen::MatrixXcd(double)>;
/// The responses at several frequencies.
using ResponseSweepFn = std::function<std::vector<ForcedResponse>(const std::vector<double>&)>;

/// max_s |X_s,dof| at each frequency of a grid, and the blade that attains it.
struct Curve {
  std::vector<double> amplitude;
  std::vector<int> blade;
  void add(const Eigen::MatrixXcd& X, int col);
};

/// Local maxima (not below both neighbours; ends included) of either curve.
std::vector<std::size_t> local_maxima(const Curve& a, const Curve& b);

/// Solves `grid` in chunks (progress between them) through `solve`, writes every row of
/// engine order R, and returns the curves (h, alpha).
void sweep_and_write(CsvWriter& csv, int R, double k, const std::vector<double>& grid,
                     const ResponseSweepFn& solve, std::size_t chunk, Progress& progress,
                     double units_per_point, Curve& h, Curve& alpha);

/// The peak of max_s |X_s,dof| near the best grid point, refined by golden section
/// (solvers/response_peak.hpp) inside the grid cell on either side of it, to `tolerance` in
/// omega/omega0.
ResponsePeak refine_peak(const ResponseFn& response, const std::vector<double>& grid,
                         const Curve& curve, ResponseDof dof, double tolerance);

}  // namespace bladerow::cli
