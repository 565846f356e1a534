#pragma once
// Mistuning patterns (Kaza & Kielb 1981, sec. IV.B) and their application to a BladeRow.
//
// A pattern is a vector of N per-blade deviations d_s. Applying it to field f with scale
//   Relative: f_s <- f_s (1 + d_s)        Absolute: f_s <- f_s + d_s
// (Absolute is for fields whose nominal value may be zero: x_alpha, a, zeta_h, zeta_alpha.)
//
//  * alternating(delta): d_s = +delta/2 on even s, -delta/2 on odd s. With Relative scale,
//    "1 % alternating mistuning" of omega_alpha is delta = 0.01 and gives 1.005 / 0.995
//    (the paper's example). For odd N blades N-1 and 0 are both "even" neighbours.
//  * random normal(sigma, seed): d_s = sigma z_s, z_s from standard_normal_sequence(seed, N)
//    (random_normal.hpp): the same on every platform. Not re-centred: for omega_alpha the mean
//    is absorbed by omega0 = mean(omega_alpha) (blade_row.hpp), which is the paper's "mean
//    omega_alpha/omega0 of 1".
//  * rogue blade(s, delta): d_s = delta on blade s, 0 elsewhere.
//  * explicit: per-blade values set directly (set_blade_values), or any deviation vector.
#include <cstdint>
#include <string>
#include <vector>

#include "bladerow/structure/blade_field.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

enum class MistuningScale { Relative, Absolute };
/// "relative", "absolute".
std::string ToString(MistuningScale scale);
MistuningScale MistuningScaleFromString(const std::string& name);

enum class MistuningKind { None, Alternating, RandomNormal, RogueBlade, Explicit };
/// "none", "alternating", "random-normal", "rogue-blade", "explicit".
std::string ToString(MistuningKind kind);
MistuningKind MistuningKindFromString(const std::string& name);

/// Deviations +delta/2 (even blades), -delta/2 (odd blades); blades >= 1, delta finite.
std::vector<double> alternating_deviations(int blades, double delta);
/// Deviations sigma z_s with z from standard_normal_sequence(seed, blades); sigma >= 0.
std::vector<double> random_normal_deviations(int blades, double sigma, std::uint64_t seed);
/// Deviation delta on blade `blade` (0 <= blade < blades), zero elsewhere.
std::vector<double> rogue_blade_deviations(int blades, int blade, double delta);

/// Returns `row` with field f_s replaced as described above. deviations.size() must be N.
/// The result is validated (e.g. a relative deviation <= -1 of a frequency is an error).
BladeRow apply_deviations(const BladeRow& row, BladeField field,
                          const std::vector<double>& deviations,
                          MistuningScale scale = MistuningScale::Relative);

/// Returns `row` with f_s = values[s] (the explicit per-blade list); values.size() must be N.
BladeRow set_blade_values(const BladeRow& row, BladeField field, const std::vector<double>& values);

/// A declarative description of one mistuning (what a case file holds).
struct MistuningSpec {
  MistuningKind kind = MistuningKind::None;
  BladeField field = BladeField::OmegaAlpha;
  MistuningScale scale = MistuningScale::Relative;
  double level = 0.0;          ///< delta (Alternating, RogueBlade) or sigma (RandomNormal)
  std::uint64_t seed = 0;      ///< RandomNormal
  int blade = 0;               ///< RogueBlade
  std::vector<double> values;  ///< Explicit: the per-blade values of `field` (size N)

  /// Throws std::invalid_argument for a non-finite level, negative sigma, blade out of range
  /// or a values list whose size is not `blades`.
  void validate(int blades) const;
};

/// Applies one spec (validated against row.size()) and returns the mistuned row.
BladeRow apply_mistuning(const BladeRow& row, const MistuningSpec& spec);

}  // namespace bladerow
