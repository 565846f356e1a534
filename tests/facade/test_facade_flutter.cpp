// solve_flutter against the dense references of the flutter code: the E-matrix search of every
// branch (eq. 10-12 literally, Eigen's eigen-solver, direct tables) and, on a wider range of
// a 56-blade row, the dense-physical search on direct tables (the façade reads the problem's
// interpolated tables and picks its path itself).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bladerow/aero/subsonic_source.hpp"
#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/eigen_strategy.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "facade_rows.hpp"

namespace bladerow {
namespace {

using namespace facade_test;

FlutterSummary reference_search(const BladeRow& row, const FlutterRange& range,
                                EigenBackend backend) {
  AeroCache direct(r12::geometry(), row.size(), 0.0);  // direct tables, no interpolant
  FlutterOptions o;
  o.locus.k_min = range.k_min;
  o.locus.k_max = range.k_max;
  o.locus.k_points = range.points;
  o.mu_tolerance = 1e-13;
  o.refine_all = false;  // the critical crossing only
  o.locus.eigen = make_eigen_strategy(backend);
  return find_flutter(row, direct, o);
}

/// The critical crossing only, pinned as tightly as the references (|mu_bar| <= 1e-13).
AnalysisOptions critical_only() {
  AnalysisOptions o;
  o.flutter.mu_tolerance = 1e-13;
  o.flutter.refine_all = false;
  return o;
}

void expect_same_critical(const FlutterResult& got, const FlutterSummary& ref) {
  ASSERT_TRUE(got.IsSolutionUsable()) << got.BriefReport();
  ASSERT_EQ(ref.status, FlutterStatus::Flutter) << ref.FullReport();
  ASSERT_EQ(got.outcome(), FlutterStatus::Flutter) << got.FullReport();
  ASSERT_TRUE(got.flutter_speed().has_value());
  const FlutterCrossing& a = *got.critical();
  const FlutterCrossing& b = *ref.critical();
  EXPECT_NEAR(*got.flutter_speed() / b.speed, 1.0, 1e-8) << got.BriefReport();
  EXPECT_NEAR(a.k / b.k, 1.0, 1e-8);
  EXPECT_NEAR(a.nu_bar / b.nu_bar, 1.0, 1e-8);
  std::printf(
      "[ facade ] V_F %.12f (%s, %.2f s) vs %.12f (%s, %d eigen-solves, %.2f s): rel. diff %.2e\n",
      a.speed, got.path.c_str(), got.seconds, b.speed, ref.path.c_str(), ref.eigen_solves,
      ref.total_seconds, std::abs(a.speed / b.speed - 1.0));
}

TEST(FacadeFlutter, RandomRow12EqualsTheDenseEMatrixSearch) {
  Problem p = rotor12_problem(random_row(12, DofModel::Coupled, 0.002, 0.01, 11));
  p.k_range = {0.3, 1.6, 12};
  const FlutterResult got = solve_flutter(p, critical_only());
  EXPECT_EQ(got.status, Status::Converged) << got.BriefReport();
  EXPECT_EQ(got.method, Method::DensePhysical);
  EXPECT_EQ(got.path, "dense-physical");
  const FlutterSummary ref = reference_search(p.row, p.k_range, EigenBackend::DenseEMatrix);
  EXPECT_EQ(ref.path, "dense-e-matrix");
  expect_same_critical(got, ref);
}

// 56 blades, every one mistuned at random: on a range around the critical crossing the dense
// E-matrix search is affordable in Release (~1 s, 69 eigen-solves; skipped under ASan, where
// the N = 12 test above is the E-matrix check); on a wider range (k 0.35 .. 1), coupled, the
// dense-physical search on direct tables (below; ~9 s under ASan).
TEST(FacadeFlutter, RandomRow56EqualsTheDenseEMatrixSearchNearTheCrossing) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the dense E-matrix reference at N = 56 is too slow under ASan";
#endif
  Problem p = rotor12_problem(random_row(56, DofModel::TorsionOnly, 0.002));
  p.k_range = {0.4, 0.6, 3};
  const FlutterResult got = solve_flutter(p, critical_only());
  EXPECT_EQ(got.status, Status::Converged) << got.BriefReport();
  expect_same_critical(got, reference_search(p.row, p.k_range, EigenBackend::DenseEMatrix));
}

// The row of tests/consumer/main.cpp (V_F/(b omega0) = 2.00201100322 there).
TEST(FacadeFlutter, RandomRow56EqualsTheDensePhysicalSearchOnDirectTables) {
  Problem p = rotor12_problem(random_row(56, DofModel::Coupled, 0.002));
  p.k_range = {0.35, 1.0, 10};
  const FlutterResult got = solve_flutter(p, critical_only());
  EXPECT_EQ(got.path, "dense-physical");
  FlutterSummary ref = reference_search(p.row, p.k_range, EigenBackend::DensePhysical);
  expect_same_critical(got, ref);
}

// Subsonic tables have a square-root cusp at every acoustic resonance (docs/compressible.md §3)
// and a branch's mu_bar its extreme there. On the Rotor-12 row (N = 56 coupled, random sigma =
// 0.5 % on omega_alpha, seed 7, zeta = 0.002) at M = 0.7 one branch is unstable only on
// k ~ [0.66369, 0.66511], which ends 6e-6 past beta_13's resonance (k = 0.665102): the façade
// puts grid points beside every resonance (AeroSource::breakpoints, flutter/k_grid.hpp) and finds
// it from a 4-point grid, equal to a dense E-matrix search on a fine grid inside that interval;
// the same coarse search without the breakpoints steps over it.
TEST(FacadeFlutter, SubsonicSearchFindsTheCrossingBesideAResonance) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the N = 56 subsonic tables and E-matrix reference are too slow under ASan "
                  "(KGrid.BreakpointsAddAPointBesideEach runs the grid there)";
#endif
  const BladeRow row = random_row(56, DofModel::Coupled, 0.002, 0.005, 7);
  Problem p(row, AeroSource::subsonic(r12::geometry(), 0.7));
  p.k_range = {0.55, 0.8, 4};
  ASSERT_EQ(p.aero.breakpoints(56, 0.55, 0.8).size(), 6u);  // beta_11 .. beta_15, beta_53
  const FlutterResult got = solve_flutter(p, critical_only());

  AeroCache direct(subsonic_aero(r12::geometry(), 56, 0.0, 0.7));
  FlutterOptions o;
  o.locus.k_min = 0.6632;
  o.locus.k_max = 0.6656;
  o.locus.k_points = 16;  // ~9 points inside the unstable interval, no resonance inside
  o.mu_tolerance = 1e-13;
  o.refine_all = false;
  o.locus.eigen = make_eigen_strategy(EigenBackend::DenseEMatrix);
  const FlutterSummary fine = find_flutter(row, direct, o);
  expect_same_critical(got, fine);

  o.locus.k_min = 0.55;
  o.locus.k_max = 0.8;
  o.locus.k_points = 4;
  o.locus.eigen = make_eigen_strategy(EigenBackend::DensePhysical);
  const FlutterSummary blind = find_flutter(row, direct, o);  // no breakpoints
  EXPECT_FALSE(blind.critical() && std::abs(blind.critical()->k / fine.critical()->k - 1) < 1e-3)
      << blind.BriefReport();
}

// Method::Krylov: the least-stable subset path; the same V_F as the dense search, and the status
// says whether every k was certified.
TEST(FacadeFlutter, KrylovSubsetPathSaysWhetherItIsCertified) {
  Problem p = rotor12_problem(random_row(32, DofModel::TorsionOnly, 0.002, 0.01, 11));
  p.k_range = {0.4, 1.2, 6};
  AnalysisOptions o = critical_only();
  o.method = Method::Krylov;
  const FlutterResult got = solve_flutter(p, o);
  EXPECT_EQ(got.path, "least-stable");
  EXPECT_EQ(got.method, Method::Krylov);
  EXPECT_EQ(got.reason, "forced");
  EXPECT_FALSE(got.search->all_branches);
  EXPECT_EQ(got.status, got.search->certified ? Status::Converged : Status::Uncertified)
      << got.BriefReport();
  expect_same_critical(got, reference_search(p.row, p.k_range, EigenBackend::DensePhysical));
}

TEST(FacadeFlutter, PathsOfTheAutomaticRule) {
  AnalysisOptions o;
  o.flutter.refine_all = false;
  Problem tuned = rotor12_problem(make_tuned_row(8, r12::blade(), DofModel::TorsionOnly));
  tuned.k_range = {0.5, 1.5, 6};
  FlutterResult r = solve_flutter(tuned, o);
  EXPECT_EQ(r.method, Method::Tuned) << r.BriefReport();
  EXPECT_NE(r.reason.find("tuned"), std::string::npos);
  Problem alt = rotor12_problem(alternating_row(8, DofModel::TorsionOnly, 0.0));
  alt.k_range = tuned.k_range;
  r = solve_flutter(alt, o);
  EXPECT_EQ(r.method, Method::Periodic) << r.BriefReport();
  EXPECT_EQ(r.path, "periodic");
  o.method = Method::Schur;
  r = solve_flutter(alt, o);
  EXPECT_EQ(r.status, Status::InvalidInput);
  EXPECT_NE(r.message.find("options.method"), std::string::npos) << r.message;
  EXPECT_FALSE(r.IsSolutionUsable());
}

}  // namespace
}  // namespace bladerow
