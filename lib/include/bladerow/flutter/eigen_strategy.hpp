#pragma once
// Which eigen-solver the root locus and the flutter search call at each reduced frequency k.
//
// The flutter code never assembles a matrix itself: at every k it asks the strategy for all
// eigenvalues gamma = (omega0/omega)^2 and normalised modes (solvers/eigenmode.hpp) of the row
// with that k's aerodynamic table, and tracks them. Any back-end plugs in through
// EigenStrategy::solve: the dense E-matrix or physical formulations (the references), the
// tuned per-r blocks, or a structured (FFT / low-rank) solver.
//
// Contract for a custom `solve`: it returns every tracked mode (the same number at every k,
// at least one), each with `gamma`, `frequency` and `blades` (N x 2 blade amplitudes, eq. 3)
// filled in as eigenmode.hpp states; `waves`, `wave_content` and `dominant_r` are reported in
// the flutter mode. The order of the modes is irrelevant (the tracker matches them).
#include <functional>
#include <string>

#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// All modes of `row` with the coefficients `table` (one k).
using EigenSolveFn = std::function<EigenResult(const BladeRow& row, const AeroTable& table)>;

struct EigenStrategy {
  std::string name;    ///< for reports ("dense-e-matrix", "tuned", or the user's name)
  EigenSolveFn solve;  ///< must be set
};

/// The built-in back-ends.
///  * DenseEMatrix:  eigen_e_matrix (eq. 10-12 literally), O((N d)^3) per k.
///  * DensePhysical: eigen_physical (block-circulant blade coordinates), O((N d)^3) per k.
///  * Tuned:         eigen_tuned (N blocks of d x d); throws for a mistuned row.
///  * Automatic:     Tuned when is_tuned(row), else DensePhysical (the same eigenvalues as
///                   DenseEMatrix, with a cheaper assembly: no E^{-1} (.) E products).
enum class EigenBackend { DenseEMatrix, DensePhysical, Tuned, Automatic };

/// "dense-e-matrix", "dense-physical", "tuned", "automatic".
std::string ToString(EigenBackend backend);
/// Inverse of ToString; throws std::invalid_argument listing the admissible names.
EigenBackend EigenBackendFromString(const std::string& name);

/// The strategy of a built-in back-end (name = ToString(backend)).
EigenStrategy make_eigen_strategy(EigenBackend backend = EigenBackend::Automatic);

}  // namespace bladerow
