// The fast path (one LU per beta, Sherman-Morrison for the k-dependent rank-one term, the
// upstream functional as k-independent moments) against its dense twin, which assembles and
// solves the full system at every (k, beta) (aero/dense_reference.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "aero/dense_reference.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "legacy_reference.hpp"
#include "support/aero_reference.hpp"

namespace bladerow {
namespace {

using test::max_relative_difference;

// Both evaluate the same discrete problem; they differ by the order of rounding only. The
// system's condition number times a few eps: 1e-12 leaves a factor ~50 over what is measured.
constexpr double kTolerance = 1e-12;

TEST(AeroFastPath, MatchesDenseSolveOnGrid) {
  double worst = 0.0;
  for (double sc : {0.534, 1.0, 2.0, 30.0}) {
    for (double xi_deg : {0.0, 55.6, -40.0}) {
      for (double k : {0.01, 0.3, 0.642, 2.5, 12.0}) {
        for (double beta : {0.0, 0.4, M_PI, 4.9, -1.0}) {
          const CascadeGeometry g{sc, xi_deg * M_PI / 180.0};
          const double a = -0.2;
          const auto fast = cascade_coefficients(g, k, beta, a);
          const auto dense = detail::dense_cascade_coefficients(g, k, beta, a);
          const double e = max_relative_difference(fast, dense);
          worst = std::max(worst, e);
          EXPECT_LT(e, kTolerance)
              << "s/c=" << sc << " xi=" << xi_deg << " k=" << k << " beta=" << beta;
        }
      }
    }
  }
  std::printf("fast vs dense: worst relative difference %.2e\n", worst);
}

TEST(AeroFastPath, AllPhasesMatchDenseSolve) {
  const CascadeGeometry g{0.534, 55.6 * M_PI / 180.0};
  for (double k : {0.05, 0.642, 3.0}) {
    const auto table = cascade_coefficients_all(g, k, 11, 0.15, AeroOptions{24});
    for (int r = 0; r < 11; ++r) {
      const auto dense =
          detail::dense_cascade_coefficients(g, k, 2 * M_PI * r / 11, 0.15, AeroOptions{24});
      EXPECT_LT(max_relative_difference(table[r], dense), kTolerance) << "k=" << k << " r=" << r;
    }
  }
}

// The values before the fast path (legacy_reference.hpp, with its generator): the kernel
// blocks, the collocation solve and the upstream functional were all rewritten; the discrete
// problem was not, so the coefficients agree to rounding (measured worst 3.6e-14 over the 480
// generated cases, s/c 0.25 .. 1000, stagger -40 .. 80 deg, k 1e-3 .. 20).
TEST(AeroFastPath, MatchesValuesBeforeTheFastPath) {
  for (const test::LegacyCase& c : test::kLegacyCases) {
    AeroCoefficients ref;
    const double* v = c.values;
    ref.motion << std::complex<double>(v[0], v[1]), std::complex<double>(v[2], v[3]),
        std::complex<double>(v[4], v[5]), std::complex<double>(v[6], v[7]);
    ref.wake << std::complex<double>(v[8], v[9]), std::complex<double>(v[10], v[11]);
    const auto now = cascade_coefficients({c.gap_chord, c.stagger_deg * M_PI / 180.0}, c.k, c.beta,
                                          test::kLegacyAxis);
    EXPECT_LT(max_relative_difference(now, ref), kTolerance)
        << "s/c=" << c.gap_chord << " xi=" << c.stagger_deg << " k=" << c.k << " beta=" << c.beta;
  }
}

}  // namespace
}  // namespace bladerow
