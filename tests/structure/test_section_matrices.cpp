// [D_s], [G_s] of eq. (11) against the values written out by hand.
#include <gtest/gtest.h>

#include <complex>

#include "bladerow/structure/section_matrices.hpp"

namespace bladerow {
namespace {

using cd = std::complex<double>;

TEST(SectionMatrices, CoupledMatchesEquation11) {
  // mu, r_alpha, x_alpha, a, omega_h, omega_alpha, zeta_h, zeta_alpha (blade_properties.hpp)
  const BladeProperties b{40.0, 0.6, 0.1, 0.0, 0.5, 1.2, 0.01, 0.02};
  const double omega0 = 1.5;
  const SectionMatrices m = section_matrices(b, omega0, DofModel::Coupled);
  const cd gkh = 40.0 * (0.5 / 1.5) * (0.5 / 1.5) * cd(1.0, 0.02);
  const cd gka = 40.0 * 0.36 * (1.2 / 1.5) * (1.2 / 1.5) * cd(1.0, 0.04);
  EXPECT_NEAR(std::abs(m.G(0, 0) - 1.0 / gkh), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(m.G(1, 1) - 1.0 / gka), 0.0, 1e-15);
  EXPECT_EQ(m.G(0, 1), cd(0.0));
  EXPECT_NEAR(std::abs(m.D(0, 0) - 40.0 / gkh), 0.0, 1e-14);
  EXPECT_NEAR(std::abs(m.D(0, 1) - 40.0 * 0.1 / gkh), 0.0, 1e-14);
  EXPECT_NEAR(std::abs(m.D(1, 0) - 40.0 * 0.1 / gka), 0.0, 1e-14);
  EXPECT_NEAR(std::abs(m.D(1, 1) - 40.0 * 0.36 / gka), 0.0, 1e-14);
}

TEST(SectionMatrices, SingleDofKeepsTheRightEntries) {
  // mu, r_alpha, x_alpha, a, omega_h, omega_alpha, zeta_h, zeta_alpha (blade_properties.hpp)
  const BladeProperties b{10.0, 0.5, 0.2, 0.0, 0.4, 1.0, 0.0, 0.0};
  const SectionMatrices t = section_matrices(b, 1.0, DofModel::TorsionOnly);
  const SectionMatrices h = section_matrices(b, 1.0, DofModel::BendingOnly);
  ASSERT_EQ(t.D.rows(), 1);
  // Torsion only: D = mu r^2 / G_Ka = 1 / gamma_alpha^2 = 1 (undamped, omega_alpha = omega0).
  EXPECT_NEAR(std::abs(t.D(0, 0) - 1.0), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(t.G(0, 0) - 1.0 / 2.5), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(h.D(0, 0) - 1.0 / 0.16), 0.0, 1e-13);
  EXPECT_NEAR(std::abs(h.G(0, 0) - 1.0 / 1.6), 0.0, 1e-15);
}

TEST(SectionMatrices, RejectsBadInput) {
  EXPECT_THROW(section_matrices(BladeProperties{}, 0.0, DofModel::Coupled), std::invalid_argument);
  BladeProperties b;
  b.mu = -1;
  EXPECT_THROW(section_matrices(b, 1.0, DofModel::Coupled), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
