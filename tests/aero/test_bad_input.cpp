// Bad input throws std::invalid_argument naming the parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "bladerow/aero/whitehead.hpp"

namespace bladerow {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

void expect_invalid(const std::function<void()>& f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one naming " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(AeroBadInput, Geometry) {
  expect_invalid([] { cascade_coefficients({0.0, 0.0}, 1.0, 0.0, 0.0); }, "gap_chord");
  expect_invalid([] { cascade_coefficients({-1.0, 0.0}, 1.0, 0.0, 0.0); }, "gap_chord");
  expect_invalid([] { cascade_coefficients({kNaN, 0.0}, 1.0, 0.0, 0.0); }, "gap_chord");
  expect_invalid([] { cascade_coefficients({kInf, 0.0}, 1.0, 0.0, 0.0); }, "gap_chord");
  expect_invalid([] { cascade_coefficients({1.0, M_PI / 2}, 1.0, 0.0, 0.0); }, "stagger");
  expect_invalid([] { cascade_coefficients({1.0, -1.6}, 1.0, 0.0, 0.0); }, "stagger");
  expect_invalid([] { cascade_coefficients({1.0, kNaN}, 1.0, 0.0, 0.0); }, "stagger");
  expect_invalid([] { steady_lift_slope({-2.0, 0.0}); }, "gap_chord");
}

TEST(AeroBadInput, FlowAndMotion) {
  const CascadeGeometry g{1.0, 0.3};
  expect_invalid([&] { cascade_coefficients(g, 0.0, 0.0, 0.0); }, "k (reduced frequency)");
  expect_invalid([&] { cascade_coefficients(g, -0.5, 0.0, 0.0); }, "k (reduced frequency)");
  expect_invalid([&] { cascade_coefficients(g, kNaN, 0.0, 0.0); }, "k (reduced frequency)");
  expect_invalid([&] { cascade_coefficients(g, kInf, 0.0, 0.0); }, "k (reduced frequency)");
  expect_invalid([&] { cascade_coefficients(g, 1.0, kNaN, 0.0); }, "beta");
  expect_invalid([&] { cascade_coefficients(g, 1.0, 0.0, kInf); }, "elastic_axis");
  expect_invalid([&] { cascade_coefficients(g, 1.0, 0.0, 0.0, AeroOptions{-3}); }, "terms");
  expect_invalid([&] { cascade_coefficients(g, 1.0, 0.0, 0.0, AeroOptions{2}); }, "terms");
  expect_invalid([&] { cascade_coefficients_all(g, 1.0, 0, 0.0); }, "blades");
}

}  // namespace
}  // namespace bladerow
