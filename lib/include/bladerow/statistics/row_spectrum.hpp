#pragma once
// One sample row at one reduced frequency k, decomposed once for every per-sample quantity at
// that k (band_peak.hpp, least_stable_mode.hpp): the dense physical system
//   (H - gamma I) u = wake_rhs,   H = D + G A_phys   (solvers/aeroelastic_system.hpp,
//                                                     Formulation::Physical, u = X stacked
//                                                     blade-major, (h_s/b, alpha_s))
// with every eigenvalue gamma_j of H and, on request, the right eigenvectors V (H V = V Lambda).
// Dense, O((N d)^3) once: meant for the N d <= a few hundred of Monte Carlo studies.
//
// Backends (the same numbers to rounding, not bit-for-bit with each other):
//   Lapack  LAPACK's zgeev (OpenBLAS) through the library's wrapper: the faster single call,
//           but every LAPACK call of the process holds one lock (docs/fast_solvers.md), so
//           threads wait for each other during the decomposition;
//   Eigen   Eigen::ComplexEigenSolver: ~2x slower per call, no lock, so threads run it
//           concurrently.
// A study uses one backend for every sample (and the tuned reference), so its results do not
// depend on the number of threads.
#include <string>

#include <Eigen/Core>

#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/aeroelastic_system.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

enum class SpectrumBackend { Lapack, Eigen };
/// "lapack", "eigen".
std::string ToString(SpectrumBackend backend);
SpectrumBackend SpectrumBackendFromString(const std::string& name);

/// An aggregate (AeroelasticSystem has no default constructor): made by row_spectrum().
struct RowSpectrum {
  AeroelasticSystem system;  ///< Formulation::Physical at the table's k
  double k = 0.0;            ///< the table's reduced frequency (as given by the caller)
  Eigen::VectorXcd gamma;    ///< every eigenvalue of H, in the backend's order
  Eigen::MatrixXcd vectors;  ///< right eigenvectors (columns, unit 2-norm); empty without
  /// With vectors: V^{-1} wake_rhs (one LU of V), the modal coordinates of every engine
  /// order's unit wake (band_peak.hpp); empty without.
  Eigen::MatrixXcd modal_wake;
};

/// Assembles and decomposes. Throws std::invalid_argument for an invalid row / table,
/// std::runtime_error when the eigen-iteration fails.
RowSpectrum row_spectrum(const BladeRow& row, const AeroTable& table, double k,
                         SpectrumBackend backend, bool vectors);

/// The aerodynamic part of the physical system for one table (one k): A_phys and F_wake of
/// solvers/physical_system.hpp, which depend on N, the DOF model, the common elastic axis and
/// the table only, not on the blades' structural properties, and the system's to_waves map
/// (the inverse DFT). A study builds it once per k (PreparedStudy) instead of once per sample:
/// ~25 % of a 56-blade response sample, ~40 % of a least-stable one (bench/RESULTS.md).
struct PhysicalAero {
  int blades = 0;
  DofModel dof = DofModel::Coupled;
  double axis = 0.0;  ///< the common elastic axis it was built for
  double k = 0.0;
  Eigen::MatrixXcd A_phys;
  Eigen::MatrixXcd F_wake;
  Eigen::MatrixXcd to_waves;

  /// Same N and DOF model, every blade on `axis` (bit-equal).
  bool fits(const BladeRow& row) const;
};

/// For rows like `row` (which must have a common elastic axis: std::invalid_argument
/// otherwise) with `table` at k.
PhysicalAero physical_aero(const BladeRow& row, const AeroTable& table, double k);

/// row_spectrum(row, table, k, ...) with k = aero.k and the aerodynamic part taken from `aero`
/// (built from the same table) when it fits the row; the same bits as the call without it
/// (H = D + G A_phys and wake_rhs = -G F_wake by the same expressions; tested). A row it does
/// not fit (mistuned elastic axes, another N) is assembled in full.
RowSpectrum row_spectrum(const BladeRow& row, const AeroTable& table, const PhysicalAero& aero,
                         SpectrumBackend backend, bool vectors);

}  // namespace bladerow
