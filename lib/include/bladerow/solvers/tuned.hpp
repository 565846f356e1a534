#pragma once
// Tuned blade rows: the waves r = 0 .. N-1 decouple (Kaza & Kielb 1981, eq. (1)): blade s moves
// as Y_r e^{i beta_r s}, and eq. (10) splits into N problems of size d (2x2 or 1x1):
//   [P_r - I gamma] Y_r = -G_0 AD_r q_r,   P_r = D_0 + G_0 A_r
// (D_0, G_0 of the common blade, A_r about its elastic axis). O(N d^3) instead of O((N d)^3).
#include <Eigen/Core>
#include <vector>

#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/wake_excitation.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// P_r for r = 0 .. N-1 (d x d each). Throws std::invalid_argument when the row is not tuned
/// (naming the first blade that differs) or the table does not match.
std::vector<Eigen::MatrixXcd> tuned_wave_matrices(const BladeRow& row, const AeroTable& table);

/// All N d eigenvalues and modes (normalised as in eigenmode.hpp: blade 0 real positive for a
/// pure travelling wave), least stable first.
EigenResult eigen_tuned(const BladeRow& row, const AeroTable& table);

/// Response of a tuned row: only wave R responds; every blade has the same amplitude.
ForcedResponse response_tuned(const BladeRow& row, const AeroTable& table,
                              const WakeExcitation& excitation, double omega_ratio);

}  // namespace bladerow
