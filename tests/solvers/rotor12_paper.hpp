#pragma once
// Shared by the Rotor-12 paper tests (test_rotor12_paper.cpp: figures 4, 5, 7-9;
// test_rotor12_response.cpp: figure 13, Whitehead's bound, the example tables): the shipped
// cases (examples/rotor12/fig*.toml, read by support/example_case.hpp), the cached Whitehead
// table of a case, the alternating mistuning, the report line and the phase angle.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "support/example_case.hpp"
#include "test_models.hpp"

namespace bladerow::rotor12_paper {

using test::ExampleCase;
inline constexpr int kN = 56;

/// examples/rotor12/<fig>.toml, e.g. example("fig04").
inline ExampleCase example(const std::string& fig) {
  return ExampleCase("rotor12/" + fig + ".toml");
}

/// The reduced frequency of the case's analysis: [modes] k, else [response] k.
inline double case_k(const ExampleCase& in) {
  return in.has("modes.k") ? in.number("modes.k") : in.number("response.k");
}

/// Whitehead coefficients for the case's geometry and k (cached: one table per k).
inline const AeroTable& table_of(const ExampleCase& in) {
  static std::map<double, AeroTable> cache;
  const double k = case_k(in);
  auto it = cache.find(k);
  if (it == cache.end()) {
    AeroTable t;
    t.elastic_axis = in.number("blade.a");
    t.per_r = cascade_coefficients_all(in.geometry(), k, in.integer("row.blades"), t.elastic_axis);
    it = cache.emplace(k, std::move(t)).first;
  }
  return it->second;
}

/// Fig. 5 (fig05.toml): its two levels (the caption's 1 %, the text's 1.5 %) and 1.25 % between.
inline std::vector<double> fig5_levels(const ExampleCase& in) {
  std::vector<double> levels = in.per_variant("mistuning.level");
  levels.insert(levels.begin() + 1, 0.0125);
  return levels;
}

/// Figs. 7-9 (fig08.toml, variant 1: omega_alpha,s = 1 + sigma z_s): sigma, and the seeds the
/// tests run (the paper shows one sample; the example runs seed 1).
inline double fig7_sigma(const ExampleCase& in) {
  return in.number("mistuning.level", 1);
}
inline std::vector<double> fig7_seeds() {
  std::vector<double> seeds;
  for (int s = 1; s <= 20; ++s) seeds.push_back(s);
  return seeds;
}

/// Fig. 13 (fig13.toml): the omega/omega0 range and the damping of each variant.
inline std::vector<double> fig13_range(const ExampleCase& in) {
  return {in.number("response.omega_min"), in.number("response.omega_max")};
}
inline std::vector<double> fig13_dampings(const ExampleCase& in) {
  return in.per_variant("blade.zeta_h");
}

inline BladeRow alternating(const BladeRow& row, double level) {
  return apply_deviations(row, BladeField::OmegaAlpha, alternating_deviations(row.size(), level));
}

inline void report(const std::string& key, double value) {
  std::cout << "[ Rotor12 ] " << key << " = " << value << "\n";
  ::testing::Test::RecordProperty(key, test::sci(value));
}

inline double max_mu(const BladeRow& row, const AeroTable& table) {
  return eigen_e_matrix(row, table).least_stable().frequency.mu_bar;
}

inline double beta_deg(int r) {
  return 360.0 * r / kN;
}

}  // namespace bladerow::rotor12_paper
