#pragma once
// Uniform deviates for the tests, from the library's fixed generator (reproducible on every
// platform).
#include <complex>
#include <cstdint>

#include "bladerow/structure/random_normal.hpp"

namespace bladerow::test {

/// Uniform deviates in [lo, hi) from the library's fixed generator (reproducible).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : g_(seed) {}
  double operator()(double lo, double hi) { return lo + (hi - lo) * (1.0 - g_.uniform()); }
  std::complex<double> complex(double scale) {
    return {(*this)(-scale, scale), (*this)(-scale, scale)};
  }

 private:
  Xoshiro256StarStar g_;
};

}  // namespace bladerow::test
