// Whitehead's (1966) bound on mistuned forced response: one DOF per blade, real frequency
// mistuning and equal (aerodynamic + structural) modal damping for every r, then the largest
// blade amplitude in a single-engine-order response never exceeds (1 + sqrt(N))/2 times the
// tuned peak. (Proof in this setting: the row matrix is K + i d I with K Hermitian, so
// (K + i d I)^{-1} = (V - i I)/(2d) with V unitary; |x_s| <= (|f_s| + ||f||)/(2d).)
// Synthetic coupling tables; random search plus hill climbing for the worst case (responses by
// modal superposition, exact at fixed k, the worst case confirmed by the dense LU); the worst
// amplification found is printed and recorded. A second test shows that with unequal damping
// the bound fails, so the first one can.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bladerow/solvers/response_peak.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "modal_response.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

using test::cd;

struct Case {
  std::vector<double> stiffness;  ///< Re l_aa,r
  std::vector<double> damping;    ///< -Im l_aa,r
  std::vector<double> mistuning;  ///< relative deviations of omega_alpha
};

constexpr int kEngineOrder = 1;

AeroTable table_of(const Case& c) {
  const int n = static_cast<int>(c.stiffness.size());
  AeroTable t;
  t.elastic_axis = 0.0;
  for (int r = 0; r < n; ++r) {
    AeroCoefficients a;
    a.motion(1, 1) = cd(c.stiffness[r], -c.damping[r]);
    a.motion(0, 0) = 1.0;                              // unused in torsion-only rows
    a.wake = Eigen::Vector2cd(cd(0.0), cd(0.8, 0.6));  // |l_wa| = 1
    t.per_r.push_back(a);
  }
  return t;
}

BladeRow row_of(const Case& c) {
  BladeProperties b;
  b.mu = 4.0;  // mu r_alpha^2 = 1
  b.r_alpha = 0.5;
  b.omega_alpha = 1.0;
  b.omega_h = 0.5;
  const int n = static_cast<int>(c.stiffness.size());
  return apply_deviations(make_tuned_row(n, b, DofModel::TorsionOnly), BladeField::OmegaAlpha,
                          c.mistuning);
}

PeakSearchOptions search_options(int n) {
  PeakSearchOptions o;
  o.grid_points = n > 10 ? 1000 : 500;  // peaks ~0.04 wide on [0.6, 1.6]
  o.refined_candidates = 4;
  o.tolerance = 1e-9;
  return o;
}

/// Mistuned peak over tuned peak, both found by the same peak search. The search over many
/// cases uses modal superposition (exact at fixed k); `confirm` repeats the mistuned value with
/// the dense physical-coordinate LU at the peak found.
double amplification(const Case& c, bool confirm = false) {
  const AeroTable table = table_of(c);
  const BladeRow row = row_of(c);
  const test::ModalResponse modal(row, table, kEngineOrder);
  const ResponsePeak mistuned = find_response_peak(modal, 0.6, 1.6, search_options(row.size()));
  BladeRow tuned = row;
  for (auto& b : tuned.blades) b.omega_alpha = 1.0;
  PeakSearchOptions single_peak = search_options(row.size());
  single_peak.grid_points = 200;  // the tuned response has one peak, ~0.04 wide
  const ResponsePeak reference = find_response_peak(
      [&](double w) {
        return response_tuned(tuned, table, {kEngineOrder, 1.0}, w).blades;
      },
      0.6, 1.6, single_peak);
  if (confirm) {
    const AeroelasticSystem sys = assemble_system(row, table, Formulation::Physical);
    const double direct = solve_response(sys, {kEngineOrder, 1.0}, mistuned.omega_ratio)
                              .blades.col(1)
                              .cwiseAbs()
                              .maxCoeff();
    EXPECT_NEAR(direct, mistuned.amplitude, 1e-9 * direct);
  }
  return mistuned.amplitude / reference.amplitude;
}

Case random_case(int n, test::Uniform& u, double sigma, double damping) {
  Case c;
  for (int r = 0; r < n; ++r) {
    c.stiffness.push_back(u(-0.15, 0.15));
    c.damping.push_back(damping);
    c.mistuning.push_back(u(-sigma, sigma));
  }
  return c;
}

/// Random cases, then hill climbing from the worst; returns the worst amplification found and
/// expects every case within the bound.
double search_worst_case(int n, int random_cases, int climb_steps) {
  const double bound = 0.5 * (1.0 + std::sqrt(static_cast<double>(n)));
  test::Uniform u(4242 + n);
  double worst = 0.0;
  Case best;
  for (int i = 0; i < random_cases; ++i) {
    const double sigma = 0.02 + 0.1 * (i % 5) / 4.0;
    Case c = random_case(n, u, sigma, 0.04);
    const double amp = amplification(c);
    EXPECT_LE(amp, bound * (1.0 + 1e-9));
    if (amp > worst) {
      worst = amp;
      best = c;
    }
  }
  // Hill climbing from the worst random case: perturb the mistuning and the coupling.
  double step = 0.03;
  for (int i = 0; i < climb_steps; ++i) {
    Case trial = best;
    for (int s = 0; s < n; ++s) trial.mistuning[s] += u(-step, step);
    for (int r = 0; r < n; ++r) trial.stiffness[r] += u(-step, step);
    const double amp = amplification(trial);
    EXPECT_LE(amp, bound * (1.0 + 1e-9));
    if (amp > worst) {
      worst = amp;
      best = trial;
    } else {
      step *= 0.98;
    }
  }
  amplification(best, /*confirm=*/true);
  std::cout << "[ Whitehead ] N = " << n << ": worst amplification found " << worst << " in "
            << random_cases + climb_steps << " cases, bound (1 + sqrt(N))/2 = " << bound << " ("
            << 100.0 * worst / bound << " % of the bound)\n";
  ::testing::Test::RecordProperty("worst_amplification", test::sci(worst));
  ::testing::Test::RecordProperty("bound", test::sci(bound));
  return worst;
}

class WhiteheadBound : public ::testing::TestWithParam<int> {};

TEST_P(WhiteheadBound, NeverExceeded) {
  const int n = GetParam();
  const double worst = n > 10 ? search_worst_case(n, 6, 40) : search_worst_case(n, 30, 120);
  EXPECT_GT(worst, 1.0);  // mistuning does amplify: the search is not degenerate
  // Issue 14: the constructed worst case (random start, then hill climbing) approaches the
  // bound on the small rows (97.6-99.4 % of it with these seeds): the bound is sharp and the
  // amplification computed here is not an under-estimate.
  if (n <= 8) {
    EXPECT_GT(worst, 0.95 * 0.5 * (1.0 + std::sqrt(static_cast<double>(n))));
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, WhiteheadBound, ::testing::Values(4, 6, 8, 56));

// A longer search at N = 56 (run with --gtest_also_run_disabled_tests; docs/blade_row.md).
TEST(WhiteheadBound, DISABLED_LongSearchN56) {
  search_worst_case(56, 20, 1000);
}

TEST(WhiteheadBound, FailsWithUnequalDamping) {
  // Heavily damped forced wave, lightly damped others: mistuning leaks the response into the
  // lightly damped waves and the amplification exceeds (1 + sqrt(N))/2.
  const int n = 8;
  const double bound = 0.5 * (1.0 + std::sqrt(8.0));
  test::Uniform u(7);
  double worst = 0.0;
  for (int i = 0; i < 5; ++i) {
    Case c = random_case(n, u, 0.05, 0.002);
    c.damping[kEngineOrder] = 0.2;
    worst = std::max(worst, amplification(c));
  }
  std::cout << "[ Whitehead ] unequal damping, N = 8: amplification " << worst << " vs bound "
            << bound << "\n";
  EXPECT_GT(worst, bound);
}

}  // namespace
}  // namespace bladerow
