#pragma once
// Internal: a bound on the whole spectrum of a mistuned row at one k from the Bauer-Fike discs
// of least_stable_eigen.hpp ("What is guaranteed"): every eigenvalue gamma of
// H = K^{-1}(M + A) lies within rho = kappa(V) ||H - H_0|| of a tuned eigenvalue of the row's
// mean blade (V the tuned modal matrix, block-diagonal in waves). The flutter search's
// critical stop on the least-stable path (flutter_search.cpp) uses the frequency floor: a
// crossing at reduced frequency k has V/(b omega0) = nu_bar / k (eq. 13), so no eigenvalue can
// cross slower than V where V k < the floor. Cost O(N d^3) (the tuned symbol and the per-wave
// condition numbers), no eigen-solve of the row.
#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/fast/tuned_symbol.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow::detail {

/// ||H - H_0|| estimated without kappa(V), for any axes (the axis transforms' change of A is
/// not included): max_s ||K_s^-1 M_s - H_0|| + max_s ||K_s^-1 - K_0^-1|| max_r ||A_r||.
double perturbation_estimate(const RowImpedance& model, const TunedSymbol& tuned);

/// Bauer-Fike radius kappa(V) ||H - H_0|| for a common elastic axis (+inf otherwise, and
/// where a tuned modal matrix is singular).
double bauer_fike_radius(const RowImpedance& model, const TunedSymbol& tuned);

/// min nu_bar (eq. 12, principal root) over the union of the Bauer-Fike discs at the table's
/// k: a lower bound on nu_bar of every eigenvalue of the row (the disc minimum is taken on 64
/// boundary samples plus their Lipschitz margin; nu_bar is harmonic). -inf when there is no
/// bound: mistuned elastic axes, a singular tuned modal matrix, or a disc reaching gamma = 0.
double least_stable_nu_bar_floor(const BladeRow& row, const AeroTable& table);

}  // namespace bladerow::detail
