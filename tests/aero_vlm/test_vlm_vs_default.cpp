// Acceptance item 3 of issue 2: a second, independent discretisation agrees with the default
// (spectral) bladerow::cascade_coefficients to <= 1e-5 relative, on the grid
//   k in {0.05, 0.3, 0.642, 1.2, 3}, s/c in {0.5, 0.75, 1, 2}, xi in {0, 34.4, 60} deg,
//   beta = 2 pi r / 8, r = 0..7, elastic axis a in {0, -0.3, 0.4}, all six coefficients.
// The reference is the vortex lattice of vlm_lattice.hpp (uniform panels, quarter-point
// vortices, three-quarter-point collocation, lumped near wake + exact far wake, Richardson over
// 8, 16, ..., 256 panels, h^1 .. h^5 removed; its error is <= ~3e-8 on this grid, measured
// against a 32 .. 1024-panel extrapolation, see test_vlm_closed_forms.cpp). It shares no code
// with lib/src/aero.
//
// One test per s/c (ctest runs them in parallel). Under the sanitizers (BLADEROW_SANITIZE) a
// subset runs, unless BLADEROW_VLM_FULL=1 is set in the environment.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bladerow/aero/whitehead.hpp"
#include "vlm_lattice.hpp"
#include "vlm_test_grid.hpp"

namespace {

using vlm::cplx;
constexpr double kPi = 3.14159265358979323846;
constexpr double kTolerance = 1e-5;
const char* const kNames[6] = {"l_hh", "l_ha", "l_ah", "l_aa", "l_wh", "l_wa"};

std::array<cplx, 6> as_array(const bladerow::AeroCoefficients& c) {
  return {c.l_hh(), c.l_ha(), c.l_ah(), c.l_aa(), c.l_wh(), c.l_wa()};
}

struct Worst {
  double error = 0.0;
  std::string where;
};

class VlmVersusDefault : public ::testing::TestWithParam<double> {};

TEST_P(VlmVersusDefault, AllSixCoefficientsAgree) {
  const double sc = GetParam();
  const bool full = vlm::full_grid();
  const std::vector<double> ks =
      full ? std::vector<double>{0.05, 0.3, 0.642, 1.2, 3.0} : std::vector<double>{0.05, 3.0};
  const std::vector<double> xis =
      full ? std::vector<double>{0.0, 34.4, 60.0} : std::vector<double>{34.4};
  const std::vector<int> rs =
      full ? std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7} : std::vector<int>{0, 1, 4, 7};
  const std::vector<double> axes = {0.0, -0.3, 0.4};

  const auto t0 = std::chrono::steady_clock::now();
  std::array<Worst, 6> worst;
  double worst_estimate = 0.0;
  int cases = 0;
  for (double k : ks) {
    for (double xi_deg : xis) {
      const double xi = xi_deg * kPi / 180.0;
      const bladerow::CascadeGeometry geometry{sc, xi};
      for (int r : rs) {
        const double beta = 2.0 * kPi * r / 8.0;
        const vlm::VlmResult ref = vlm::vlm_coefficients(sc, xi, k, beta, axes);
        worst_estimate = std::max(worst_estimate, ref.error_estimate);
        for (std::size_t ia = 0; ia < axes.size(); ++ia) {
          const auto got = as_array(bladerow::cascade_coefficients(geometry, k, beta, axes[ia]));
          for (int q = 0; q < 6; ++q) {
            const cplx b = ref.coefficients[ia][q];
            const double e = std::abs(got[q] - b) / std::max(std::abs(b), 1e-300);
            char where[200];
            std::snprintf(where, sizeof where, "k=%g s/c=%g xi=%g deg beta=2pi*%d/8 a=%g", k, sc,
                          xi_deg, r, axes[ia]);
            EXPECT_LE(e, kTolerance) << kNames[q] << " at " << where << ": default " << got[q]
                                     << ", vortex lattice " << b;
            if (e >= worst[q].error) worst[q] = {e, where};
          }
        }
        ++cases;
      }
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "s/c = %g: %d (k, xi, beta) cases x %zu axes%s, %.1f s; lattice error estimate "
      "<= %.1e\n",
      sc, cases, axes.size(), full ? "" : " (reduced grid)", secs, worst_estimate);
  for (int q = 0; q < 6; ++q)
    std::printf("  %s worst relative difference %.2e at %s\n", kNames[q], worst[q].error,
                worst[q].where.c_str());
}

INSTANTIATE_TEST_SUITE_P(GapChord, VlmVersusDefault, ::testing::Values(0.5, 0.75, 1.0, 2.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           std::string s = "sc_" + std::to_string(info.param);
                           s = s.substr(0, s.find_last_not_of('0') + 1);
                           for (char& ch : s)
                             if (ch == '.') ch = '_';
                           if (s.back() == '_') s.pop_back();
                           return s;
                         });

// The per-r table the blade-row solvers consume agrees too (one geometry, N = 8).
TEST(VlmVersusDefaultAll, PerBladeTable) {
  const double sc = 0.75, xi = 60.0 * kPi / 180.0, k = 0.642, a = -0.3;
  const auto table = bladerow::cascade_coefficients_all({sc, xi}, k, 8, a);
  ASSERT_EQ(table.size(), 8u);
  for (int r = 0; r < 8; ++r) {
    const vlm::VlmResult ref = vlm::vlm_coefficients(sc, xi, k, 2.0 * kPi * r / 8.0, {a});
    const auto got = as_array(table[r]);
    for (int q = 0; q < 6; ++q)
      EXPECT_LE(std::abs(got[q] - ref.coefficients[0][q]) / std::abs(ref.coefficients[0][q]),
                kTolerance)
          << kNames[q] << " r " << r;
  }
}

}  // namespace
