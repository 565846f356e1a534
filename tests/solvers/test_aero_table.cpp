// Axis transfer of the coefficients (aero_table.hpp) against the isolated-airfoil closed form,
// which carries the elastic axis explicitly.
#include <gtest/gtest.h>

#include "bladerow/solvers/aero_table.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

TEST(AeroTable, AxisShiftReproducesTheodorsenAtAnyAxis) {
  for (double k : {0.1, 0.642, 1.2, 3.0}) {
    const AeroCoefficients mid = test::isolated_airfoil(k, 0.0);
    for (double a : {-0.5, -0.2, 0.3, 0.5}) {
      const AeroCoefficients ref = test::isolated_airfoil(k, a);
      const AeroCoefficients moved = shift_elastic_axis(mid, 0.0, a);
      EXPECT_LE((moved.motion - ref.motion).norm(), 1e-13 * ref.motion.norm()) << k << " " << a;
      EXPECT_LE((moved.wake - ref.wake).norm(), 1e-13 * ref.wake.norm()) << k << " " << a;
      // From one off-centre axis to another, and back.
      const AeroCoefficients there = shift_elastic_axis(test::isolated_airfoil(k, -0.4), -0.4, a);
      EXPECT_LE((there.motion - ref.motion).norm(), 1e-13 * ref.motion.norm());
      const AeroCoefficients back = shift_elastic_axis(moved, a, 0.0);
      EXPECT_LE((back.motion - mid.motion).norm(), 1e-13 * mid.motion.norm());
    }
  }
}

TEST(AeroTable, TransformsAreTransposesAndGroups) {
  EXPECT_EQ(load_axis_transform(0.3), motion_axis_transform(0.3).transpose());
  EXPECT_LE((motion_axis_transform(0.2) * motion_axis_transform(-0.2) - Eigen::Matrix2d::Identity())
                .norm(),
            1e-16);
}

TEST(AeroTable, Validation) {
  AeroTable t = test::random_table(4, 1);
  EXPECT_NO_THROW(t.validate());
  t.per_r[2].motion(1, 0) = test::cd(NAN, 0.0);
  try {
    t.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("r = 2: l_ah"), std::string::npos) << e.what();
  }
  t = test::random_table(4, 1);
  t.per_r[3].wake(1) = test::cd(0.0, INFINITY);
  EXPECT_THROW(t.validate(), std::invalid_argument);
  EXPECT_THROW(AeroTable{}.validate(), std::invalid_argument);
  t = test::random_table(4, 1);
  t.elastic_axis = NAN;
  EXPECT_THROW(t.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
