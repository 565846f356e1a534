#include "bladerow/structure/random_normal.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bladerow {

namespace {
constexpr std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

std::uint64_t splitmix64_next(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Xoshiro256StarStar::Xoshiro256StarStar(std::uint64_t seed) {
  std::uint64_t state = seed;
  for (auto& word : s_) word = splitmix64_next(state);
}

std::uint64_t Xoshiro256StarStar::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Xoshiro256StarStar::uniform() {
  // (bits >> 11) in [0, 2^53 - 1]; + 1 and * 2^-53 gives (0, 1], so log(u) is finite.
  return static_cast<double>((next() >> 11) + 1) * 0x1.0p-53;
}

std::vector<double> standard_normal_sequence(std::uint64_t seed, int count) {
  if (count < 0) {
    throw std::invalid_argument("standard_normal_sequence: count must be >= 0 (got " +
                                std::to_string(count) + ")");
  }
  Xoshiro256StarStar generator(seed);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(count));
  while (static_cast<int>(out.size()) < count) {
    const double u1 = generator.uniform();
    const double u2 = generator.uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    out.push_back(radius * std::cos(kTwoPi * u2));
    if (static_cast<int>(out.size()) < count) out.push_back(radius * std::sin(kTwoPi * u2));
  }
  return out;
}

}  // namespace bladerow
