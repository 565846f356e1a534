#pragma once
// Which degrees of freedom each blade of a row keeps (Kaza & Kielb 1981, sec. II.E and IV.A:
// "uncoupled bending and uncoupled torsion cases ... can be treated as special cases").
//
//  * Coupled:     (h/b, alpha) per blade, the full 2x2 blocks of eq. (7)-(11).
//  * TorsionOnly: alpha only: the alpha rows and columns of every 2x2 block (1x1 blocks).
//  * BendingOnly: h/b only: the h rows and columns of every 2x2 block (1x1 blocks).
// Results are always reported with both columns (h/b, alpha); the dropped one is zero.
#include <string>

namespace bladerow {

enum class DofModel { Coupled, TorsionOnly, BendingOnly };

/// "coupled", "torsion-only", "bending-only".
std::string ToString(DofModel dof);
/// Inverse of ToString; also accepts "torsion" and "bending". Throws std::invalid_argument
/// listing the admissible names.
DofModel DofModelFromString(const std::string& name);

/// Degrees of freedom per blade: 2 (Coupled) or 1.
int dofs_per_blade(DofModel dof);

/// Index in the 2-vector (h/b, alpha) of local degree of freedom `local` (0 <= local <
/// dofs_per_blade(dof)): Coupled 0 -> 0, 1 -> 1; TorsionOnly 0 -> 1; BendingOnly 0 -> 0.
int full_dof_index(DofModel dof, int local);

}  // namespace bladerow
