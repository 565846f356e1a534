// The peak search against the closed-form peak of a tuned single-DOF row:
// |alpha| = |G l_wa| / |P_R - gamma|, maximal where gamma = Re P_R, with value |G l_wa|/|Im P_R|.
#include <gtest/gtest.h>

#include "bladerow/solvers/response_peak.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

using test::cd;

TEST(ResponsePeak, FindsTheClosedFormPeak) {
  const int n = 6;
  BladeProperties b = test::nominal_blade();
  b.zeta_alpha = 0.0;
  const BladeRow row = make_tuned_row(n, b, DofModel::TorsionOnly);
  AeroTable table = test::random_table(n, 21, b.a);
  const int r = 4;
  table.per_r[r].motion(1, 1) = cd(0.05, -0.002);  // a sharp peak: width ~ 1e-4
  const cd p = tuned_wave_matrices(row, table)[r](0, 0);
  const double g = 1.0 / (b.mu * b.r_alpha * b.r_alpha);
  const double peak = g * std::abs(table.per_r[r].l_wa()) / std::abs(p.imag());
  const double where = 1.0 / std::sqrt(p.real());

  const auto response = [&](double w) { return response_tuned(row, table, {r, 1.0}, w).blades; };
  const ResponsePeak found = find_response_peak(response, 0.9, 1.1);
  EXPECT_NEAR(found.omega_ratio, where, 1e-9);
  EXPECT_NEAR(found.amplitude, peak, 1e-9 * peak);
  // The dense system gives the same peak.
  const AeroelasticSystem sys = assemble_system(row, table, Formulation::Physical);
  const ResponsePeak dense = find_response_peak(sys, {r, 1.0}, 0.9, 1.1);
  EXPECT_NEAR(dense.amplitude, peak, 1e-9 * peak);
  // A grid too coarse for the peak still converges if the peak's cell is the best one...
  PeakSearchOptions coarse;
  coarse.grid_points = 51;
  EXPECT_NEAR(find_response_peak(response, 0.9, 1.1, coarse).amplitude, peak, 1e-9 * peak);
  // ... and bending is zero in a torsion-only row.
  PeakSearchOptions bending;
  bending.dof = ResponseDof::Bending;
  EXPECT_EQ(find_response_peak(response, 0.9, 1.1, bending).amplitude, 0.0);
}

TEST(ResponsePeak, BadOptions) {
  const auto f = [](double) { return Eigen::MatrixXcd::Zero(2, 2).eval(); };
  PeakSearchOptions o;
  o.grid_points = 2;
  EXPECT_THROW(find_response_peak(f, 0.9, 1.1, o), std::invalid_argument);
  o = {};
  o.tolerance = 0.0;
  EXPECT_THROW(find_response_peak(f, 0.9, 1.1, o), std::invalid_argument);
  EXPECT_THROW(find_response_peak(f, 1.1, 0.9), std::invalid_argument);
  EXPECT_THROW(find_response_peak(f, 0.0, 0.9), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
