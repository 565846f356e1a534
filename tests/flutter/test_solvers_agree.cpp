// The flutter speed does not depend on the eigen back-end: the tuned per-r solver and both
// dense formulations agree on Rotor 12, tuned and randomly mistuned; and (d) the dense-vs-fast
// check, which waits for a fast eigen-solver.
#include <gtest/gtest.h>

#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "flutter/rotor12_case.hpp"

namespace bladerow {
namespace {

namespace r12 = detail::rotor12;

AeroCache& rotor12_aero() {
  static AeroCache cache(r12::geometry(), r12::kBlades, 0.0);
  return cache;
}

FlutterSummary search(const BladeRow& row, EigenBackend backend, double k_min, double k_max) {
  FlutterOptions o;
  o.locus.k_min = k_min;
  o.locus.k_max = k_max;
  o.locus.k_points = 6;
  o.locus.eigen = make_eigen_strategy(backend);
  // |mu_bar| <= 1e-13 pins k_F to ~1e-10 (d mu_bar / dk ~ 1e-3 here), below the 1e-9 compared.
  o.mu_tolerance = 1e-13;
  o.refine_all = false;
  return find_flutter(row, rotor12_aero(), o);
}

TEST(SolversAgree, TunedRowAllBackends) {
  const BladeRow row = r12::row(DofModel::TorsionOnly);
  const FlutterSummary tuned = search(row, EigenBackend::Tuned, 0.95, 1.2);
  ASSERT_EQ(tuned.status, FlutterStatus::Flutter) << tuned.FullReport();
  for (EigenBackend b : {EigenBackend::DenseEMatrix, EigenBackend::DensePhysical}) {
    const FlutterSummary dense = search(row, b, 0.95, 1.2);
    ASSERT_EQ(dense.status, FlutterStatus::Flutter) << ToString(b);
    EXPECT_NEAR(dense.flutter_speed() / tuned.flutter_speed(), 1.0, 1e-9) << ToString(b);
    EXPECT_EQ(dense.critical()->dominant_phases.front().r,
              tuned.critical()->dominant_phases.front().r);
  }
}

TEST(SolversAgree, RandomlyMistunedRowBothFormulations) {
  const BladeRow row = apply_deviations(r12::row(DofModel::TorsionOnly), BladeField::OmegaAlpha,
                                        random_normal_deviations(r12::kBlades, 0.005, 5));
  const FlutterSummary e = search(row, EigenBackend::DenseEMatrix, 0.6, 1.2);
  const FlutterSummary p = search(row, EigenBackend::DensePhysical, 0.6, 1.2);
  ASSERT_EQ(e.status, FlutterStatus::Flutter) << e.FullReport();
  ASSERT_EQ(p.status, FlutterStatus::Flutter) << p.FullReport();
  EXPECT_NEAR(p.flutter_speed() / e.flutter_speed(), 1.0, 1e-9);
  RecordProperty("V_F", std::to_string(e.flutter_speed()));
}

TEST(SolversAgree, DenseVersusFast) {
  GTEST_SKIP() << "No fast eigen-solver yet: lib/include/bladerow/fast/ (issue 4) offers the "
                  "FFT block-circulant operator and the row impedance, but no eigen strategy. "
                  "Plug one in as an EigenStrategy and compare flutter speeds here to 1e-8.";
}

}  // namespace
}  // namespace bladerow
