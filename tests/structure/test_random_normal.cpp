// The seeded generator against an independent implementation of the published algorithms
// (reference/random_reference.py prints the numbers below) and a statistical sanity check.
#include <gtest/gtest.h>

#include <cmath>

#include "bladerow/structure/random_normal.hpp"

namespace bladerow {
namespace {

TEST(RandomNormal, Splitmix64MatchesPublishedSequence) {
  // splitmix64 from state 0 (also the first values quoted with the algorithm's publication).
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64_next(state), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64_next(state), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(splitmix64_next(state), 0x06C45D188009454FULL);
}

TEST(RandomNormal, XoshiroMatchesIndependentImplementation) {
  Xoshiro256StarStar g(42);
  const std::uint64_t expected[] = {0x15780B2E0C2EC716ULL, 0x6104D9866D113A7EULL,
                                    0xAE17533239E499A1ULL, 0xECB8AD4703B360A1ULL,
                                    0xFDE6DC7FE2EC5E64ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(g.next(), e);
}

TEST(RandomNormal, NormalsMatchIndependentImplementation) {
  const double expected[] = {0.48134687406176596, -2.3538315345124654,  1.2324336570310888,
                             1.9343629623336294,  0.023078911007318247, 0.7160570958231193,
                             -0.06004450272784282};
  const std::vector<double> z = standard_normal_sequence(2024, 7);
  ASSERT_EQ(z.size(), 7u);
  // Bit-exact integers; log/cos/sin are correctly rounded to ~1 ulp on glibc.
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(z[i], expected[i], 4e-16 * (1.0 + std::abs(expected[i])));
}

TEST(RandomNormal, PrefixIsStableAcrossCounts) {
  const auto a = standard_normal_sequence(7, 5);
  const auto b = standard_normal_sequence(7, 6);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_TRUE(standard_normal_sequence(7, 0).empty());
  EXPECT_THROW(standard_normal_sequence(7, -1), std::invalid_argument);
}

TEST(RandomNormal, UniformRangeAndMoments) {
  Xoshiro256StarStar g(1);
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = g.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LE(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));

  const std::vector<double> z = standard_normal_sequence(99, n);
  double m1 = 0.0, m2 = 0.0, m4 = 0.0;
  for (double v : z) {
    m1 += v;
    m2 += v * v;
    m4 += v * v * v * v;
  }
  m1 /= n;
  m2 /= n;
  m4 /= n;
  // Standard errors: mean 1/sqrt(n), variance sqrt(2/n), fourth moment sqrt(96/n).
  EXPECT_NEAR(m1, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(m2, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4, 3.0, 5.0 * std::sqrt(96.0 / n));
}

}  // namespace
}  // namespace bladerow
