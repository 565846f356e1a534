#pragma once
// A counter-based (stateless) generator for Monte Carlo studies: every random number is a pure
// function of its key (seed, sample, blade, property, draw), so sample i of a study can be
// drawn alone, in any order, on any thread, and is the same on every platform.
//
// Algorithm (reproduce it in any language; all arithmetic modulo 2^64):
//  1. mix(x) = splitmix64's output function applied to x + 0x9E3779B97F4A7C15
//     (Steele, Lea & Flood 2014; structure/random_normal.hpp, step 1: splitmix64_next):
//       z = x + 0x9E3779B97F4A7C15;
//       z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9;
//       z = (z ^ (z >> 27)) * 0x94D049BB133111EB;
//       mix(x) = z ^ (z >> 31).
//  2. Sample seed: sample_seed(seed, sample) = mix(mix(seed) ^ sample), the 64-bit seed recorded
//     per sample (samples.csv's `seed`): every number of the sample is a function of it alone
//     (and of its counters), so that seed reproduces the sample without the study.
//  3. Key hashing: h = sample_seed; then for w in (blade, property, draw), in this order,
//     h = mix(h ^ w); bits(key) = h. Each step is a bijection of h ^ w, so keys that differ in
//     their last word never collide; keys that differ earlier collide with probability ~2^-64.
//  4. Uniform in (0, 1]: u = ((bits >> 11) + 1) * 2^-53 (exact in double).
//  5. Standard normal of draw pair j: Box-Muller on the uniforms of draws 2j and 2j + 1,
//       z = sqrt(-2 ln u_{2j}) cos(2 pi u_{2j+1})      (one normal per pair).
// Steps 1-4 are bit-exact everywhere; step 5 is as exact as the platform's log and cos (glibc:
// within an ulp). std::normal_distribution is not used (its output is implementation-defined).
#include <cstdint>

namespace bladerow {

/// Step 1: mix(x).
std::uint64_t counter_mix(std::uint64_t x);

/// Step 2: the seed of sample `sample` of a study with base seed `seed`.
std::uint64_t sample_seed(std::uint64_t seed, std::uint64_t sample);

/// Where one random number of a sample sits: the sample's seed (step 2) and three counters.
struct CounterKey {
  std::uint64_t sample_seed = 0;
  std::uint64_t blade = 0;
  std::uint64_t property = 0;
  std::uint64_t draw = 0;
};

/// Step 3: h = mix(mix(mix(sample_seed ^ blade) ^ property) ^ draw).
std::uint64_t counter_bits(const CounterKey& key);
/// Step 4 on counter_bits(key): uniform in (0, 1].
double counter_uniform(const CounterKey& key);
/// Step 5: standard normal from draws 2 key.draw and 2 key.draw + 1.
double counter_normal(const CounterKey& key);

}  // namespace bladerow
