// NASA Rotor 12 (Kaza & Kielb 1981, table 1; tests/support/rotor12.hpp): the paper's
// flutter-speed statements about figs. 6, 10, 11 and 12, checked on what the physics gives,
// with narrow k ranges around the crossings so that the suite stays fast. The full curves are
// written by bench/bench_flutter --curves (examples/rotor12/flutter/); docs/flutter.md lists
// every number beside the paper's. Each measured speed is printed ("[ Rotor12 ] ...") and
// recorded as a test property.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/flutter/flutter_sweep.hpp"
#include "support/rotor12.hpp"
#include "support/search_options.hpp"

namespace bladerow {
namespace {

namespace r12 = test::rotor12;

/// V_F/(b omega0) of `row` searched over [k_min, k_max] (the critical crossing only).
double flutter_speed(const BladeRow& row, double k_min, double k_max, int points,
                     const std::string& label) {
  const FlutterSummary s =
      find_flutter(row, r12::aero(), test::critical_search(k_min, k_max, points));
  EXPECT_EQ(s.status, FlutterStatus::Flutter) << label << ": " << s.FullReport();
  if (!s.critical()) return NAN;
  std::printf("[ Rotor12 ] %-44s V_F/(b omega0) = %.6f  k_F = %.5f  nu_F = %.5f  r = %d\n",
              label.c_str(), s.critical()->speed, s.critical()->k, s.critical()->nu_bar,
              s.critical()->dominant_phases.front().r);
  ::testing::Test::RecordProperty(label, std::to_string(s.critical()->speed));
  return s.critical()->speed;
}

BladeRow alternating(const BladeRow& tuned, double delta) {
  return parameter_row_factory(tuned, SweptParameter::AlternatingMistuning)(delta);
}

// Fig. 6: torsion-only, a = 0, alternating mistuning, zeta_alpha = 0 and 0.002.
TEST(Rotor12Flutter, Fig6TorsionalFlutterSpeedVsMistuning) {
  const std::vector<double> levels = {0.0, 0.01, 0.05, 0.10};
  std::map<std::pair<double, double>, double> speeds;
  auto v = [&](double zeta, double d) { return speeds.at({zeta, d}); };
  for (double zeta : {0.0, 0.002}) {
    for (double d : levels) {
      const BladeRow row = alternating(r12::row(DofModel::TorsionOnly, 0.0, 0.357, zeta), d);
      speeds[{zeta, d}] = flutter_speed(
          row, 0.25, 1.5, 10,
          "fig6 torsion delta=" + std::to_string(d) + " zeta=" + std::to_string(zeta));
    }
  }
  // Undamped: monotone rise.
  for (std::size_t i = 1; i < levels.size(); ++i) {
    EXPECT_GT(v(0.0, levels[i]), v(0.0, levels[i - 1]));
  }
  // "When the mistuning level is 5 percent and more, the additional benefit is modest": the
  // mean slope over 5-10 % is less than half the mean slope over 0-5 %.
  const double below = (v(0.0, 0.05) - v(0.0, 0.0)) / 5.0;
  const double above = (v(0.0, 0.10) - v(0.0, 0.05)) / 5.0;
  EXPECT_LT(above, 0.5 * below) << "slopes per % " << below << ", " << above;
  // Damping raises the speed everywhere; its relative benefit is largest at 0-1 %.
  std::vector<double> benefit;
  for (double d : levels) {
    EXPECT_GT(v(0.002, d), v(0.0, d));
    benefit.push_back(v(0.002, d) / v(0.0, d) - 1.0);
  }
  EXPECT_GT(std::min(benefit[0], benefit[1]), std::max(benefit[2], benefit[3]));
  std::printf(
      "[ Rotor12 ] fig6 slope below 5 %% = %.4f /%%, above = %.4f /%%; damping benefit "
      "0/1/5/10 %% = %.3f %.3f %.3f %.3f\n",
      below, above, benefit[0], benefit[1], benefit[2], benefit[3]);
}

// Fig. 10: tuned, zeta = 0.002, c.g. at mid-chord, a = -0.5, 0, 0.5.
TEST(Rotor12Flutter, Fig10ElasticAxis) {
  auto speed = [](DofModel dof, double a, double omega_h) {
    return flutter_speed(r12::row(dof, a, omega_h, 0.002), 0.2, 1.5, 12,
                         "fig10 " + ToString(dof) + " a=" + std::to_string(a) +
                             " omega_h=" + std::to_string(omega_h));
  };
  // Torsion-only: mid-chord is the worst axis.
  const double t_fwd = speed(DofModel::TorsionOnly, -0.5, 0.357);
  const double t_mid = speed(DofModel::TorsionOnly, 0.0, 0.357);
  const double t_aft = speed(DofModel::TorsionOnly, 0.5, 0.357);
  EXPECT_LT(t_mid, t_fwd);
  EXPECT_LT(t_mid, t_aft);
  // Coupled: the best axis depends on omega_h/omega0. Below 1 (0.5) the 75 % axis is best,
  // well above 1 (2) the 25 % axis. At omega_h/omega0 = 1 itself the paper names the 75 %
  // axis; here the two off-mid-chord axes tie within 1 % (25 % ahead by 0.6 %, docs/flutter.md)
  // and both clearly beat mid-chord.
  const double low_fwd = speed(DofModel::Coupled, -0.5, 0.5);
  const double low_mid = speed(DofModel::Coupled, 0.0, 0.5);
  const double low_aft = speed(DofModel::Coupled, 0.5, 0.5);
  EXPECT_GT(low_aft, std::max(low_fwd, low_mid));
  const double high_fwd = speed(DofModel::Coupled, -0.5, 2.0);
  const double high_mid = speed(DofModel::Coupled, 0.0, 2.0);
  const double high_aft = speed(DofModel::Coupled, 0.5, 2.0);
  EXPECT_GT(high_fwd, std::max(high_mid, high_aft));
  const double one_fwd = speed(DofModel::Coupled, -0.5, 1.0);
  const double one_mid = speed(DofModel::Coupled, 0.0, 1.0);
  const double one_aft = speed(DofModel::Coupled, 0.5, 1.0);
  EXPECT_NEAR(one_aft / one_fwd, 1.0, 0.01);
  EXPECT_GT(std::min(one_fwd, one_aft), 1.05 * one_mid);
  // "When the elastic axis is off the midchord, the effect of bending-torsion coupling on
  // flutter speed is significant" (> 10 % against torsion-only at omega_h/omega0 = 0.5 and 2).
  EXPECT_GT(std::abs(low_aft / t_aft - 1.0), 0.10);
  EXPECT_GT(std::abs(high_fwd / t_fwd - 1.0), 0.10);
}

// Fig. 12 / sec. IV.B: at omega_h/omega0 = 0.357 and a = 0 the coupled flutter speed is, "for
// all practical purposes", the torsion-only one (within 3 %), tuned and mistuned.
TEST(Rotor12Flutter, CoupledMatchesTorsionOnlyAtMidChord) {
  for (double zeta : {0.0, 0.002}) {
    const double t = flutter_speed(r12::row(DofModel::TorsionOnly, 0.0, 0.357, zeta), 0.5, 1.3, 6,
                                   "a=0 torsion tuned zeta=" + std::to_string(zeta));
    const double c = flutter_speed(r12::row(DofModel::Coupled, 0.0, 0.357, zeta), 0.5, 1.3, 6,
                                   "a=0 coupled tuned zeta=" + std::to_string(zeta));
    EXPECT_NEAR(c / t, 1.0, 0.03);
  }
  const double t1 = flutter_speed(alternating(r12::row(DofModel::TorsionOnly), 0.01), 0.55, 0.8, 4,
                                  "a=0 torsion 1% alternating");
  const double c1 = flutter_speed(alternating(r12::row(DofModel::Coupled), 0.01), 0.55, 0.8, 4,
                                  "a=0 coupled 1% alternating");
  EXPECT_NEAR(c1 / t1, 1.0, 0.03);
}

// Fig. 11: coupled, a = -0.5: mistuning and damping both raise the flutter speed; at
// omega_h/omega0 = 1 the tuned undamped row is already unstable at low speed ("very weak
// instabilities ... eliminated by the addition of a small amount of structural damping"),
// while 1 % mistuning or zeta = 0.002 each give a flutter speed.
TEST(Rotor12Flutter, Fig11MistuningAndDampingRaiseCoupledFlutterSpeed) {
  const BladeRow tuned = r12::row(DofModel::Coupled, -0.5, 0.357, 0.0);
  const double v0 = flutter_speed(tuned, 0.8, 1.5, 6, "fig11 a=-0.5 omega_h=0.357 tuned");
  const double vm = flutter_speed(alternating(tuned, 0.01), 0.55, 0.85, 4,
                                  "fig11 a=-0.5 omega_h=0.357 1% alternating");
  const double vd = flutter_speed(r12::row(DofModel::Coupled, -0.5, 0.357, 0.002), 0.5, 0.8, 5,
                                  "fig11 a=-0.5 omega_h=0.357 zeta=0.002");
  EXPECT_GT(vm, 1.2 * v0);
  EXPECT_GT(vd, 1.2 * v0);

  FlutterOptions o;
  o.locus.k_min = 0.5;
  o.locus.k_max = 3.0;
  o.locus.k_points = 8;
  o.refine_all = false;
  const FlutterSummary weak =
      find_flutter(r12::row(DofModel::Coupled, -0.5, 1.0, 0.0), r12::aero(), o);
  EXPECT_EQ(weak.status, FlutterStatus::UnstableAtKMax) << weak.FullReport();
  const double damped = flutter_speed(r12::row(DofModel::Coupled, -0.5, 1.0, 0.002), 0.5, 0.9, 5,
                                      "fig11 a=-0.5 omega_h=1 zeta=0.002");
  EXPECT_GT(damped, 2.0);
}

}  // namespace
}  // namespace bladerow
