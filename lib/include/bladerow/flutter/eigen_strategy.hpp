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
#include <optional>
#include <string>

#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// All modes of `row` with the coefficients `table` (one k).
using EigenSolveFn = std::function<EigenResult(const BladeRow& row, const AeroTable& table)>;

/// The built-in back-ends.
///  * DenseEMatrix:  eigen_e_matrix (eq. 10-12 literally), O((N d)^3) per k: the reference.
///  * DensePhysical: the dense eigen-solve of H = D + G A_phys (block-circulant blade
///                   coordinates, eq. 10'), O((N d)^3) per k.
///  * Tuned:         the N per-r blocks of d x d (eq. 1); throws for a mistuned row.
///  * Periodic:      a row whose blades repeat with period P (blade s = blade s mod P, P | N,
///                   e.g. alternating mistuning P = 2): N/P exact blocks of size P d
///                   (flutter/spectral_model.hpp derives them); throws when P = N.
///  * LeastStable:   the 10 least stable modes at every k (fast/least_stable_eigen.hpp:
///                   shift-invert Arnoldi on the FFT operator, O(N log N) per solve): a SUBSET
///                   of the spectrum. The search then reports all_branches = false and whether
///                   every k was certified (the solver's Bauer-Fike bound, and the 10th mu_bar
///                   <= 0 so that no unstable eigenvalue was left out); an uncertified search
///                   can miss a branch that crosses mu_bar = 0 outside the tracked set.
///  * Secular:       a row with a few mistuned blades (m blades differ from the most common
///                   one; common elastic axis): every eigenvalue by the secular equation of
///                   size m d (fast/secular_eigen.hpp, O((N d)^2) per k), complete by its trace
///                   check (an incomplete solve is an error, never a silent subset).
///  * Automatic:     Tuned when the row is tuned, Periodic when its period P is below N, else
///                   DensePhysical (the same eigenvalues as DenseEMatrix, cheaper assembly) up
///                   to N d = 512 unknowns, else Secular for a few mistuned blades (m d <= 16,
///                   N d <= 4096: every branch, certified), else LeastStable.
/// The root locus and the flutter search track branches within each independent block
/// (wave r, or the P waves of a periodic block), which is exact: blocks never exchange modes.
enum class EigenBackend {
  DenseEMatrix,
  DensePhysical,
  Tuned,
  Periodic,
  LeastStable,
  Automatic,
  Secular
};

struct EigenStrategy {
  std::string name;    ///< for reports ("dense-e-matrix", "tuned", or the user's name)
  EigenSolveFn solve;  ///< must be set
  /// Set by make_eigen_strategy: the root locus and the flutter search then run the built-in
  /// block solvers directly (and never build the N x 2 shapes of every mode). Unset for a
  /// user's strategy, whose `solve` is called at every k.
  std::optional<EigenBackend> backend = std::nullopt;
};

/// "dense-e-matrix", "dense-physical", "tuned", "periodic", "least-stable", "automatic",
/// "secular".
std::string ToString(EigenBackend backend);
/// Inverse of ToString; throws std::invalid_argument listing the admissible names.
EigenBackend EigenBackendFromString(const std::string& name);

/// The path a root locus or a flutter search with `strategy` runs for `row`, without solving:
/// "tuned", "periodic", "dense-physical", "dense-e-matrix", "least-stable", "secular" or the
/// strategy's
/// name, and the
/// number of independent blocks its branches are tracked in. Throws std::invalid_argument
/// where make_eigen_strategy's backend does not apply to the row (e.g. Tuned for a mistuned row).
struct EigenPath {
  std::string path;
  int groups = 1;
};
EigenPath describe_eigen_path(const BladeRow& row, const EigenStrategy& strategy);

/// The strategy of a built-in back-end (name = ToString(backend)).
EigenStrategy make_eigen_strategy(EigenBackend backend = EigenBackend::Automatic);

}  // namespace bladerow
