#include <gtest/gtest.h>

#include <string>

#include "bladerow/structure/blade_row.hpp"

namespace bladerow {
namespace {

TEST(BladeRow, RequiresTwoBlades) {
  BladeRow row;
  row.blades.resize(1);
  try {
    row.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("N must be >= 2 (got 1)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_tuned_row(1, BladeProperties{}, DofModel::Coupled), std::invalid_argument);
  EXPECT_THROW(make_tuned_row(0, BladeProperties{}, DofModel::Coupled), std::invalid_argument);
}

TEST(BladeRow, NamesTheBadBlade) {
  BladeRow row = make_tuned_row(5, BladeProperties{}, DofModel::Coupled);
  row.blades[3].r_alpha = -1.0;
  try {
    row.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("blade 3"), std::string::npos) << what;
    EXPECT_NE(what.find("r_alpha"), std::string::npos) << what;
  }
}

TEST(BladeRow, ReferenceFrequencyIsMeanTorsionalUnlessSet) {
  BladeRow row = make_tuned_row(4, BladeProperties{}, DofModel::TorsionOnly);
  const double w[] = {1.0, 2.0, 3.0, 6.0};
  for (int s = 0; s < 4; ++s) row.blades[s].omega_alpha = w[s];
  row.blades[2].omega_h = 100.0;  // bending frequencies do not enter
  EXPECT_DOUBLE_EQ(reference_frequency(row), 3.0);
  row.omega0 = 2.5;
  EXPECT_EQ(reference_frequency(row), 2.5);
  row.omega0 = 0.0;
  EXPECT_THROW(row.validate(), std::invalid_argument);
}

TEST(BladeRow, TunedAndCommonAxisPredicates) {
  BladeRow row = make_tuned_row(3, BladeProperties{}, DofModel::Coupled);
  EXPECT_TRUE(is_tuned(row));
  EXPECT_TRUE(has_common_elastic_axis(row));
  row.blades[1].zeta_h = 0.01;
  EXPECT_FALSE(is_tuned(row));
  EXPECT_TRUE(has_common_elastic_axis(row));
  row.blades[2].a = 0.1;
  EXPECT_FALSE(has_common_elastic_axis(row));
}

}  // namespace
}  // namespace bladerow
