// Resolution study (issue 2, acceptance 2): the default number of pressure modes is converged
// to <= 1e-8 against a much finer discretisation on the whole grid, and the error falls
// geometrically with the number of modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bladerow/aero/whitehead.hpp"
#include "support/aero_reference.hpp"

namespace bladerow {
namespace {

using test::max_relative_difference;

TEST(AeroConvergence, DefaultResolutionConvergedOnGrid) {
  const int study[] = {12, 16, 24, 32};
  double worst_default = 0.0, worst_study[4] = {0, 0, 0, 0};
  for (double k : {0.05, 0.3, 0.642, 1.2, 3.0}) {
    for (double sc : {0.5, 0.75, 1.0, 2.0}) {
      for (double xi_deg : {0.0, 34.4, 60.0}) {
        for (int r = 0; r < 8; ++r) {
          const CascadeGeometry g{sc, xi_deg * M_PI / 180.0};
          const double beta = 2.0 * M_PI * r / 8.0, a = 0.3;
          const auto fine = cascade_coefficients(g, k, beta, a, AeroOptions{160});
          const double e = max_relative_difference(cascade_coefficients(g, k, beta, a), fine);
          worst_default = std::max(worst_default, e);
          EXPECT_LT(e, 1e-8) << "k=" << k << " s/c=" << sc << " xi=" << xi_deg << " r=" << r;
          for (int i = 0; i < 4; ++i) {
            const auto c = cascade_coefficients(g, k, beta, a, AeroOptions{study[i]});
            worst_study[i] = std::max(worst_study[i], max_relative_difference(c, fine));
          }
        }
      }
    }
  }
  std::printf("worst relative difference vs 160 modes: default %.2e", worst_default);
  for (int i = 0; i < 4; ++i) std::printf(", %d modes %.2e", study[i], worst_study[i]);
  std::printf("\n");
  for (int i = 1; i < 4; ++i) EXPECT_LT(worst_study[i], 0.1 * worst_study[i - 1]);
}

}  // namespace
}  // namespace bladerow
