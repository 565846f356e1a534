// Swap evaluations of the response objective (arrangement/response_swap.hpp, Woodbury) against
// fresh dense solves of the swapped rows, and the dense peaks against the library's own forced
// response (solvers/forced_response.hpp, physical formulation).
#include <gtest/gtest.h>

#include <algorithm>

#include "arrangement_rows.hpp"
#include "bladerow/arrangement/response_swap.hpp"
#include "bladerow/solvers/forced_response.hpp"

namespace bladerow {
namespace {

using arrangement_test::kFlutterK;
using arrangement_test::swapped;

std::vector<double> band(double lo, double hi, int points) {
  FrequencyBand b;
  b.omega_min = lo;
  b.omega_max = hi;
  b.points = points;
  return b.ratios();
}

void expect_relative(const std::vector<double>& got, const std::vector<double>& want, double tol,
                     const std::string& what) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t e = 0; e < got.size(); ++e) {
    EXPECT_NEAR(got[e], want[e], tol * want[e]) << what << ", engine order #" << e;
  }
}

struct Case {
  BladeRow row;
  Problem problem;
  AeroTable table;
  PhysicalAero aero;
  Case(BladeRow r, double k)
      : row(r),
        problem(r, AeroSource::whitehead(test::rotor12::geometry())),
        table(problem.aero.table(r.size(), 0.0, k)),
        aero(physical_aero(r, table, k)) {}
};

TEST(ResponseSwap, DensePeaksEqualTheLibrarysForcedResponse) {
  Case c(arrangement_test::measured_row(10, DofModel::Coupled, 0.02, 0.01, 21, 0.002), kFlutterK);
  const std::vector<double> ratios = band(0.95, 1.05, 7);
  const std::vector<double> peaks = dense_response_peaks(c.row, c.aero, {2, 7}, ratios);
  std::vector<double> want(2, 0.0);
  for (int i = 0; i < 2; ++i) {
    for (double w : ratios) {
      const ForcedResponse f =
          response_physical(c.row, c.table, WakeExcitation{i == 0 ? 2 : 7, 1.0}, w);
      want[static_cast<std::size_t>(i)] =
          std::max(want[static_cast<std::size_t>(i)], f.blades.col(1).cwiseAbs().maxCoeff());
    }
  }
  expect_relative(peaks, want, 1e-10, "dense vs response_physical");
}

void check_response_swaps(const BladeRow& row, const std::vector<int>& orders, int swaps) {
  Case c(row, kFlutterK);
  const std::vector<double> ratios = band(0.96, 1.04, 17);
  ResponseSwapState state(c.row, c.aero, orders, ratios);
  expect_relative(state.peaks(), dense_response_peaks(c.row, c.aero, orders, ratios), 1e-10,
                  "state");
  const int n = row.size();
  BladeRow current = row;
  for (int i = 0; i < swaps; ++i) {
    const int a = (7 * i + 1) % n;
    const int b = (3 * i + 5 + (i % 3)) % n == a ? (a + 1) % n : (3 * i + 5 + (i % 3)) % n;
    const std::vector<double> want =
        dense_response_peaks(swapped(current, a, b), c.aero, orders, ratios);
    expect_relative(state.evaluate_swap(a, b), want, 1e-8, "swap " + std::to_string(i));
    if (i % 2 == 1) {  // move the state: the Woodbury update of every Z^{-1}
      state.apply_swap(a, b);
      current = swapped(current, a, b);
      expect_relative(state.peaks(), want, 1e-8, "applied swap " + std::to_string(i));
    }
  }
}

TEST(ResponseSwap, CoupledSwapsEqualDenseResolve) {
  check_response_swaps(arrangement_test::measured_row(24, DofModel::Coupled, 0.01, 0.01, 22, 0.002),
                       {3, 11}, 10);
}

TEST(ResponseSwap, TorsionOnlySwapsEqualDenseResolve) {
  check_response_swaps(
      arrangement_test::measured_row(31, DofModel::TorsionOnly, 0.01, 0.0, 23, 0.001), {5}, 10);
}

TEST(ResponseSwap, RejectsBadInput) {
  Case c(arrangement_test::measured_row(6, DofModel::Coupled, 0.01, 0.0, 24, 0.002), kFlutterK);
  EXPECT_THROW(ResponseSwapState(c.row, c.aero, {6}, {1.0}), std::invalid_argument);
  EXPECT_THROW(ResponseSwapState(c.row, c.aero, {1}, {}), std::invalid_argument);
  EXPECT_THROW(ResponseSwapState(c.row, c.aero, {1}, {-1.0}), std::invalid_argument);
  const ResponseSwapState s(c.row, c.aero, {1}, {1.0});
  EXPECT_THROW(s.evaluate_swap(0, 6), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
