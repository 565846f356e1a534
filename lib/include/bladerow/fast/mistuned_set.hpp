#pragma once
// Which blades of a row are "mistuned" relative to a reference (tuned) blade, for the
// low-rank solvers: Z(gamma) = T(gamma) + P dZ(gamma) P^T with T the tuned row of reference
// blades (tuned_symbol.hpp), P the N d x m d selection of the m mistuned blades and
//   dZ(gamma) = blockdiag_{s in set} [(M_s - M_0) - gamma (K_s - K_0)]    (row_impedance.hpp)
// Mistuning lives only in the block-diagonal structural part; the aerodynamic coupling of a
// common elastic axis is unchanged by it.
#include <optional>
#include <vector>

#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// The blade that occurs most often in `row` (exact field-by-field equality; ties: the one
/// that occurs first). For a row with one rogue blade this is the nominal blade.
BladeProperties most_common_blade(const BladeRow& row);

/// Indices s (ascending) with row.blades[s] != reference.
std::vector<int> mistuned_blades(const BladeRow& row, const BladeProperties& reference);

}  // namespace bladerow
