// The counter-based generator (statistics/counter_random.hpp) against an independent
// transcription of its header's algorithm, and the properties the studies rely on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>

#include "bladerow/statistics/counter_random.hpp"

namespace bladerow {
namespace {

// The header's step 1, written out again here.
std::uint64_t mix_reference(std::uint64_t x) {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

TEST(CounterRandom, FollowsTheStatedAlgorithm) {
  // splitmix64 from state 0: the published first output 0xE220A8397B1DCDAF.
  EXPECT_EQ(counter_mix(0), 0xE220A8397B1DCDAFULL);
  for (std::uint64_t seed : {0ULL, 1ULL, 2026ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    for (std::uint64_t i : {0ULL, 1ULL, 9999ULL}) {
      const std::uint64_t s = sample_seed(seed, i);
      EXPECT_EQ(s, mix_reference(mix_reference(seed) ^ i));
      const CounterKey key{s, 3, 1, 5};
      const std::uint64_t h = mix_reference(mix_reference(mix_reference(s ^ 3) ^ 1) ^ 5);
      EXPECT_EQ(counter_bits(key), h);
      EXPECT_EQ(counter_uniform(key), static_cast<double>((h >> 11) + 1) * 0x1.0p-53);
    }
  }
}

TEST(CounterRandom, DistinctKeysGiveDistinctBitsAndUniformsInRange) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t sample = 0; sample < 20; ++sample) {
    for (std::uint64_t blade = 0; blade < 20; ++blade) {
      for (std::uint64_t p = 0; p < 3; ++p) {
        const CounterKey key{sample_seed(7, sample), blade, p, 0};
        EXPECT_TRUE(seen.insert(counter_bits(key)).second);
        const double u = counter_uniform(key);
        EXPECT_GT(u, 0.0);
        EXPECT_LE(u, 1.0);
      }
    }
  }
}

TEST(CounterRandom, NormalIsBoxMullerOfTheTwoDraws) {
  const CounterKey key{sample_seed(11, 4), 2, 0, 3};
  CounterKey a = key, b = key;
  a.draw = 6;
  b.draw = 7;
  const double expected = std::sqrt(-2.0 * std::log(counter_uniform(a))) *
                          std::cos(6.283185307179586476925286766559 * counter_uniform(b));
  EXPECT_EQ(counter_normal(key), expected);
}

}  // namespace
}  // namespace bladerow
