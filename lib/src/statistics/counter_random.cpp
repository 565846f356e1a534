#include "bladerow/statistics/counter_random.hpp"

#include <cmath>

#include "bladerow/structure/random_normal.hpp"

namespace bladerow {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

std::uint64_t counter_mix(std::uint64_t x) {
  // splitmix64_next adds the increment to its state, then applies the output function.
  return splitmix64_next(x);
}

std::uint64_t sample_seed(std::uint64_t seed, std::uint64_t sample) {
  return counter_mix(counter_mix(seed) ^ sample);
}

std::uint64_t counter_bits(const CounterKey& key) {
  std::uint64_t h = counter_mix(key.sample_seed ^ key.blade);
  h = counter_mix(h ^ key.property);
  return counter_mix(h ^ key.draw);
}

double counter_uniform(const CounterKey& key) {
  return static_cast<double>((counter_bits(key) >> 11) + 1) * 0x1.0p-53;
}

double counter_normal(const CounterKey& key) {
  CounterKey k = key;
  k.draw = 2 * key.draw;
  const double u1 = counter_uniform(k);
  k.draw = 2 * key.draw + 1;
  const double u2 = counter_uniform(k);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

}  // namespace bladerow
