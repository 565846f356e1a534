#pragma once
// Internal: the modes of a periodic row (blade s = blade s mod P, P < N) at one k from the
// flutter code's exact N/P blocks of P d (flutter/spectral_model.hpp), least stable first.
// Only the kept modes are expanded to N x 2 shapes, so the head of a large row is cheap.
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow::detail {

/// The `count` least stable modes (count < 0: all N d). Throws std::invalid_argument when the
/// row has no period below N.
EigenResult periodic_modes(const BladeRow& row, double k, const AeroTable& table, int count);

}  // namespace bladerow::detail
