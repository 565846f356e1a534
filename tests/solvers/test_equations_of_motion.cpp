// The solvers' results put back into the paper's per-blade equations of motion, evaluated
// from their definitions with plain loops (no library assembly): for every blade s,
//   G_Kh gamma h_s   = mu (h_s + x_alpha alpha_s) + F_h,s                      (7)/(11)
//   G_Ka gamma alpha_s = mu (x_alpha h_s + r_alpha^2 alpha_s) + F_a,s
//   F_s = S(d_s) sum_r [A_r Y_r^ref + AD_r q_r] e^{i beta_r s},  Y^ref = E^{-1}(T(d_t) X_t)  (8)
// with d_s = a_s - a_ref the blade's axis offset from the table's (aero_table.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "support/test_names.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

using test::cd;
constexpr double kPi = 3.14159265358979323846;

/// Max over blades and DOFs of |residual| / (sum of |terms|) of the equations above.
double equation_residual(const BladeRow& row, const AeroTable& table, cd gamma,
                         const Eigen::MatrixXcd& x, int engine_order, cd wake) {
  const int n = row.size();
  double omega0 = 0.0;
  for (const auto& b : row.blades) omega0 += b.omega_alpha / n;
  // Motion about the table's axis: h_ref/b = h/b - d alpha.
  std::vector<Eigen::Vector2cd> x_ref(n);
  for (int t = 0; t < n; ++t) {
    const double d = row.blades[t].a - table.elastic_axis;
    x_ref[t] = Eigen::Vector2cd(x(t, 0) - d * x(t, 1), x(t, 1));
  }
  double worst = 0.0;
  for (int s = 0; s < n; ++s) {
    // Y_r^ref = (1/N) sum_t X_t^ref e^{-i beta_r t}; F_s^ref = sum_r (A_r Y_r + AD_r q_r) e^{i
    // beta_r s}.
    Eigen::Vector2cd f = Eigen::Vector2cd::Zero();
    for (int r = 0; r < n; ++r) {
      Eigen::Vector2cd y = Eigen::Vector2cd::Zero();
      for (int t = 0; t < n; ++t)
        y += x_ref[t] * std::polar(1.0, -2.0 * kPi * r * t / n) / double(n);
      Eigen::Vector2cd load = table.per_r[r].motion * y;
      if (r == engine_order) load += table.per_r[r].wake * wake;
      f += load * std::polar(1.0, 2.0 * kPi * r * s / n);
    }
    const BladeProperties& b = row.blades[s];
    const double d = b.a - table.elastic_axis;
    const cd f_h = f(0);
    const cd f_a = f(1) - d * f(0);  // moment about the blade's own axis
    const cd gkh = b.mu * std::pow(b.omega_h / omega0, 2) * cd(1.0, 2.0 * b.zeta_h);
    const cd gka = b.mu * b.r_alpha * b.r_alpha * std::pow(b.omega_alpha / omega0, 2) *
                   cd(1.0, 2.0 * b.zeta_alpha);
    const cd h = x(s, 0), al = x(s, 1);
    if (row.dof != DofModel::TorsionOnly) {
      const cd x_term = row.dof == DofModel::Coupled ? b.mu * b.x_alpha * al : 0.0;
      const cd lhs = gkh * gamma * h, rhs = b.mu * h + x_term + f_h;
      worst = std::max(worst, std::abs(lhs - rhs) /
                                  (std::abs(lhs) + std::abs(b.mu * h) + std::abs(f_h) + 1e-300));
    }
    if (row.dof != DofModel::BendingOnly) {
      const cd x_term = row.dof == DofModel::Coupled ? b.mu * b.x_alpha * h : 0.0;
      const cd lhs = gka * gamma * al, rhs = x_term + b.mu * b.r_alpha * b.r_alpha * al + f_a;
      worst = std::max(worst, std::abs(lhs - rhs) /
                                  (std::abs(lhs) + std::abs(b.mu * b.r_alpha * b.r_alpha * al) +
                                   std::abs(f_a) + 1e-300));
    }
  }
  return worst;
}

class EquationsOfMotion : public ::testing::TestWithParam<DofModel> {};

TEST_P(EquationsOfMotion, ModesSatisfyEquation7) {
  const int n = 9;
  const BladeRow row = test::random_mistuned_row(n, GetParam(), 31);
  const AeroTable table = test::random_table(n, 32, 0.1);
  for (Formulation f : {Formulation::EMatrix, Formulation::Physical}) {
    const EigenResult result = solve_eigen(assemble_system(row, table, f));
    double worst = 0.0;
    for (const Eigenmode& m : result.modes) {
      worst = std::max(worst, equation_residual(row, table, m.gamma, m.blades, -1, 0.0));
    }
    EXPECT_LE(worst, 1e-11) << ToString(f);
  }
}

TEST_P(EquationsOfMotion, ResponsesSatisfyEquation7WithWake) {
  const int n = 6;
  const BladeRow row = test::random_mistuned_row(n, GetParam(), 41);
  const AeroTable table = test::random_table(n, 42, -0.3);
  for (Formulation f : {Formulation::EMatrix, Formulation::Physical}) {
    const AeroelasticSystem sys = assemble_system(row, table, f);
    for (int r : {0, 2, 5}) {
      for (double w : {0.6, 0.99, 1.1}) {
        const cd q(0.7, 0.2);
        const ForcedResponse resp = solve_response(sys, WakeExcitation{r, q}, w);
        EXPECT_LE(equation_residual(row, table, resp.gamma, resp.blades, r, q), 1e-11)
            << ToString(f) << " R=" << r << " w=" << w;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllDofs, EquationsOfMotion,
                         ::testing::Values(DofModel::Coupled, DofModel::TorsionOnly,
                                           DofModel::BendingOnly),
                         test::DofParamName());

}  // namespace
}  // namespace bladerow
