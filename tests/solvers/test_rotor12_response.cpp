// NASA Rotor 12 (Kaza & Kielb 1981, table 1) with the library's Whitehead cascade aerodynamics,
// forced response: the paper's figure 13, Whitehead's bound on the amplification, and the
// generator of the example tables (figures 4, 5, 7-9 are test_rotor12_paper.cpp's; the same
// reporting, docs/blade_row.md).
//
// Disabled tests (run with --gtest_also_run_disabled_tests): the search for the largest
// forced-response amplification of the randomly mistuned Rotor 12 (against Whitehead's bound),
// and the generator of the CSV tables under examples/rotor12/ (set BLADEROW_WRITE_EXAMPLES to
// the output folder).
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

// ---- Fig. 13 ------------------------------------------------------------------------------

struct Fig13Case {
  int engine_order;
  double zeta;
  double paper_change_percent;  ///< largest blade's peak torsion vs the tuned peak
};

class Rotor12Fig13 : public ::testing::TestWithParam<Fig13Case> {};

TEST_P(Rotor12Fig13, PeakTorsionalResponseChange) {
  const Fig13Case c = GetParam();
  const ExampleCase in = example("fig13");
  const AeroTable& table = table_of(in);
  const BladeRow tuned = in.tuned_row(c.zeta);
  const BladeRow mistuned = alternating(tuned, in.number("mistuning.level"));
  const std::vector<double> range = fig13_range(in);
  const WakeExcitation wake{c.engine_order, 1.0};
  PeakSearchOptions options;
  options.grid_points = 401;  // spacing 6e-5 in omega/omega0; the undamped peaks are ~3e-4 wide
  options.refined_candidates = 3;
  options.tolerance = 1e-10;

  const ResponsePeak tuned_peak =
      find_response_peak([&](double w) { return response_tuned(tuned, table, wake, w).blades; },
                         range[0], range[1], options);
  // Grid and refinement by modal superposition (exact at fixed k), the peak value by the dense
  // E-matrix LU (eq. 14-15).
  const ModalResponse modal(mistuned, table, c.engine_order);
  const ResponsePeak modal_peak = find_response_peak(modal, range[0], range[1], options);
  const AeroelasticSystem sys = assemble_system(mistuned, table, Formulation::EMatrix);
  const ForcedResponse at_peak = solve_response(sys, wake, modal_peak.omega_ratio);
  Eigen::Index peak_blade = 0;
  const double peak = at_peak.blades.col(1).cwiseAbs().maxCoeff(&peak_blade);
  EXPECT_NEAR(modal_peak.amplitude, peak, 1e-8 * peak);
  const double change = 100.0 * (peak / tuned_peak.amplitude - 1.0);

  // One grid sweep: number of resonance peaks, largest bending amplitude.
  std::vector<double> tuned_curve, curve;
  double bending = 0.0;
  for (int i = 0; i < options.grid_points; ++i) {
    const double w = range[0] + (range[1] - range[0]) * i / (options.grid_points - 1.0);
    const Eigen::MatrixXcd x = modal(w);
    curve.push_back(x.col(1).cwiseAbs().maxCoeff());
    tuned_curve.push_back(std::abs(response_tuned(tuned, table, wake, w).blades(0, 1)));
    bending = std::max(bending, x.col(0).cwiseAbs().maxCoeff());
  }
  const auto count_peaks = [](const std::vector<double>& f) {
    const double top = *std::max_element(f.begin(), f.end());
    int peaks = 0;
    for (std::size_t i = 1; i + 1 < f.size(); ++i) {
      peaks += f[i] > f[i - 1] && f[i] >= f[i + 1] && f[i] > 0.2 * top;
    }
    return peaks;
  };
  // The paper's undefined "decrease in tuned resonance response": the mistuned row's largest
  // blade at the tuned resonance frequency, reported only.
  const ForcedResponse at_tuned = solve_response(sys, wake, tuned_peak.omega_ratio);
  const std::string key =
      "fig13_R" + std::to_string(c.engine_order) + (c.zeta > 0 ? "_damped_" : "_undamped_");
  report(key + "tuned_peak_alpha", tuned_peak.amplitude);
  report(key + "tuned_peak_omega", tuned_peak.omega_ratio);
  report(key + "mistuned_peak_alpha", peak);
  report(key + "mistuned_peak_omega", modal_peak.omega_ratio);
  report(key + "mistuned_peak_blade", static_cast<double>(peak_blade));
  report(key + "change_percent", change);
  report(key + "at_tuned_resonance_largest_blade_change_percent",
         100.0 * (at_tuned.blades.col(1).cwiseAbs().maxCoeff() / tuned_peak.amplitude - 1.0));
  report(key + "at_tuned_resonance_smallest_blade_change_percent",
         100.0 * (at_tuned.blades.col(1).cwiseAbs().minCoeff() / tuned_peak.amplitude - 1.0));
  report(key + "max_bending_over_tuned_torsion_peak", bending / tuned_peak.amplitude);
  EXPECT_NEAR(change, c.paper_change_percent, 5.0);
  EXPECT_EQ(count_peaks(tuned_curve), 1);
  EXPECT_EQ(count_peaks(curve), 2);  // the tuned single peak becomes two
  EXPECT_LT(bending, 0.05 * tuned_peak.amplitude);
}

INSTANTIATE_TEST_SUITE_P(Paper, Rotor12Fig13,
                         ::testing::Values(Fig13Case{11, 0.0, -85.0}, Fig13Case{11, 0.002, -25.0},
                                           Fig13Case{39, 0.0, 110.0}, Fig13Case{39, 0.002, 40.0}),
                         [](const auto& info) {
                           return "R" + std::to_string(info.param.engine_order) +
                                  (info.param.zeta > 0 ? "_damped" : "_undamped");
                         });

TEST(Rotor12Fig13, AerodynamicDampingLowAtR11HighAtR39) {
  // Torsional aerodynamic damping of the tuned row at k = 1.2: -Im l_aa,r.
  const ExampleCase in = example("fig13");
  const AeroTable& table = table_of(in);
  std::vector<double> damping;
  for (const auto& c : table.per_r) damping.push_back(-c.l_aa().imag());
  const auto [lo, hi] = std::minmax_element(damping.begin(), damping.end());
  report("fig13_aero_damping_r11", damping[11]);
  report("fig13_aero_damping_r39", damping[39]);
  report("fig13_aero_damping_min_r", static_cast<double>(lo - damping.begin()));
  report("fig13_aero_damping_max_r", static_cast<double>(hi - damping.begin()));
  EXPECT_LE(std::abs(static_cast<int>(lo - damping.begin()) - 11), 1);
  EXPECT_GT(damping[39], 0.9 * *hi);
  EXPECT_LT(damping[11], 0.1 * damping[39]);
}

// ---- Whitehead's bound on the real model (unequal damping, two DOFs) ------------------------

double rotor12_amplification(const ExampleCase& in, const BladeRow& tuned,
                             const std::vector<double>& deviations, int engine_order,
                             double* where = nullptr) {
  const AeroTable& table = table_of(in);
  const WakeExcitation wake{engine_order, 1.0};
  PeakSearchOptions options;
  options.grid_points = 1201;
  options.tolerance = 1e-10;
  const ResponsePeak tuned_peak = find_response_peak(
      [&](double w) { return response_tuned(tuned, table, wake, w).blades; }, 0.95, 1.05, options);
  const BladeRow row = apply_deviations(tuned, BladeField::OmegaAlpha, deviations);
  const ModalResponse modal(row, table, engine_order);
  const ResponsePeak peak = find_response_peak(modal, 0.95, 1.05, options);
  if (where) *where = peak.omega_ratio;
  return peak.amplitude / tuned_peak.amplitude;
}

TEST(Rotor12Whitehead, ModalSuperpositionEqualsDirectSolve) {
  const ExampleCase in = example("fig13");
  const BladeRow row = apply_deviations(in.tuned_row(0.0), BladeField::OmegaAlpha,
                                        random_normal_deviations(kN, 0.0025, 4042));
  const ModalResponse modal(row, table_of(in), 42);

  const AeroelasticSystem sys = assemble_system(row, table_of(in), Formulation::Physical);
  for (double w : {0.99, 0.9952, 1.003}) {
    const Eigen::MatrixXcd direct = solve_response(sys, {42, 1.0}, w).blades;
    EXPECT_LE((modal(w) - direct).norm(), 1e-9 * direct.norm());
  }
}

TEST(Rotor12Whitehead, RandomMistuningAmplificationAgainstTheBound) {
  // One case from the search below (R = 42: high aerodynamic damping), undamped.
  const ExampleCase in = example("fig13");
  const double bound = 0.5 * (1.0 + std::sqrt(56.0));
  double where = 0.0;
  const double amp = rotor12_amplification(in, in.tuned_row(0.0),
                                           random_normal_deviations(kN, 0.0025, 4042), 42, &where);
  report("whitehead_rotor12_R42_sigma0.25pct_amplification", amp);
  report("whitehead_bound", bound);
  EXPECT_GT(amp, 1.5);
  // Confirm the peak with the dense solver.
  const BladeRow row = apply_deviations(in.tuned_row(0.0), BladeField::OmegaAlpha,
                                        random_normal_deviations(kN, 0.0025, 4042));
  const ForcedResponse direct = response_physical(row, table_of(in), {42, 1.0}, where);
  const ResponsePeak tuned_peak = find_response_peak(
      [&](double w) {
        return response_tuned(in.tuned_row(0.0), table_of(in), {42, 1.0}, w).blades;
      },
      0.95, 1.05);
  EXPECT_NEAR(direct.blades.col(1).cwiseAbs().maxCoeff() / tuned_peak.amplitude, amp, 1e-6 * amp);
}

TEST(Rotor12Whitehead, DISABLED_SearchLargestAmplification) {
  const ExampleCase in = example("fig13");
  const double bound = 0.5 * (1.0 + std::sqrt(56.0));
  for (double zeta : fig13_dampings(in)) {
    const BladeRow tuned = in.tuned_row(zeta);
    for (int r : {0, 11, 20, 30, 39, 42, 50}) {
      double worst = 0.0;
      std::vector<double> best;
      for (double sigma : {0.001, 0.0025, 0.005, 0.01, 0.02}) {
        for (int seed = 1; seed <= 10; ++seed) {
          const auto d = random_normal_deviations(kN, sigma, 1000 * seed + r);
          const double amp = rotor12_amplification(in, tuned, d, r);
          if (amp > worst) {
            worst = amp;
            best = d;
          }
        }
      }
      // Hill climbing from the worst random pattern.
      Xoshiro256StarStar gen(7 * r + 1);
      double step = 0.001;
      for (int i = 0; i < 150; ++i) {
        std::vector<double> trial = best;
        const auto z = standard_normal_sequence(gen.next(), kN);
        for (int s = 0; s < kN; ++s) trial[s] += step * z[s];
        const double amp = rotor12_amplification(in, tuned, trial, r);
        if (amp > worst) {
          worst = amp;
          best = trial;
        } else {
          step *= 0.99;
        }
      }
      std::cout << "[ Rotor12 ] zeta = " << zeta << ", R = " << r
                << ": largest amplification found " << worst << " (bound " << bound << ")\n";
    }
  }
}

// ---- Generator of the example tables ----------------------------------------------------------

TEST(Rotor12Examples, DISABLED_WriteExampleTables) {
  const char* dir = std::getenv("BLADEROW_WRITE_EXAMPLES");
  if (!dir) GTEST_SKIP() << "set BLADEROW_WRITE_EXAMPLES to the output folder";
  const std::string out(dir);
  // The table `name` with its first lines: the command, then `header` (source and columns).
  const auto open = [&](const std::string& name, const char* header) {
    std::ofstream f(out + "/" + name);
    f.precision(8);
    f << "# generated by: BLADEROW_WRITE_EXAMPLES=examples/rotor12 test_rotor12_paper "
         "--gtest_also_run_disabled_tests --gtest_filter='*WriteExampleTables'\n"
      << header;
    return f;
  };
  {
    const ExampleCase in = example("fig04");
    std::ofstream f = open("fig04_eigenvalues.csv",
                           "# from fig04.toml: every eigenvalue, least stable first, per level\n"
                           "level,mode,gamma_re,gamma_im,mu_bar,nu_bar,dominant_r,beta_deg\n");
    for (double level : in.per_variant("mistuning.level")) {
      const EigenResult e = eigen_e_matrix(alternating(in.tuned_row(), level), table_of(in));
      for (std::size_t i = 0; i < e.modes.size(); ++i) {
        const Eigenmode& m = e.modes[i];
        f << level << "," << i << "," << m.gamma.real() << "," << m.gamma.imag() << ","
          << m.frequency.mu_bar << "," << m.frequency.nu_bar << "," << m.dominant_r << ","
          << beta_deg(m.dominant_r) << "\n";
      }
    }
  }
  {
    const ExampleCase in = example("fig05");
    std::ofstream modes = open("fig05_least_stable_mode.csv",
                               "# from fig05.toml (normalised: max |alpha| = 1, real)\n"
                               "level,blade,alpha_re,alpha_im,alpha_abs\n");
    std::ofstream ibpa = open("fig05_least_stable_ibpa.csv",
                              "# from fig05.toml: |Y_r| of the least stable mode\n"
                              "level,r,beta_deg,magnitude\n");
    for (double level : fig5_levels(in)) {
      const Eigenmode m =
          eigen_e_matrix(alternating(in.tuned_row(), level), table_of(in)).least_stable();
      for (int s = 0; s < kN; ++s) {
        modes << level << "," << s << "," << m.blades(s, 1).real() << "," << m.blades(s, 1).imag()
              << "," << std::abs(m.blades(s, 1)) << "\n";
      }
      for (int r = 0; r < kN; ++r) {
        ibpa << level << "," << r << "," << beta_deg(r) << "," << m.wave_content(r) << "\n";
      }
    }
  }
  {
    const ExampleCase in = example("fig08");
    std::ofstream freq =
        open("fig07_blade_frequencies.csv",
             "# from fig08.toml (seeds 1 .. 20): omega_alpha,s / omega0 (omega0 = mean)\n"
             "seed,blade,omega_alpha_ratio\n");
    std::ofstream least =
        open("fig07_least_stable.csv",
             "# from fig08.toml (seeds 1 .. 20): least stable mode per seed (figs. 8, 9)\n"
             "seed,mu_bar,nu_bar,dominant_r,beta_deg,participating_blades\n");
    for (double seed : fig7_seeds()) {
      const BladeRow row = apply_deviations(
          in.tuned_row(), BladeField::OmegaAlpha,
          random_normal_deviations(kN, fig7_sigma(in), static_cast<std::uint64_t>(seed)));
      const double omega0 = reference_frequency(row);
      for (int s = 0; s < kN; ++s) {
        freq << seed << "," << s << "," << row.blades[s].omega_alpha / omega0 << "\n";
      }
      const Eigenmode m = eigen_e_matrix(row, table_of(in)).least_stable();
      least << seed << "," << m.frequency.mu_bar << "," << m.frequency.nu_bar << "," << m.dominant_r
            << "," << beta_deg(m.dominant_r) << "," << 1.0 / inverse_participation_ratio(m.blades)
            << "\n";
    }
  }
  {
    const ExampleCase in = example("fig13");
    std::ofstream f = open("fig13_response.csv",
                           "# from fig13.toml: |alpha| per unit w/V; blade 0 even, blade 1 odd\n"
                           "R,zeta,omega_ratio,tuned_alpha,even_alpha,odd_alpha,max_h\n");
    const std::vector<double> range = fig13_range(in);
    for (double zeta : fig13_dampings(in)) {
      const BladeRow tuned = in.tuned_row(zeta);
      const AeroelasticSystem sys = assemble_system(
          alternating(tuned, in.number("mistuning.level")), table_of(in), Formulation::EMatrix);
      for (double r : in.numbers("response.engine_orders")) {
        const WakeExcitation wake{static_cast<int>(r), 1.0};
        for (int i = 0; i <= 400; ++i) {
          const double w = range[0] + (range[1] - range[0]) * i / 400.0;
          const ForcedResponse m = solve_response(sys, wake, w);
          f << r << "," << zeta << "," << w << ","
            << std::abs(response_tuned(tuned, table_of(in), wake, w).blades(0, 1)) << ","
            << std::abs(m.blades(0, 1)) << "," << std::abs(m.blades(1, 1)) << ","
            << m.blades.col(0).cwiseAbs().maxCoeff() << "\n";
        }
      }
    }
  }
}

}  // namespace
}  // namespace bladerow
