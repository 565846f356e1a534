#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bladerow/flutter/k_grid.hpp"

namespace bladerow {
namespace {

TEST(KGrid, LogarithmicEndsExactAndEqualRatios) {
  const auto k = make_k_grid(0.05, 3.0, 7);
  ASSERT_EQ(k.size(), 7u);
  EXPECT_EQ(k.front(), 0.05);
  EXPECT_EQ(k.back(), 3.0);
  const double ratio = std::pow(3.0 / 0.05, 1.0 / 6.0);
  for (std::size_t i = 1; i < k.size(); ++i) EXPECT_NEAR(k[i] / k[i - 1], ratio, 1e-14);
}

TEST(KGrid, LinearAndNested) {
  const auto k = make_k_grid(1.0, 2.0, 5, KSpacing::Linear);
  EXPECT_DOUBLE_EQ(k[1], 1.25);
  // A grid with 4 (n - 1) + 1 points contains the n-point grid exactly (tracking tests rely
  // on it to compare the same k values).
  const auto coarse = make_k_grid(0.3, 3.0, 9);
  const auto fine = make_k_grid(0.3, 3.0, 33);
  for (std::size_t i = 0; i < coarse.size(); ++i) EXPECT_EQ(coarse[i], fine[4 * i]);
}

// Breakpoints add b (1 - kBreakpointOffset) inside the range only, ascending, the plain grid
// kept; a breakpoint outside (k_min, k_max) or on an end, or whose point would lie below k_min,
// adds nothing; NaN is refused.
TEST(KGrid, BreakpointsAddAPointBesideEach) {
  const auto plain = make_k_grid(0.2, 2.0, 5);
  const auto k = make_k_grid(0.2, 2.0, 5, KSpacing::Logarithmic, {1.3, 0.1, 2.0, 0.2 + 1e-8, 0.7});
  const double d = kBreakpointOffset;
  std::vector<double> expected = plain;
  for (double b : {1.3, 0.7}) expected.push_back(b * (1 - d));
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(k.size(), expected.size());
  for (std::size_t i = 0; i < k.size(); ++i) EXPECT_EQ(k[i], expected[i]) << i;
  EXPECT_EQ(make_k_grid(0.2, 2.0, 5, KSpacing::Logarithmic, {}), plain);
  EXPECT_THROW(make_k_grid(0.2, 2.0, 5, KSpacing::Logarithmic, {NAN}), std::invalid_argument);
}

TEST(KGrid, Midpoint) {
  EXPECT_DOUBLE_EQ(k_midpoint(1.0, 4.0, KSpacing::Logarithmic), 2.0);
  EXPECT_DOUBLE_EQ(k_midpoint(1.0, 4.0, KSpacing::Linear), 2.5);
}

TEST(KGrid, Misuse) {
  EXPECT_THROW(make_k_grid(0.0, 1.0, 3), std::invalid_argument);
  EXPECT_THROW(make_k_grid(1.0, 1.0, 3), std::invalid_argument);
  EXPECT_THROW(make_k_grid(0.1, 1.0, 1), std::invalid_argument);
  EXPECT_THROW(make_k_grid(0.1, NAN, 3), std::invalid_argument);
  EXPECT_EQ(KSpacingFromString(ToString(KSpacing::Linear)), KSpacing::Linear);
  EXPECT_EQ(KSpacingFromString("log"), KSpacing::Logarithmic);
  EXPECT_THROW(KSpacingFromString("cubic"), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
