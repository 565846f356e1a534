#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bladerow/structure/mistuning.hpp"
#include "bladerow/structure/random_normal.hpp"

namespace bladerow {
namespace {

BladeRow nominal(int n) {
  BladeProperties b;
  b.mu = 258.5;
  b.r_alpha = 0.5774;
  b.omega_h = 0.357;
  b.omega_alpha = 1.0;
  return make_tuned_row(n, b, DofModel::TorsionOnly);
}

TEST(Mistuning, AlternatingOnePercentIsThePapersExample) {
  // "in the case of one percent mistuning, omega_alpha/omega0 is 1.005 for all the even blades
  // and is 0.995 for all the odd blades" (sec. IV.B).
  const BladeRow row =
      apply_deviations(nominal(56), BladeField::OmegaAlpha, alternating_deviations(56, 0.01));
  for (int s = 0; s < 56; ++s) {
    EXPECT_DOUBLE_EQ(row.blades[s].omega_alpha, s % 2 == 0 ? 1.005 : 0.995) << s;
    EXPECT_EQ(row.blades[s].omega_h, 0.357);
  }
  EXPECT_NEAR(reference_frequency(row), 1.0, 1e-15);
}

TEST(Mistuning, RandomNormalIsSeededAndScaled) {
  const auto d1 = random_normal_deviations(56, 0.005, 11);
  const auto d2 = random_normal_deviations(56, 0.005, 11);
  const auto d3 = random_normal_deviations(56, 0.005, 12);
  EXPECT_EQ(d1, d2);
  EXPECT_NE(d1, d3);
  const auto z = standard_normal_sequence(11, 56);
  for (int s = 0; s < 56; ++s) EXPECT_DOUBLE_EQ(d1[s], 0.005 * z[s]);
  const BladeRow row = apply_deviations(nominal(56), BladeField::OmegaAlpha, d1);
  for (int s = 0; s < 56; ++s) EXPECT_DOUBLE_EQ(row.blades[s].omega_alpha, 1.0 + d1[s]);
}

TEST(Mistuning, RogueBladeAndAbsoluteScale) {
  const auto d = rogue_blade_deviations(7, 4, 0.03);
  for (int s = 0; s < 7; ++s) EXPECT_EQ(d[s], s == 4 ? 0.03 : 0.0);
  const BladeRow row =
      apply_deviations(nominal(7), BladeField::ZetaAlpha, d, MistuningScale::Absolute);
  for (int s = 0; s < 7; ++s) EXPECT_EQ(row.blades[s].zeta_alpha, s == 4 ? 0.03 : 0.0);
  // Relative mistuning of a zero field does nothing; absolute does.
  const BladeRow rel = apply_deviations(nominal(7), BladeField::XAlpha, d);
  EXPECT_EQ(rel.blades[4].x_alpha, 0.0);
  EXPECT_THROW(rogue_blade_deviations(7, 7, 0.1), std::invalid_argument);
  EXPECT_THROW(rogue_blade_deviations(7, -1, 0.1), std::invalid_argument);
}

TEST(Mistuning, EveryFieldCanBeMistuned) {
  for (BladeField f :
       {BladeField::Mu, BladeField::RAlpha, BladeField::XAlpha, BladeField::ElasticAxis,
        BladeField::OmegaH, BladeField::OmegaAlpha, BladeField::ZetaH, BladeField::ZetaAlpha}) {
    BladeRow base = nominal(4);
    for (auto& b : base.blades) b.zeta_h = b.zeta_alpha = 0.05;
    const auto d = alternating_deviations(4, 0.02);
    const BladeRow row = apply_deviations(base, f, d, MistuningScale::Absolute);
    for (int s = 0; s < 4; ++s) {
      EXPECT_DOUBLE_EQ(get_field(row.blades[s], f), get_field(base.blades[s], f) + d[s])
          << ToString(f);
    }
  }
}

TEST(Mistuning, ExplicitListAndSpec) {
  const std::vector<double> values = {1.0, 1.1, 0.9, 1.2};
  const BladeRow row = set_blade_values(nominal(4), BladeField::OmegaAlpha, values);
  for (int s = 0; s < 4; ++s) EXPECT_EQ(row.blades[s].omega_alpha, values[s]);

  MistuningSpec spec;
  spec.kind = MistuningKind::Explicit;
  spec.values = values;
  EXPECT_EQ(apply_mistuning(nominal(4), spec).blades[3].omega_alpha, 1.2);
  spec.values.pop_back();
  EXPECT_THROW(apply_mistuning(nominal(4), spec), std::invalid_argument);

  MistuningSpec alt;
  alt.kind = MistuningKind::Alternating;
  alt.level = 0.015;
  EXPECT_DOUBLE_EQ(apply_mistuning(nominal(4), alt).blades[1].omega_alpha, 0.9925);

  MistuningSpec rnd;
  rnd.kind = MistuningKind::RandomNormal;
  rnd.level = 0.005;
  rnd.seed = 3;
  const auto z = standard_normal_sequence(3, 4);
  EXPECT_DOUBLE_EQ(apply_mistuning(nominal(4), rnd).blades[2].omega_alpha, 1.0 + 0.005 * z[2]);
  rnd.level = -0.1;
  EXPECT_THROW(apply_mistuning(nominal(4), rnd), std::invalid_argument);

  MistuningSpec rogue;
  rogue.kind = MistuningKind::RogueBlade;
  rogue.blade = 9;
  EXPECT_THROW(apply_mistuning(nominal(4), rogue), std::invalid_argument);

  EXPECT_EQ(apply_mistuning(nominal(4), MistuningSpec{}).blades, nominal(4).blades);
}

TEST(Mistuning, NamesRoundTrip) {
  for (MistuningKind k :
       {MistuningKind::None, MistuningKind::Alternating, MistuningKind::RandomNormal,
        MistuningKind::RogueBlade, MistuningKind::Explicit}) {
    EXPECT_EQ(MistuningKindFromString(ToString(k)), k);
  }
  EXPECT_EQ(MistuningScaleFromString("absolute"), MistuningScale::Absolute);
  EXPECT_THROW(MistuningKindFromString("gaussian"), std::invalid_argument);
  EXPECT_THROW(MistuningScaleFromString("percent"), std::invalid_argument);
}

TEST(Mistuning, InvalidResultsAreRejectedWithTheBlade) {
  // A -150 % relative deviation of a frequency makes it negative.
  const auto d = rogue_blade_deviations(4, 2, -1.5);
  try {
    apply_deviations(nominal(4), BladeField::OmegaAlpha, d);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("blade 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("omega_alpha"), std::string::npos) << e.what();
  }
  EXPECT_THROW(apply_deviations(nominal(4), BladeField::Mu, {0.1, 0.2}), std::invalid_argument);
  EXPECT_THROW(alternating_deviations(4, NAN), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
