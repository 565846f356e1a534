// NASA Rotor 12 (Kaza & Kielb 1981, table 1) with the library's Whitehead cascade aerodynamics:
// the paper's figures 4, 5, 7-9 and 13 as checks on what the physics gives, with the acceptance
// ranges of the blade-row issue. Inputs are read from the shipped cases examples/rotor12/fig*.toml.
// Every measured number is printed ("[ Rotor12 ] ...") and recorded as a test property; docs/
// blade_row.md lists them beside the paper's.
//
// This file: figures 4, 5 and 7-9 (flutter); test_rotor12_response.cpp: figure 13 (forced
// response), Whitehead's bound and the example tables.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/e_matrix_system.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/response_peak.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "bladerow/structure/random_normal.hpp"
#include "modal_response.hpp"
#include "rotor12_paper.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

using namespace rotor12_paper;
using test::ModalResponse;

// ---- Fig. 4 -------------------------------------------------------------------------------

TEST(Rotor12Fig4, TunedRowIsUnstable) {
  const ExampleCase in = example("fig04");
  const EigenResult tuned = eigen_tuned(in.tuned_row(), table_of(in));
  report("fig4_tuned_max_mu_bar", tuned.least_stable().frequency.mu_bar);
  report("fig4_tuned_least_stable_r", tuned.least_stable().dominant_r);
  EXPECT_TRUE(tuned.flutter());
  int unstable = 0;
  for (const auto& m : tuned.modes) unstable += m.frequency.mu_bar > 0.0;
  report("fig4_tuned_unstable_modes", unstable);
}

TEST(Rotor12Fig4, AboutOnePercentAlternatingMistuningStabilises) {
  const ExampleCase in = example("fig04");
  const BladeRow row = in.tuned_row();
  const AeroTable& table = table_of(in);
  double lo = 0.0, hi = 0.03;  // bisection on the sign of the largest mu_bar
  ASSERT_GT(max_mu(row, table), 0.0);
  ASSERT_LT(max_mu(alternating(row, hi), table), 0.0);
  while (hi - lo > 1e-5) {
    const double mid = 0.5 * (lo + hi);
    (max_mu(alternating(row, mid), table) > 0.0 ? lo : hi) = mid;
  }
  report("fig4_critical_alternating_level_percent", 100.0 * hi);
  EXPECT_GE(hi, 0.008);
  EXPECT_LE(hi, 0.013);
}

TEST(Rotor12Fig4, RootLocusNarrowsAsMistuningGrows) {
  const ExampleCase in = example("fig04");
  double previous = INFINITY;
  for (double level : in.per_variant("mistuning.level")) {
    const EigenResult e = eigen_e_matrix(alternating(in.tuned_row(), level), table_of(in));
    const double width = e.modes.front().frequency.mu_bar - e.modes.back().frequency.mu_bar;
    report("fig4_mu_bar_width_at_" + std::to_string(100 * level) + "_percent", width);
    report("fig4_max_mu_bar_at_" + std::to_string(100 * level) + "_percent",
           e.least_stable().frequency.mu_bar);
    EXPECT_LT(width, previous) << level;
    previous = width;
  }
}

TEST(Rotor12Fig4, SplitsIntoHighAndLowFrequencyGroupsAtOneAndAHalfPercent) {
  const ExampleCase in = example("fig04");
  const EigenResult e = eigen_e_matrix(alternating(in.tuned_row(), 0.015), table_of(in));
  std::vector<std::pair<double, int>> by_nu;
  for (const auto& m : e.modes) by_nu.emplace_back(m.frequency.nu_bar, m.dominant_r);
  std::sort(by_nu.begin(), by_nu.end());
  // The largest gap in nu_bar separates the groups.
  std::size_t split = 0;
  double gap = 0.0, spacing = 0.0;
  for (std::size_t i = 1; i < by_nu.size(); ++i) {
    const double d = by_nu[i].first - by_nu[i - 1].first;
    spacing += d / (by_nu.size() - 1);
    if (d > gap) {
      gap = d;
      split = i;
    }
  }
  report("fig4_split_gap_nu_bar", gap);
  report("fig4_split_gap_over_mean_spacing", gap / spacing);
  EXPECT_GT(gap, 10.0 * spacing);
  double low_min = 360, low_max = 0;
  for (std::size_t i = 0; i < by_nu.size(); ++i) {
    const double beta = beta_deg(by_nu[i].second);
    if (i < split) {  // low-frequency group: 96.4 .. 270 deg in the paper
      low_min = std::min(low_min, beta);
      low_max = std::max(low_max, beta);
      EXPECT_TRUE(beta > 95.0 && beta < 271.0) << "low group, beta " << beta;
    } else {  // high-frequency group: 0 .. 90 and 276.4 .. 360 deg
      EXPECT_TRUE(beta < 91.0 || beta > 275.0) << "high group, beta " << beta;
    }
  }
  report("fig4_low_group_beta_min_deg", low_min);
  report("fig4_low_group_beta_max_deg", low_max);
  report("fig4_low_group_modes", static_cast<double>(split));
}

// ---- Fig. 5 -------------------------------------------------------------------------------

TEST(Rotor12Fig5, LeastStableModePairsRWithRPlus28) {
  const ExampleCase in = example("fig05");
  for (double level : fig5_levels(in)) {
    const EigenResult e = eigen_e_matrix(alternating(in.tuned_row(), level), table_of(in));
    const Eigenmode& m = e.least_stable();
    const double peak = m.wave_content.maxCoeff();
    std::vector<int> nonzero;
    for (int r = 0; r < kN; ++r) {
      if (m.wave_content(r) > 1e-10 * peak) nonzero.push_back(r);
    }
    ASSERT_EQ(nonzero.size(), 2u) << level;
    EXPECT_EQ(nonzero[1] - nonzero[0], kN / 2);
    const int r = m.dominant_r;
    const int partner = (r + kN / 2) % kN;
    EXPECT_GE(r, 7) << level;
    EXPECT_LE(r, 9) << level;
    const double even = std::abs(m.blades(0, 1)), odd = std::abs(m.blades(1, 1));
    for (int s = 2; s < kN; ++s) EXPECT_NEAR(std::abs(m.blades(s, 1)), s % 2 ? odd : even, 1e-10);
    const std::string at = "fig5_at_" + std::to_string(100 * level) + "_percent_";
    report(at + "dominant_r", r);
    report(at + "partner_r", partner);
    report(at + "partner_over_dominant", m.wave_content(partner) / m.wave_content(r));
    report(at + "odd_over_even", odd / even);
    EXPECT_GE(odd / even, 0.45) << level;
    EXPECT_LE(odd / even, 0.75) << level;
  }
}

// ---- Figs. 7-9 ----------------------------------------------------------------------------

TEST(Rotor12Fig7to9, RandomMistuningStabilisesLessThanAlternatingAndLocalises) {
  const ExampleCase in = example("fig08");
  const BladeRow row = in.tuned_row();
  const AeroTable& table = table_of(in);
  const double tuned = eigen_tuned(row, table).least_stable().frequency.mu_bar;
  const double alternating_1 = max_mu(alternating(row, 0.01), table);
  std::vector<double> mu, npr;
  for (double seed : fig7_seeds()) {
    const BladeRow mistuned = apply_deviations(
        row, BladeField::OmegaAlpha,
        random_normal_deviations(kN, fig7_sigma(in), static_cast<std::uint64_t>(seed)));
    const Eigenmode m = eigen_e_matrix(mistuned, table).least_stable();
    mu.push_back(m.frequency.mu_bar);
    npr.push_back(1.0 / inverse_participation_ratio(m.blades));  // blades effectively moving
    EXPECT_LT(m.frequency.mu_bar, tuned) << "seed " << seed;
    if (seed == 1) {
      report("fig9_seed1_dominant_r", m.dominant_r);
      report("fig9_seed1_participating_blades", npr.back());
    }
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
  };
  report("fig8_tuned_max_mu_bar", tuned);
  report("fig8_alternating_1_percent_max_mu_bar", alternating_1);
  report("fig8_random_median_max_mu_bar", median(mu));
  report("fig8_random_min_max_mu_bar", *std::min_element(mu.begin(), mu.end()));
  report("fig8_random_max_max_mu_bar", *std::max_element(mu.begin(), mu.end()));
  report("fig9_median_participating_blades", median(npr));
  report("fig9_min_participating_blades", *std::min_element(npr.begin(), npr.end()));
  report("fig9_max_participating_blades", *std::max_element(npr.begin(), npr.end()));
  EXPECT_GT(median(mu), alternating_1);
  // Localised: the least stable mode moves far fewer blades than the tuned travelling wave
  // (1/IPR = N = 56); the paper's fig. 9 has ~10 blades (42 .. 51) with large amplitudes.
  EXPECT_LT(median(npr), kN / 2.0);
}

}  // namespace
}  // namespace bladerow
