#pragma once
// The aerodynamic source of a façade problem (problem.hpp): where the per-r tables A_r, AD_r
// (solvers/aero_table.hpp, Kaza & Kielb eq. 9) of each reduced frequency k = omega b / V come
// from, with the caches that make repeated calls cheap.
//
//  * whitehead(geometry): Whitehead's incompressible cascade theory (aero/whitehead.hpp) for
//    the row's N phase angles beta_r = 2 pi r / N, about blade 0's elastic axis (the solvers
//    move the tables exactly to each blade's axis). Single-k analyses use direct tables
//    (cascade_coefficients_all), kept per k; flutter searches read a Chebyshev interpolant in
//    ln k over the search range (aero/aero_interpolant.hpp, relative error <= 1e-10), built
//    once per (N, axis, range) and kept with its tables: exactly what
//    find_flutter(row, geometry, ...) does, but shared by later searches of the same range.
//  * subsonic(geometry, M): the subsonic compressible cascade, 0 <= M < 1 (M = V / a_inf along
//    the chords; aero/subsonic_cascade.hpp, docs/compressible.md), same tables and conventions.
//    Every analysis computes each k directly (kept per k), the flutter search too: no
//    interpolant in k, because at M > 0 each beta_r meets an acoustic resonance at the k where
//    beta_r = beta_pm(k) (mod 2 pi; beta_pm is proportional to k) and the coefficients have a
//    square-root cusp in k there, which a Chebyshev interpolant in ln k would not resolve. A k
//    whose beta_r lies on a resonance (within 1e-9 rad) is an InvalidInput naming beta.
//  * tables(fn): a user's source (CFD, measurements, a synthetic table): fn(k) must return N
//    entries (the layers reject another size); used as it is for every analysis, kept per k.
//
// Copies share the caches (cheap to copy). A cache is keyed by (N, axis[, range]) and
// rebuilt when the problem's row changes them. Not thread-safe: one source per thread.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/aero_table.hpp"

namespace bladerow {

class AeroCache;  // flutter/aero_cache.hpp (internal: in-tree code only)
namespace detail {
struct AeroSourceState;
}

class AeroSource {
 public:
  /// No source: every analysis returns Status::InvalidInput ("problem.aero").
  AeroSource();
  static AeroSource whitehead(const CascadeGeometry& geometry, const AeroOptions& options = {});
  /// Throws std::invalid_argument naming `mach` unless 0 <= mach < 1 (no supersonic theory).
  /// options.terms: the pressure modes of the reference blade, as for Whitehead (0: default).
  static AeroSource subsonic(const CascadeGeometry& geometry, double mach,
                             const AeroOptions& options = {});
  /// Throws std::invalid_argument when fn is empty or a breakpoint is not finite.
  /// breakpoints: the k where fn's tables are not smooth in k (e.g. subsonic tables' acoustic
  /// resonances, resonant_frequencies in aero/subsonic_source.hpp); flutter searches put grid
  /// points beside each (RootLocusOptions::breakpoints).
  static AeroSource tables(AeroTableFn fn, std::string name = "user tables",
                           std::vector<double> breakpoints = {});

  /// "whitehead", "subsonic", the user's name, or "none".
  std::string name() const;
  /// The geometry of a Whitehead or subsonic source (nullopt for user tables / none).
  std::optional<CascadeGeometry> geometry() const;
  /// The Mach number: 0 for Whitehead, M for subsonic (nullopt for user tables / none).
  std::optional<double> mach() const;
  /// The source's AeroOptions (Whitehead and subsonic; defaults otherwise).
  AeroOptions options() const;
  bool empty() const { return state_ == nullptr; }
  /// The k in (k_min, k_max) where this source's tables for a row of `blades` blades are not
  /// smooth, ascending: subsonic (M > 0): every beta_r = 2 pi r / blades's acoustic resonances
  /// (the square-root cusps, docs/compressible.md §3); tables: the breakpoints given that lie
  /// in the range; Whitehead: none.
  std::vector<double> breakpoints(int blades, double k_min, double k_max) const;

  /// The table at k for a row of `blades` blades with blade 0's axis `axis` (Whitehead: about
  /// that axis), computed on first use. Throws std::invalid_argument for an empty source or a
  /// bad k / geometry (the façade catches it).
  const AeroTable& table(int blades, double axis, double k);
  /// The cache a flutter search over [k_min, k_max] reads (Whitehead: interpolated).
  AeroCache& flutter_tables(int blades, double axis, double k_min, double k_max);
  /// Tables computed so far by this source and its copies (direct + interpolated caches).
  int evaluations() const;

 private:
  AeroCache& direct_cache(int blades, double axis);
  std::shared_ptr<detail::AeroSourceState> state_;
};

}  // namespace bladerow
