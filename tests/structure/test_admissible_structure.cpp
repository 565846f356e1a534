// The structural admissible domain (structure/admissible_structure.hpp): each bound just inside
// and just outside, named by field through BladeRow::validate; and at the corners of the domain
// the solvers still agree — the tuned per-r eigen-solve against the dense E-matrix solve of the
// same row (two independent formulations), every eigenvalue finite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "bladerow/structure/admissible_structure.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {
namespace {

using D = StructureDomain;

BladeProperties base() {
  BladeProperties b;
  b.mu = 60.0;
  b.r_alpha = 0.6;
  b.omega_h = 0.6;
  b.omega_alpha = 1.0;
  return b;
}

BladeRow row_of(const BladeProperties& b, int blades = 4) {
  BladeRow row;
  row.blades.assign(static_cast<std::size_t>(blades), b);
  return row;
}

// The field BladeRow::validate names, or "" when the row is admissible.
std::string rejected_field(const BladeRow& row) {
  int blade = 0;
  const DomainCheck c = check_row_domain(row, &blade);
  bool threw = false;
  try {
    row.validate();
  } catch (const std::invalid_argument& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
  }
  EXPECT_EQ(threw, !c.ok) << c.message;
  return c.ok ? "" : c.field;
}

struct Bound {
  double BladeProperties::*member;
  const char* field;
  double inside, outside;
};

TEST(AdmissibleStructure, EachBoundInsideAndOutside) {
  const double up = 1.0 + 1e-9, down = 1.0 - 1e-9;
  // omega_alpha sets the default omega0 (the mean): its ratio bound is tested with omega0 below.
  const std::vector<Bound> bounds = {
      {&BladeProperties::mu, "mu", D::mu_min, D::mu_min * down},
      {&BladeProperties::mu, "mu", D::mu_max, D::mu_max * up},
      {&BladeProperties::r_alpha, "r_alpha", 1.0, D::r_alpha_max * up},
      {&BladeProperties::r_alpha, "r_alpha", 0.6, 5e-324},
      {&BladeProperties::x_alpha, "x_alpha", 0.5, 0.6 * (1.0 - 1e-10)},
      {&BladeProperties::a, "a", AeroDomain::elastic_axis_max, 100.0 * up},
      {&BladeProperties::omega_h, "omega_h", 0.6e3, 0.6e3 * 1.67 * up},
      {&BladeProperties::omega_h, "omega_h", D::frequency_ratio_min, D::frequency_ratio_min * down},
      {&BladeProperties::zeta_h, "zeta_h", D::zeta_max, D::zeta_max * up},
      {&BladeProperties::zeta_alpha, "zeta_alpha", 0.0, -0.0 - 1e-300},
      {&BladeProperties::zeta_alpha, "zeta_alpha", D::zeta_max, std::nan("")},
  };
  for (const Bound& b : bounds) {
    SCOPED_TRACE(b.field);
    BladeProperties in = base(), out = base();
    in.*b.member = b.inside;
    out.*b.member = b.outside;
    EXPECT_EQ(rejected_field(row_of(in)), "");
    EXPECT_EQ(rejected_field(row_of(out)), b.field);
  }
  // Frequencies: absolute values anywhere in [1e-100, 1e100], only the ratios bounded.
  BladeProperties scaled = base();
  scaled.omega_h = 0.6e99, scaled.omega_alpha = 1e99;
  EXPECT_EQ(rejected_field(row_of(scaled)), "");
  scaled.omega_h = 0.6e101, scaled.omega_alpha = 1e101;
  EXPECT_EQ(rejected_field(row_of(scaled)), "omega_h");
  BladeRow row = row_of(base());
  row.omega0 = 1e3;  // omega_alpha / omega0 = 1e-3, omega_h / omega0 = 6e-4
  EXPECT_EQ(rejected_field(row), "omega_h");
  row.omega0 = 1e-3 * (1.0 - 1e-9);  // omega_alpha / omega0 just above 1e3
  row.blades.assign(4, [] {
    BladeProperties b = base();
    b.omega_h = 1.0;
    return b;
  }());
  EXPECT_EQ(rejected_field(row), "omega_h");
  row.omega0 = 1e-300;
  EXPECT_EQ(rejected_field(row), "omega0");
  // One mistuned blade names its index.
  BladeRow mistuned = row_of(base());
  mistuned.blades[2].mu = 1e300;
  int blade = -1;
  const DomainCheck c = check_row_domain(mistuned, &blade);
  EXPECT_EQ(c.field, "mu");
  EXPECT_EQ(blade, 2);
  EXPECT_EQ(c.message.rfind("blade 2: mu", 0), 0u) << c.message;
  // N.
  EXPECT_FALSE(check_row_blades_domain(1));
  EXPECT_TRUE(check_row_blades_domain(D::blades_max));
  EXPECT_FALSE(check_row_blades_domain(D::blades_max + 1L));
  // The forcing frequency and the wake amplitude.
  EXPECT_TRUE(check_forcing_frequency_domain(D::forcing_ratio_max));
  EXPECT_EQ(check_forcing_frequency_domain(1e-300).field, "omega");
  EXPECT_FALSE(check_wake_amplitude_domain(5e-324));
  EXPECT_TRUE(check_wake_amplitude_domain(1e100));
}

// Sorted eigenvalues of a solve.
std::vector<std::complex<double>> gammas(const EigenResult& r) {
  std::vector<std::complex<double>> g;
  for (const Eigenmode& m : r.modes) g.push_back(m.gamma);
  std::sort(g.begin(), g.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return g;
}

TEST(AdmissibleStructure, SolversAgreeAtTheCorners) {
  CascadeGeometry geometry;
  geometry.gap_chord = 0.8;
  geometry.stagger = 40.0 * M_PI / 180.0;
  const int blades = 4;
  AeroTable table;
  table.per_r = cascade_coefficients_all(geometry, 0.7, blades, 0.0);
  std::vector<BladeProperties> corners;
  for (const double mu : {D::mu_min, D::mu_max})
    for (const double ratio : {D::frequency_ratio_min, D::frequency_ratio_max})
      for (const double zeta : {0.0, D::zeta_max}) {
        BladeProperties b = base();
        b.mu = mu, b.omega_h = ratio, b.zeta_h = zeta, b.zeta_alpha = zeta;
        corners.push_back(b);
      }
  BladeProperties thin = base();
  thin.r_alpha = 1.0, thin.x_alpha = std::sqrt(1.0 - 2.0 * D::mass_matrix_margin);
  corners.push_back(thin);
  BladeProperties big = base();
  big.r_alpha = D::r_alpha_max, big.x_alpha = 0.5 * D::r_alpha_max;
  corners.push_back(big);
  for (const BladeProperties& b : corners) {
    SCOPED_TRACE("mu " + std::to_string(b.mu) + " omega_h " + std::to_string(b.omega_h) + " zeta " +
                 std::to_string(b.zeta_h) + " r " + std::to_string(b.r_alpha));
    const BladeRow row = row_of(b, blades);
    ASSERT_NO_THROW(row.validate());
    const auto tuned = gammas(eigen_tuned(row, table));
    const auto dense = gammas(eigen_e_matrix(row, table));
    ASSERT_EQ(tuned.size(), dense.size());
    double scale = 0.0;
    for (const auto& g : dense) scale = std::max(scale, std::abs(g));
    for (std::size_t i = 0; i < tuned.size(); ++i) {
      ASSERT_TRUE(std::isfinite(tuned[i].real()) && std::isfinite(tuned[i].imag()));
      EXPECT_LE(std::abs(tuned[i] - dense[i]), 1e-8 * scale) << tuned[i] << " vs " << dense[i];
    }
  }
}

}  // namespace
}  // namespace bladerow
