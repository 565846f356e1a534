#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "bladerow/structure/blade_field.hpp"
#include "bladerow/structure/blade_properties.hpp"
#include "bladerow/structure/dof_model.hpp"

namespace bladerow {
namespace {

/// Expects std::invalid_argument whose message contains every fragment.
template <class F>
void expect_invalid(F&& f, const std::string& fragment1, const std::string& fragment2 = "") {
  try {
    f();
    FAIL() << "no exception; expected one mentioning '" << fragment1 << "'";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(fragment1), std::string::npos) << what;
    EXPECT_NE(what.find(fragment2), std::string::npos) << what;
  }
}

TEST(BladeProperties, DefaultsAreValid) {
  EXPECT_NO_THROW(BladeProperties{}.validate());
}

TEST(BladeProperties, RejectsEachBadFieldByName) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    BladeField field;
    double value;
    const char* name;
  };
  const Case cases[] = {
      {BladeField::Mu, 0.0, "mu"},
      {BladeField::Mu, -3.0, "mu"},
      {BladeField::Mu, nan, "mu"},
      {BladeField::RAlpha, 0.0, "r_alpha"},
      {BladeField::RAlpha, -0.5, "r_alpha"},
      {BladeField::XAlpha, nan, "x_alpha"},
      {BladeField::XAlpha, 0.6, "x_alpha"},
      {BladeField::ElasticAxis, INFINITY, "a"},
      {BladeField::OmegaH, 0.0, "omega_h"},
      {BladeField::OmegaAlpha, -1.0, "omega_alpha"},
      {BladeField::OmegaAlpha, nan, "omega_alpha"},
      {BladeField::ZetaH, -0.01, "zeta_h"},
      {BladeField::ZetaAlpha, nan, "zeta_alpha"},
  };
  for (const Case& c : cases) {
    BladeProperties b;
    set_field(b, c.field, c.value);
    expect_invalid([&] { b.validate(); }, c.name, "got");
  }
}

TEST(BladeProperties, MessageStatesRangeAndValue) {
  BladeProperties b;
  b.mu = -2.5;
  expect_invalid([&] { b.validate(); }, "mu must be finite and > 0", "(got -2.5)");
}

TEST(BladeField, GetSetRoundTripAndNames) {
  const BladeField all[] = {BladeField::Mu,          BladeField::RAlpha,   BladeField::XAlpha,
                            BladeField::ElasticAxis, BladeField::OmegaH,   BladeField::OmegaAlpha,
                            BladeField::ZetaH,       BladeField::ZetaAlpha};
  double v = 0.125;
  for (BladeField f : all) {
    BladeProperties b;
    set_field(b, f, v);
    EXPECT_EQ(get_field(b, f), v);
    EXPECT_EQ(BladeFieldFromString(ToString(f)), f);
    v += 0.01;
  }
  EXPECT_EQ(BladeFieldFromString("elastic_axis"), BladeField::ElasticAxis);
  expect_invalid([] { BladeFieldFromString("omega"); }, "omega_alpha", "'omega'");
}

TEST(DofModel, NamesAndSizes) {
  for (DofModel d : {DofModel::Coupled, DofModel::TorsionOnly, DofModel::BendingOnly}) {
    EXPECT_EQ(DofModelFromString(ToString(d)), d);
  }
  EXPECT_EQ(DofModelFromString("torsion"), DofModel::TorsionOnly);
  EXPECT_EQ(dofs_per_blade(DofModel::Coupled), 2);
  EXPECT_EQ(dofs_per_blade(DofModel::TorsionOnly), 1);
  EXPECT_EQ(full_dof_index(DofModel::TorsionOnly, 0), 1);
  EXPECT_EQ(full_dof_index(DofModel::BendingOnly, 0), 0);
  expect_invalid([] { DofModelFromString("flap"); }, "coupled", "'flap'");
}

}  // namespace
}  // namespace bladerow
