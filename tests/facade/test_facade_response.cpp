// solve_forced_response / solve_response_sweep against the dense E-matrix solve of eq. (14)-(15)
// (response_e_matrix on direct tables).
#include <gtest/gtest.h>

#include <vector>

#include "facade_rows.hpp"

namespace bladerow {
namespace {

using namespace facade_test;

double relative_error(const ForcedResponse& got, const ForcedResponse& ref) {
  return (got.blades - ref.blades).cwiseAbs().maxCoeff() / ref.blades.cwiseAbs().maxCoeff();
}

TEST(FacadeResponse, EqualsTheDenseSolveOnEveryPath) {
  const double k = 1.2;
  const WakeExcitation wake{11, 1.0};
  struct Case {
    const char* name;
    BladeRow row;
    Method method;
  };
  const std::vector<Case> cases{
      // the response of tests/consumer/main.cpp (R = 11, omega/omega0 = 1)
      {"random/automatic", random_row(56, DofModel::Coupled, 0.002), Method::Automatic},
      {"random/dense-physical", random_row(56, DofModel::Coupled, 0.002), Method::DensePhysical},
      {"random/schur", random_row(20, DofModel::Coupled, 0.002), Method::Schur},
      {"rogue/automatic", rogue_row(24, DofModel::Coupled, 0.002), Method::Automatic},
      {"tuned/automatic", make_tuned_row(24, r12::blade(0.0, 0.357, 0.002), DofModel::Coupled),
       Method::Automatic},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Problem p = rotor12_problem(c.row);
    AnalysisOptions o;
    o.method = c.method;
    for (double w : {0.98, 1.0, 1.03}) {
      const ResponseResult got = solve_forced_response(p, k, wake, w, o);
      ASSERT_EQ(got.status, Status::Converged) << got.BriefReport();
      const ForcedResponse ref = response_e_matrix(c.row, direct_table(c.row.size(), k), wake, w);
      EXPECT_LT(relative_error(got.response, ref), 1e-9) << got.BriefReport();
    }
  }
}

TEST(FacadeResponse, SweepOverTheBandEqualsTheDenseSolves) {
  const double k = 1.2;
  const WakeExcitation wake{5, 1.0};
  Problem p = rotor12_problem(random_row(56, DofModel::Coupled, 0.002));
  p.band = {0.95, 1.05, 41};
  const SweepResult got = solve_response_sweep(p, k, wake);
  ASSERT_EQ(got.status, Status::Converged) << got.BriefReport();
  ASSERT_EQ(got.responses.size(), 41u);
  const std::vector<double> ratios = p.band.ratios();
  const AeroTable table = direct_table(56, k);
  double worst = 0.0;
  for (std::size_t i = 0; i < ratios.size(); i += 8) {
    EXPECT_EQ(got.responses[i].omega_ratio, ratios[i]);
    worst = std::max(
        worst, relative_error(got.responses[i], response_e_matrix(p.row, table, wake, ratios[i])));
  }
  EXPECT_LT(worst, 1e-9) << got.BriefReport();
  AnalysisOptions e;
  e.method = Method::DenseEMatrix;
  const SweepResult dense = solve_response_sweep(p, k, wake, {1.0}, e);
  ASSERT_EQ(dense.status, Status::Converged) << dense.BriefReport();
  EXPECT_EQ(dense.path, "dense-e-matrix");
}

}  // namespace
}  // namespace bladerow
