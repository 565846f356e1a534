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

}  // namespace bladerow
