#pragma once
// Rows of the arrangement tests: "measured" NASA Rotor 12 blades (tests/support/rotor12.hpp:
// mu 258.5, r_alpha 0.5774, a 0, omega_h/omega0 0.357, s/c 0.534, stagger 55.6 deg) with
// omega_alpha scattered by sigma (relative, normal) and mu by sigma_mu, drawn by the library's
// counter-based generator (reproducible), and Whitehead's aerodynamics.
#include <utility>
#include <vector>

#include "bladerow/bladerow.hpp"
#include "bladerow/statistics/counter_random.hpp"
#include "support/rotor12.hpp"

namespace bladerow::arrangement_test {

/// The flutter condition of the paper's fig. 6 (Rotor 12, tuned flutter near k = 0.642).
constexpr double kFlutterK = 0.642;

inline BladeRow measured_row(int n, DofModel dof, double sigma, double sigma_mu, std::uint64_t seed,
                             double zeta = 0.0) {
  BladeRow row =
      make_tuned_row(n, test::rotor12::blade(0.0, test::rotor12::kOmegaHRatio, zeta), dof);
  const std::uint64_t s = sample_seed(seed, 0);
  for (int i = 0; i < n; ++i) {
    const auto b = static_cast<std::uint64_t>(i);
    row.blades[static_cast<std::size_t>(i)].omega_alpha *=
        1.0 + sigma * counter_normal({s, b, 0, 0});
    row.blades[static_cast<std::size_t>(i)].mu *= 1.0 + sigma_mu * counter_normal({s, b, 1, 0});
  }
  return row;
}

inline Problem measured_problem(int n, DofModel dof, double sigma, double sigma_mu,
                                std::uint64_t seed, double zeta = 0.0) {
  return Problem(measured_row(n, dof, sigma, sigma_mu, seed, zeta),
                 AeroSource::whitehead(test::rotor12::geometry()));
}

/// `row` with the blades of slots a and b exchanged.
inline BladeRow swapped(const BladeRow& row, int a, int b) {
  BladeRow r = row;
  std::swap(r.blades[static_cast<std::size_t>(a)], r.blades[static_cast<std::size_t>(b)]);
  return r;
}

/// Is `order` a permutation of 0 .. n-1?
inline bool is_permutation_of_n(const std::vector<int>& order) {
  std::vector<char> seen(order.size(), 0);
  for (int b : order) {
    if (b < 0 || b >= static_cast<int>(order.size()) || seen[static_cast<std::size_t>(b)]) {
      return false;
    }
    seen[static_cast<std::size_t>(b)] = 1;
  }
  return true;
}

}  // namespace bladerow::arrangement_test
