#pragma once
// A fixed, documented pseudo-random generator, so that a seeded random mistuning pattern is
// the same on every platform and compiler (std::normal_distribution's output is
// implementation-defined, so it is not used).
//
// Algorithm (written here from the published descriptions; reproduce it in any language):
//  1. Seeding: splitmix64 (Steele, Lea & Flood 2014). With a 64-bit state x:
//       x += 0x9E3779B97F4A7C15;  z = x;
//       z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9;
//       z = (z ^ (z >> 27)) * 0x94D049BB133111EB;
//       return z ^ (z >> 31);                      (all arithmetic modulo 2^64)
//     The four xoshiro words are the first four splitmix64 outputs from x = seed.
//  2. Bits: xoshiro256** 1.0 (Blackman & Vigna 2018): with words s0..s3,
//       result = rotl(s1 * 5, 7) * 9;  t = s1 << 17;
//       s2 ^= s0; s3 ^= s1; s1 ^= s2; s0 ^= s3; s2 ^= t; s3 = rotl(s3, 45).
//  3. Uniform in (0, 1]: u = ((bits >> 11) + 1) * 2^-53 (exact in double).
//  4. Normal: Box-Muller on consecutive uniforms (u1, u2):
//       z1 = sqrt(-2 ln u1) cos(2 pi u2),  z2 = sqrt(-2 ln u1) sin(2 pi u2),
//     emitted in the order z1, z2, z1', z2', ...
// Steps 1-3 are bit-exact everywhere; step 4 is as exact as the platform's log/cos/sin
// (correctly rounded to within an ulp or so on glibc, which is what the tests assume).
#include <array>
#include <cstdint>
#include <vector>

namespace bladerow {

/// splitmix64: advances `state` and returns the next output (step 1 above).
std::uint64_t splitmix64_next(std::uint64_t& state);

/// xoshiro256** seeded by splitmix64 (steps 1-3 above).
class Xoshiro256StarStar {
 public:
  explicit Xoshiro256StarStar(std::uint64_t seed);
  /// Next 64 random bits.
  std::uint64_t next();
  /// Uniform in (0, 1], 53 random bits.
  double uniform();

 private:
  std::array<std::uint64_t, 4> s_;
};

/// `count` >= 0 standard normal deviates from `seed` (step 4 above).
std::vector<double> standard_normal_sequence(std::uint64_t seed, int count);

}  // namespace bladerow
