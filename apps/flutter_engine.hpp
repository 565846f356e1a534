#pragma once
// The solver layer of `bladerow run`: aerodynamic tables (once per k), eigen-solves, root
// loci and flutter searches, behind one small interface so the back-end can change without
// touching the analyses.
//
// The root locus and the flutter search are the library's (lib/include/bladerow/flutter/:
// compute_root_locus and find_flutter, with one AeroCache per run so that a sweep computes
// each k's coefficients once); the eigen-solver at each k is the case's choice
// (solver.method: the tuned per-r blocks or a dense formulation). This layer only maps the
// case's options onto the library's and the library's results onto the tables; another
// back-end (the structured solvers of lib/include/bladerow/fast/) plugs in here.
#include <complex>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "bladerow/flutter/eigen_strategy.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "case.hpp"

namespace bladerow::cli {

/// One branch of a root locus at one k.
struct LocusPoint {
  std::complex<double> gamma;
  ComplexFrequency frequency;
  int dominant_r = 0;
};

struct Locus {
  std::vector<double> k;  ///< ascending
  int branches = 0;
  std::vector<std::vector<LocusPoint>> points;  ///< points[i][b]: branch b at k[i]
  int eigen_solves = 0;
  std::string path;  ///< the eigen path that ran (FlutterSummary::path's vocabulary)
  int groups = 1;    ///< independent blocks the branches were tracked in
};

/// One refined (or estimated) crossing of mu_bar = 0.
struct Crossing {
  int branch = 0;
  bool onset = true;  ///< stable -> unstable as k decreases (speed increases)
  double k = 0.0, nu_bar = 0.0, speed = 0.0, mu_bar = 0.0;
  int dominant_r = 0;
  bool converged = false;
};

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct FlutterOutcome {
  /// "flutter", "stable-in-range", "unstable-at-k-max", "unstable-over-range", "not-converged".
  std::string status;
  double k_F = kNaN, nu_F = kNaN, V_F = kNaN, omega_F = kNaN;
  int dominant_r = -1;
  Eigenmode mode;  ///< the flutter mode (when status is flutter or not-converged)
  bool has_mode = false;
  std::vector<Crossing> crossings;  ///< every crossing found, by speed ascending
  int eigen_solves = 0;
  std::string path;    ///< the eigen path that ran (FlutterSummary::path)
  int groups = 1;      ///< independent blocks the branches were tracked in
  std::string report;  ///< one line
};

/// The library back-end of the root locus / flutter search for a case's solver.method.
EigenBackend flutter_backend(SolverMethod method);

class FlutterEngine {
 public:
  /// Tables about `reference_axis` (the solvers move them exactly to each blade's axis).
  FlutterEngine(const CascadeGeometry& geometry, int blades, double reference_axis,
                const AeroOptions& options, SolverMethod method);
  ~FlutterEngine();
  FlutterEngine(const FlutterEngine&) = delete;
  FlutterEngine& operator=(const FlutterEngine&) = delete;

  /// The per-r table at k (computed once, then cached).
  const AeroTable& table(double k);
  /// All modes at k with the case's solver (least stable first); `used` names the solver.
  EigenResult eigen(const BladeRow& row, double k, std::string* used = nullptr);

  Locus root_locus(const BladeRow& row, const KRange& range);
  FlutterOutcome flutter(const BladeRow& row, const KRange& range);

  /// "library" or "dense-adapter", and a sentence for results.json.
  static std::string backend_name();
  static std::string backend_description();
  /// What eigen-solver `method` means for `row` ("tuned", "dense-e-matrix", ...).
  static std::string eigen_solver_name(SolverMethod method, const BladeRow& row);

  int aero_evaluations() const;
  double aero_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bladerow::cli
