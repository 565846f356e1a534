#pragma once
// Shared by the Rotor-12 paper tests (test_rotor12_paper.cpp: figures 4, 5, 7-9;
// test_rotor12_response.cpp: figure 13, Whitehead's bound, the example tables): the cached
// Whitehead table of a case, the alternating mistuning, the report line and the phase angle.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <string>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "rotor12_case.hpp"
#include "test_models.hpp"

namespace bladerow::rotor12_paper {

using test::CaseInputs;
inline constexpr int kN = 56;

/// Whitehead coefficients for the case's geometry and k (cached: one table per file).
inline const AeroTable& table_of(const CaseInputs& in) {
  static std::map<double, AeroTable> cache;
  const double k = in.number("k");
  auto it = cache.find(k);
  if (it == cache.end()) {
    AeroTable t;
    t.elastic_axis = in.number("a");
    t.per_r = cascade_coefficients_all(in.geometry(), k, in.integer("blades"), t.elastic_axis);
    it = cache.emplace(k, std::move(t)).first;
  }
  return it->second;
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
