// The critical flutter search (FlutterSearchMode::Critical, flutter/critical_scan.hpp: an
// eigenvalue-only scan from k_max down, steps resolved only where a slower onset is possible,
// stopped by the Gershgorin tail certificate) against the dense E-matrix search of every branch
// (the reference, FlutterSearchMode::AllBranches): the same V_F, k_F and nu_F to 1e-8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/aero/subsonic_cascade.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/flutter/k_grid.hpp"
#include "bladerow/structure/dof_model.hpp"
#include "flutter/cusp_sides.hpp"
#include "flutter/spectral_model.hpp"
#include "flutter/tail_certificate.hpp"
#include "flutter_rows.hpp"
#include "support/rotor12.hpp"

namespace bladerow {
namespace {

namespace r12 = test::rotor12;
using flutter_test::critical_rank_at_k_max;
using flutter_test::dof_name;
using flutter_test::make_row;
using flutter_test::name_of;
using flutter_test::Pattern;

struct CriticalCase {
  int blades;
  Pattern pattern;
  DofModel dof;
  double zeta;
  double k_min, k_max;
  int points;
};

FlutterOptions options_for(const CriticalCase& c, EigenBackend backend, FlutterSearchMode mode) {
  FlutterOptions o;
  o.locus.k_min = c.k_min;
  o.locus.k_max = c.k_max;
  o.locus.k_points = c.points;
  o.mu_tolerance = 1e-13;
  o.locus.eigen = make_eigen_strategy(backend);
  o.search = mode;
  return o;
}

class CriticalSearch : public ::testing::TestWithParam<CriticalCase> {};

TEST_P(CriticalSearch, EqualsTheDenseEMatrixSearch) {
  const CriticalCase c = GetParam();
  const BladeRow row = make_row(c.blades, c.pattern, c.dof, c.zeta);
  AeroCache aero(interpolated_whitehead_aero(r12::geometry(), c.blades, 0.0, c.k_min, c.k_max));
  // The reference: the E-matrix search; for N d > 64 (Eigen's solver, full continuity: 8-20 s)
  // the dense physical all-branch search, equal to it to 1e-8 by test_spectral_model.cpp.
  const bool large = c.blades * dofs_per_blade(c.dof) > 64;
  const FlutterSummary dense =
      find_flutter(row, aero,
                   options_for(c, large ? EigenBackend::DensePhysical : EigenBackend::DenseEMatrix,
                               FlutterSearchMode::AllBranches));
  // Forced on the dense physical path (one group: the scan applies to every row).
  const FlutterSummary fast = find_flutter(
      row, aero, options_for(c, EigenBackend::DensePhysical, FlutterSearchMode::Critical));
  ASSERT_EQ(fast.status, dense.status) << fast.FullReport() << dense.FullReport();
  EXPECT_EQ(dense.search, "all-branches");
  if (dense.status != FlutterStatus::UnstableAtKMax) {
    EXPECT_EQ(fast.search, "critical") << fast.BriefReport();
    EXPECT_TRUE(fast.certified);
    EXPECT_GT(fast.value_solves, 0);
  }
  ASSERT_EQ(dense.critical() == nullptr, fast.critical() == nullptr) << fast.FullReport();
  if (!dense.critical()) return;
  EXPECT_NEAR(fast.critical()->speed / dense.critical()->speed, 1.0, 1e-8) << fast.FullReport();
  EXPECT_NEAR(fast.critical()->k / dense.critical()->k, 1.0, 1e-8);
  EXPECT_NEAR(fast.critical()->nu_bar / dense.critical()->nu_bar, 1.0, 1e-8);
  EXPECT_EQ(fast.critical()->direction, CrossingDirection::Onset);
  std::printf("[ Critical ] %s\n", fast.BriefReport().c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Rows, CriticalSearch,
    ::testing::Values(CriticalCase{2, Pattern::Alternating, DofModel::Coupled, 0.0, 0.3, 1.6, 10},
                      CriticalCase{3, Pattern::Random, DofModel::Coupled, 0.002, 0.3, 1.6, 10},
                      CriticalCase{7, Pattern::Rogue, DofModel::TorsionOnly, 0.0, 0.3, 1.6, 10},
                      CriticalCase{7, Pattern::Tuned, DofModel::Coupled, 0.002, 0.3, 1.6, 10},
                      CriticalCase{12, Pattern::Random, DofModel::TorsionOnly, 0.002, 0.3, 1.6, 10},
                      CriticalCase{12, Pattern::Alternating, DofModel::Coupled, 0.0, 0.3, 1.6, 10},
                      CriticalCase{12, Pattern::Rogue, DofModel::Coupled, 0.002, 0.1, 3.0, 24},
                      CriticalCase{56, Pattern::Random, DofModel::Coupled, 0.002, 0.1, 1.6, 20},
                      CriticalCase{56, Pattern::Random, DofModel::TorsionOnly, 0.0, 0.3, 1.6, 10},
                      CriticalCase{56, Pattern::Rogue, DofModel::Coupled, 0.0, 0.5, 1.3, 8},
                      CriticalCase{56, Pattern::Tuned, DofModel::TorsionOnly, 0.002, 0.3, 1.6, 10}),
    [](const ::testing::TestParamInfo<CriticalCase>& info) {
      return "N" + std::to_string(info.param.blades) + name_of(info.param.pattern) +
             dof_name(info.param.dof) + (info.param.zeta > 0.0 ? "Damped" : "Undamped");
    });

// The constructed row of the least-stable test (test_spectral_model.cpp): the critical branch
// ranks 34th of 64 at k_max, far from the least stable there. The scan looks at every
// eigenvalue of every grid point, so it finds it.
TEST(CriticalSearch, FindsACriticalBranchThatIsNotTheLeastStableAtKMax) {
  const BladeRow row = make_row(32, Pattern::Random, DofModel::Coupled, 0.002);
  const CriticalCase c{32, Pattern::Random, DofModel::Coupled, 0.002, 0.3, 1.6, 12};
  AeroCache aero(interpolated_whitehead_aero(r12::geometry(), 32, 0.0, c.k_min, c.k_max));
  FlutterOptions o = options_for(c, EigenBackend::DenseEMatrix, FlutterSearchMode::AllBranches);
  o.keep_locus = true;
  const FlutterSummary dense = find_flutter(row, aero, o);
  ASSERT_TRUE(dense.critical() && dense.locus);
  EXPECT_GE(critical_rank_at_k_max(dense), 10);

  FlutterOptions a = options_for(c, EigenBackend::Automatic, FlutterSearchMode::Critical);
  a.refine_all = false;
  const FlutterSummary fast = find_flutter(row, aero, a);
  EXPECT_EQ(fast.search, "critical");
  EXPECT_EQ(fast.path, "dense-physical");
  ASSERT_NE(fast.critical(), nullptr) << fast.FullReport();
  EXPECT_NEAR(fast.critical()->speed / dense.critical()->speed, 1.0, 1e-8);
  EXPECT_NEAR(fast.critical()->k / dense.critical()->k, 1.0, 1e-8);
  // The default (Automatic) keeps the all-branch search and its crossing table.
  a.search = FlutterSearchMode::Automatic;
  EXPECT_EQ(find_flutter(row, aero, a).search, "all-branches");
}

// The tail certificate (tail_certificate.hpp) against the crossings of the dense E-matrix
// search (every branch, every crossing refined, a finer grid than the certificate's samples):
// from k_s at speed V its piece [reach, k_s] never holds a crossing slower than V (it must
// refuse where one is: the N = 12 row has onsets at k = 0.448 (V = 2.18), 0.384 (2.50), 0.139
// (5.31), ...), and it is not vacuous: several pieces cover many samples, several are cut
// short by a crossing they had to exclude.
TEST(TailCertificate, NeverCoversACrossingSlowerThanItsSpeed) {
  const BladeRow row = make_row(12, Pattern::Random, DofModel::Coupled, 0.002);
  const CriticalCase c{12, Pattern::Random, DofModel::Coupled, 0.002, 0.05, 3.0, 80};
  AeroCache aero(interpolated_whitehead_aero(r12::geometry(), 12, 0.0, c.k_min, c.k_max));
  const FlutterSummary dense = find_flutter(
      row, aero, options_for(c, EigenBackend::DenseEMatrix, FlutterSearchMode::AllBranches));
  ASSERT_GE(dense.crossings.size(), 5u) << dense.FullReport();
  const auto model =
      detail::make_spectral_model(row, make_eigen_strategy(EigenBackend::DensePhysical));
  int long_pieces = 0, refusals = 0;
  for (const double k_s : {0.25, 0.4, 0.5, 0.6, 0.8}) {
    const detail::ModeSet set = model->solve(0, k_s, aero.table(k_s));
    for (const double speed : {100.0, 3.0, 2.0, 1.6}) {
      const double reach =
          detail::certified_down_to(row, set.gamma, set.vectors, k_s, c.k_min, speed, aero);
      ASSERT_LE(reach, k_s);
      bool must_stop = false;
      for (const FlutterCrossing& x : dense.crossings) {
        if (x.k > k_s || !(x.speed < speed)) continue;
        must_stop = true;
        EXPECT_GT(reach, x.k) << "k_s " << k_s << " V " << speed << ": covers the crossing at k "
                              << x.k << " V " << x.speed;
      }
      refusals += must_stop && reach < k_s ? 1 : 0;  // went some way, stopped before it
      long_pieces += reach < k_s / 1.2 ? 1 : 0;
    }
  }
  EXPECT_GE(refusals, 3);
  EXPECT_GE(long_pieces, 8);
}

// Tables with a square-root cusp between the certificate's samples (a synthetic stand-in for a
// subsonic source's acoustic resonance, docs/compressible.md §9): l_hh of every wave gains
// i c (1 - sqrt(|k - b| / w))_+, which destabilises a bending mode on a window of ~1e-3 around
// b = 0.3 at V ~ 1.18, slower than the row's torsion onset (V = 2.18 at k = 0.448). The samples
// k_s / 1.05^j step over the window, so without the breakpoint the certificate covers the
// crossing (the first check: this test can fail); given the breakpoint it samples beside the
// cusp and stops above the crossing, and the critical search finds the dense E-matrix search's
// V_F (the reference: every branch at every grid point, b (1 - 1e-6) among them).
TEST(TailCertificate, SamplesBesideTheBreakpointsOfTheTables) {
  const BladeRow row = make_row(12, Pattern::Random, DofModel::Coupled, 0.002);
  const double b = 0.3, c = 10.0, w = 0.002;
  const AeroTableFn smooth = interpolated_whitehead_aero(r12::geometry(), 12, 0.0, 0.05, 3.0);
  AeroCache aero([&](double k) {
    AeroTable t = smooth(k);
    const double bump = std::max(0.0, 1.0 - std::sqrt(std::abs(k - b) / w));
    for (AeroCoefficients& a : t.per_r) a.motion(0, 0) += std::complex<double>(0.0, c * bump);
    return t;
  });
  const CriticalCase cc{12, Pattern::Random, DofModel::Coupled, 0.002, 0.05, 3.0, 80};
  FlutterOptions o = options_for(cc, EigenBackend::DenseEMatrix, FlutterSearchMode::AllBranches);
  o.locus.breakpoints = {b};
  const FlutterSummary dense = find_flutter(row, aero, o);
  ASSERT_NE(dense.critical(), nullptr) << dense.FullReport();
  const FlutterCrossing bump = *dense.critical();
  ASSERT_NEAR(bump.k, b, 2 * w) << dense.FullReport();
  ASSERT_LT(bump.speed, 1.3);

  const auto model =
      detail::make_spectral_model(row, make_eigen_strategy(EigenBackend::DensePhysical));
  const double speed = 2.1768;  // just below the torsion onset's, as the scan would try it
  for (const double k_s : {0.44, 0.4, 0.36}) {
    const detail::ModeSet set = model->solve(0, k_s, aero.table(k_s));
    const double blind =
        detail::certified_down_to(row, set.gamma, set.vectors, k_s, cc.k_min, speed, aero);
    EXPECT_LT(blind, bump.k) << "k_s " << k_s << ": the samples no longer step over the cusp";
    const double reach =
        detail::certified_down_to(row, set.gamma, set.vectors, k_s, cc.k_min, speed, aero, {b});
    EXPECT_GT(reach, bump.k) << "k_s " << k_s << ": covers the crossing at k " << bump.k;
  }

  o.locus.eigen = make_eigen_strategy(EigenBackend::DensePhysical);
  o.search = FlutterSearchMode::Critical;
  const FlutterSummary fast = find_flutter(row, aero, o);
  ASSERT_NE(fast.critical(), nullptr) << fast.FullReport();
  EXPECT_EQ(fast.search, "critical");
  EXPECT_NEAR(fast.critical()->speed / bump.speed, 1.0, 1e-8) << fast.FullReport();
  EXPECT_NEAR(fast.critical()->k / bump.k, 1.0, 1e-8);
}

// A crossing exactly on a breakpoint. The source (smooth Whitehead tables plus an odd
// square-root cusp c sgn(k - b) sqrt(|k - b|) on Im l_aa, c < 0 (the sign that adds no other
// crossing nearby), b = the row's own onset k_F) refuses every k within 1e-9 b of b, as a
// subsonic source refuses an acoustic resonance. Brent's
// iterates from the bracket at b (1 - 1e-6) approach b without bound: the refinement must keep
// its trial points off b, and stop at the gap with the crossing pinned to ~1e-7, its speed the
// smooth search's (the cusp term vanishes at b).
TEST(CriticalSearch, RefinementStaysOffABreakpoint) {
  const BladeRow row = make_row(12, Pattern::Random, DofModel::Coupled, 0.002);
  const AeroTableFn smooth = interpolated_whitehead_aero(r12::geometry(), 12, 0.0, 0.05, 3.0);
  const CriticalCase cc{12, Pattern::Random, DofModel::Coupled, 0.002, 0.3, 1.6, 10};
  AeroCache plain(smooth);
  const FlutterSummary ref = find_flutter(
      row, plain, options_for(cc, EigenBackend::DensePhysical, FlutterSearchMode::Critical));
  ASSERT_NE(ref.critical(), nullptr) << ref.FullReport();
  const double b = ref.critical()->k;
  for (const double c : {-0.05, -0.5}) {
    AeroCache aero([&](double k) {
      if (std::abs(k - b) < 1e-9 * b) {
        throw AcousticResonanceError("on the synthetic resonance", 0.0, 0.0);
      }
      AeroTable t = smooth(k);
      const double cusp = (k > b ? c : -c) * std::sqrt(std::abs(k - b));
      for (AeroCoefficients& a : t.per_r) a.motion(1, 1) += std::complex<double>(0.0, cusp);
      return t;
    });
    for (const FlutterSearchMode mode :
         {FlutterSearchMode::Critical, FlutterSearchMode::AllBranches}) {
      FlutterOptions o = options_for(cc, EigenBackend::DensePhysical, mode);
      o.locus.breakpoints = {b};
      FlutterSummary got;
      ASSERT_NO_THROW(got = find_flutter(row, aero, o)) << "c " << c;
      ASSERT_NE(got.critical(), nullptr) << got.FullReport();
      EXPECT_NEAR(got.critical()->k / b, 1.0, 2e-7) << "c " << c << got.FullReport();
      EXPECT_NEAR(got.critical()->speed / ref.critical()->speed, 1.0, 1e-6) << got.FullReport();
    }
  }
}

// A hump on the side of a cusp (flutter/cusp_sides.hpp). Smooth Whitehead tables plus, below a
// breakpoint b, the cusp term i c u (1 - u / w) on l_aa (u = sqrt(b - k), zero for u >= w,
// w = 0.6 u_s with u_s = sqrt(b - g), g the grid point below b's point b (1 - 1e-6)): mu_bar of
// the torsion modes rises from the tip to an interior maximum at u = w / 2 and back, unstable
// on a window that neither b (1 - 1e-6) nor g sees. The reference: the all-branch search on a
// 400-point grid over [g, b (1 - 1e-6)]. The plain grid's all-branch search (no cusp-side
// screen) misses it (the first check: this test can fail); the critical search, whose screen
// flags the side and steps through its extra points, equals the reference.
TEST(CriticalSearch, ResolvesAHumpOnTheSideOfACusp) {
  const BladeRow row = make_row(12, Pattern::Random, DofModel::Coupled, 0.002);
  const double b = 0.8, c = 32.0;
  const CriticalCase cc{12, Pattern::Random, DofModel::Coupled, 0.002, 0.05, 3.0, 40};
  const std::vector<double> grid =
      make_k_grid(cc.k_min, cc.k_max, cc.points, KSpacing::Logarithmic, {b});
  const double g = *std::prev(std::lower_bound(grid.begin(), grid.end(), b * (1.0 - 2e-6)));
  const double w = 0.6 * std::sqrt(b - g);
  const AeroTableFn smooth = interpolated_whitehead_aero(r12::geometry(), 12, 0.0, 0.05, 3.0);
  AeroCache aero([&](double k) {
    AeroTable t = smooth(k);
    const double u = k < b ? std::sqrt(b - k) : w;
    const double hump = u < w ? c * u * (1.0 - u / w) : 0.0;
    for (AeroCoefficients& a : t.per_r) a.motion(1, 1) += std::complex<double>(0.0, hump);
    return t;
  });
  FlutterOptions fine =
      options_for(cc, EigenBackend::DensePhysical, FlutterSearchMode::AllBranches);
  fine.locus.k_min = g;
  fine.locus.k_max = b * (1.0 - kBreakpointOffset);
  fine.locus.k_points = 400;
  fine.locus.spacing = KSpacing::Linear;
  const FlutterSummary ref = find_flutter(row, aero, fine);
  ASSERT_NE(ref.critical(), nullptr) << ref.FullReport();
  const FlutterCrossing hump = *ref.critical();
  ASSERT_GT(hump.k, g);
  ASSERT_LT(hump.k, b);

  FlutterOptions o = options_for(cc, EigenBackend::DensePhysical, FlutterSearchMode::AllBranches);
  o.locus.breakpoints = {b};
  const FlutterSummary plain = find_flutter(row, aero, o);
  ASSERT_NE(plain.critical(), nullptr) << plain.FullReport();
  EXPECT_GT(plain.critical()->speed, 1.5 * hump.speed) << "the plain grid sees the hump";

  o.search = FlutterSearchMode::Critical;
  const FlutterSummary got = find_flutter(row, aero, o);
  ASSERT_NE(got.critical(), nullptr) << got.FullReport();
  EXPECT_EQ(got.search, "critical");
  EXPECT_GE(got.flagged_sides, 1);
  EXPECT_LE(got.side_points, detail::CuspSides::kPointsPerSide * got.flagged_sides);
  EXPECT_NEAR(got.critical()->speed / hump.speed, 1.0, 1e-8) << got.FullReport();
  EXPECT_NEAR(got.critical()->k / hump.k, 1.0, 1e-8);
}

TEST(CriticalSearch, ModeNamesRoundTrip) {
  for (FlutterSearchMode m : {FlutterSearchMode::Automatic, FlutterSearchMode::AllBranches,
                              FlutterSearchMode::Critical}) {
    EXPECT_EQ(FlutterSearchModeFromString(ToString(m)), m);
  }
  EXPECT_THROW(FlutterSearchModeFromString("fast"), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
