#pragma once
// Checks of `bladerow run` tables against the library called directly on the same model: the
// row is built here from the library's own primitives (make_tuned_row, apply_mistuning,
// move_elastic_axis), the coefficients are computed here, so a wrong field mapping, a lost digit
// or a mis-ordered column in the tool shows up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "cli_process.hpp"
#include "support/rotor12.hpp"

namespace bladerow::clitest {

constexpr double kPi = 3.14159265358979323846;

/// The same double, or within `rel` (the tool runs exactly the library's code, so its numbers
/// should be bit-identical; a small tolerance only guards against a different build mode).
inline void expect_close(double got, double want, double rel, const std::string& what) {
  EXPECT_NEAR(got, want, rel * std::max(1.0, std::abs(want))) << what;
}

inline AeroTable table_at(double gap_chord, double stagger_deg, double k, int blades, double a) {
  CascadeGeometry g;
  g.gap_chord = gap_chord;
  g.stagger = stagger_deg * kPi / 180.0;
  AeroTable t;
  t.per_r = cascade_coefficients_all(g, k, blades, a);
  t.elastic_axis = a;
  return t;
}

/// NASA Rotor 12 as the examples read table 1 (examples/rotor12/*.toml and
/// support/rotor12.hpp): the cascade tables of its 56 phase angles at k about axis a.
inline AeroTable rotor12_table(double k, double a) {
  const test::ExampleCase& c = test::rotor12::base_case();
  return table_at(c.number("row.gap_chord"), c.number("row.stagger_deg"), k,
                  c.integer("row.blades"), a);
}

/// eigenvalues.csv, mode_shapes.csv and mode_ibpa.csv of one `[modes]` run against `want`
/// (the library's modes, least stable first, in the tool's order).
inline void expect_modes_match(const std::string& dir, const EigenResult& want, double k) {
  const Table eig = read_table(dir + "/eigenvalues.csv");
  EXPECT_EQ(join_header(eig.header), "k,mode,gamma_re,gamma_im,mu_bar,nu_bar,dominant_r");
  ASSERT_EQ(eig.rows.size(), want.modes.size());
  for (std::size_t m = 0; m < want.modes.size(); ++m) {
    const Eigenmode& e = want.modes[m];
    SCOPED_TRACE("mode " + std::to_string(m));
    EXPECT_EQ(eig.number(m, "k"), k);
    EXPECT_EQ(eig.number(m, "mode"), static_cast<double>(m));
    expect_close(eig.number(m, "gamma_re"), e.gamma.real(), 1e-12, "gamma_re");
    expect_close(eig.number(m, "gamma_im"), e.gamma.imag(), 1e-12, "gamma_im");
    expect_close(eig.number(m, "mu_bar"), e.frequency.mu_bar, 1e-12, "mu_bar");
    expect_close(eig.number(m, "nu_bar"), e.frequency.nu_bar, 1e-12, "nu_bar");
    EXPECT_EQ(eig.number(m, "dominant_r"), e.dominant_r);
  }
  // Mode shapes and phase content of the least stable mode.
  const Table shapes = read_table(dir + "/mode_shapes.csv");
  EXPECT_EQ(join_header(shapes.header), "k,mode,blade,h_re,h_im,alpha_re,alpha_im");
  const Eigenmode& e = want.modes.front();
  const auto n = static_cast<std::size_t>(e.blades.rows());
  ASSERT_EQ(shapes.rows.size(), want.modes.size() * n);
  for (std::size_t s = 0; s < n; ++s) {
    const auto i = static_cast<Eigen::Index>(s);
    EXPECT_EQ(shapes.number(s, "blade"), static_cast<double>(s));
    expect_close(shapes.number(s, "alpha_re"), e.blades(i, 1).real(), 1e-10, "alpha_re");
    expect_close(shapes.number(s, "alpha_im"), e.blades(i, 1).imag(), 1e-10, "alpha_im");
    expect_close(shapes.number(s, "h_re"), e.blades(i, 0).real(), 1e-10, "h_re");
  }
  const Table ibpa = read_table(dir + "/mode_ibpa.csv");
  EXPECT_EQ(join_header(ibpa.header), "k,mode,r,magnitude");
  for (std::size_t r = 0; r < n; ++r)
    expect_close(ibpa.number(r, "magnitude"), e.wave_content(static_cast<Eigen::Index>(r)), 1e-10,
                 "|Y_r|");
}

/// Every eigenvalue of eigenvalues.csv rows [first, first + count) matched one to one with
/// `want` (a root locus is ordered by branch, not by stability): |gamma - gamma_lib| <= tol
/// |gamma|.
inline void expect_same_eigenvalue_set(const Table& eig, std::size_t first, std::size_t count,
                                       const EigenResult& want, double tol) {
  ASSERT_EQ(count, want.modes.size());
  std::vector<bool> used(want.modes.size(), false);
  for (std::size_t i = first; i < first + count; ++i) {
    const std::complex<double> g(eig.number(i, "gamma_re"), eig.number(i, "gamma_im"));
    std::size_t best = want.modes.size();
    double best_d = 1e300;
    for (std::size_t m = 0; m < want.modes.size(); ++m) {
      const double d = std::abs(want.modes[m].gamma - g);
      if (!used[m] && d < best_d) {
        best_d = d;
        best = m;
      }
    }
    ASSERT_LT(best, want.modes.size());
    used[best] = true;
    EXPECT_LE(best_d, tol * std::abs(g)) << "row " << i << ": gamma = " << g;
    expect_close(eig.number(i, "mu_bar"), want.modes[best].frequency.mu_bar, 1e-10, "mu_bar");
    expect_close(eig.number(i, "nu_bar"), want.modes[best].frequency.nu_bar, 1e-10, "nu_bar");
  }
}

/// Row `i` of a flutter.csv with status `flutter`, for `row`: at k_F the dense E-matrix problem
/// (computed here) has a neutral eigenvalue |mu_bar| <= 1e-9 with nu_bar = nu_F, whose dominant
/// wave is dominant_r, and V_F = nu_F / k_F, omega_F = nu_F (eq. 12-13).
inline void expect_neutral_point(const Table& f, std::size_t i, const BladeRow& row) {
  ASSERT_EQ(f.text(i, "status"), "flutter");
  const double k_F = f.number(i, "k_F"), nu_F = f.number(i, "nu_F");
  EXPECT_NEAR(f.number(i, "V_F"), nu_F / k_F, 1e-14 * nu_F / k_F);
  EXPECT_EQ(f.number(i, "omega_F"), nu_F);
  const EigenResult res = eigen_e_matrix(row, rotor12_table(k_F, row.blades[0].a));
  const Eigenmode* best = nullptr;
  for (const Eigenmode& m : res.modes)
    if (best == nullptr ||
        std::abs(m.frequency.nu_bar - nu_F) + std::abs(m.frequency.mu_bar) <
            std::abs(best->frequency.nu_bar - nu_F) + std::abs(best->frequency.mu_bar))
      best = &m;
  ASSERT_NE(best, nullptr);
  EXPECT_LE(std::abs(best->frequency.mu_bar), 1e-9) << "no neutral eigenvalue at k_F = " << k_F;
  EXPECT_NEAR(best->frequency.nu_bar, nu_F, 1e-9);
  EXPECT_EQ(static_cast<double>(best->dominant_r), f.number(i, "dominant_r"));
}

/// Rows of response.csv / response_tuned.csv (every `stride`-th) against the library's
/// response of `row` (`tuned`: the per-r tuned solver) at the row's omega/omega0; `table` is
/// the aerodynamics at reduced frequency k (the k column).
inline void expect_response_rows(const Table& t, const BladeRow& row, const AeroTable& table,
                                 double k, bool tuned, std::size_t stride, double amplitude = 1.0) {
  EXPECT_EQ(join_header(t.header), "R,k,omega_ratio,blade,h_re,h_im,alpha_re,alpha_im");
  ASSERT_FALSE(t.rows.empty());
  for (std::size_t i = 0; i < t.rows.size(); i += stride) {
    WakeExcitation wake;
    wake.engine_order = static_cast<int>(t.number(i, "R"));
    wake.amplitude = amplitude;
    const double w = t.number(i, "omega_ratio");
    const auto s = static_cast<Eigen::Index>(t.number(i, "blade"));
    const ForcedResponse want =
        tuned ? response_tuned(row, table, wake, w) : response_e_matrix(row, table, wake, w);
    const double scale = want.blades.cwiseAbs().maxCoeff();
    EXPECT_EQ(t.number(i, "k"), k) << "row " << i;
    EXPECT_NEAR(t.number(i, "h_re"), want.blades(s, 0).real(), 1e-10 * scale) << "row " << i;
    EXPECT_NEAR(t.number(i, "h_im"), want.blades(s, 0).imag(), 1e-10 * scale) << "row " << i;
    EXPECT_NEAR(t.number(i, "alpha_re"), want.blades(s, 1).real(), 1e-10 * scale) << "row " << i;
    EXPECT_NEAR(t.number(i, "alpha_im"), want.blades(s, 1).imag(), 1e-10 * scale) << "row " << i;
  }
}

}  // namespace bladerow::clitest
