// Misuse is an error with a message that names the quantity.
#include <gtest/gtest.h>

#include <string>

#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/formulation.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

#define EXPECT_MESSAGE(call, fragment)                                          \
  do {                                                                          \
    const std::string what_ = message_of([&] { (void)(call); });                \
    EXPECT_NE(what_.find(fragment), std::string::npos) << "message: " << what_; \
  } while (0)

TEST(BadInput, RowAndTableMismatchAndInvalidRows) {
  const BladeRow row = make_tuned_row(4, test::nominal_blade(), DofModel::Coupled);
  const AeroTable table = test::random_table(5, 1);
  EXPECT_MESSAGE(eigen_e_matrix(row, table),
                 "the aerodynamic table has 5 entries but the row has N = 4");
  EXPECT_MESSAGE(eigen_physical(row, table), "N = 4");
  EXPECT_MESSAGE(eigen_tuned(row, table), "N = 4");

  BladeRow bad = row;
  bad.blades[1].mu = 0.0;
  EXPECT_MESSAGE(eigen_e_matrix(bad, test::random_table(4, 1)),
                 "blade 1: BladeProperties: mu must be finite and > 0 (got 0)");
  bad = row;
  bad.blades[3].omega_alpha = NAN;
  EXPECT_MESSAGE(eigen_physical(bad, test::random_table(4, 1)), "omega_alpha");
  bad = row;
  bad.blades.resize(1);
  EXPECT_MESSAGE(eigen_e_matrix(bad, test::random_table(1, 1)), "N must be >= 2");
  bad = row;
  bad.omega0 = -1.0;
  EXPECT_MESSAGE(eigen_e_matrix(bad, test::random_table(4, 1)), "omega0");
}

TEST(BadInput, ExcitationAndFrequency) {
  const BladeRow row = make_tuned_row(4, test::nominal_blade(), DofModel::Coupled);
  const AeroTable table = test::random_table(4, 1);
  EXPECT_MESSAGE(response_e_matrix(row, table, {4, 1.0}, 1.0),
                 "engine order R must satisfy 0 <= R < N = 4 (got 4");
  EXPECT_MESSAGE(response_physical(row, table, {-1, 1.0}, 1.0), "engine order");
  EXPECT_MESSAGE(response_tuned(row, table, {7, 1.0}, 1.0), "engine order");
  EXPECT_MESSAGE(response_e_matrix(row, table, {1, 1.0}, 0.0),
                 "omega_ratio must be finite and > 0");
  EXPECT_MESSAGE(response_e_matrix(row, table, {1, 1.0}, NAN), "omega_ratio");
  EXPECT_MESSAGE(response_physical(row, table, {1, test::cd(NAN, 0)}, 1.0), "wake amplitude");
}

TEST(BadInput, EnumNames) {
  EXPECT_EQ(FormulationFromString(ToString(Formulation::Physical)), Formulation::Physical);
  EXPECT_EQ(FormulationFromString("e-matrix"), Formulation::EMatrix);
  EXPECT_MESSAGE(FormulationFromString("fft"), "e-matrix or physical (got 'fft')");
}

}  // namespace
}  // namespace bladerow
