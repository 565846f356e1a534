// Reading a user coefficient table: round trip through text, the aero CLI's format, and every
// kind of malformed input.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "bladerow/solvers/aero_table_csv.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

std::string to_csv(const AeroTable& t, bool with_beta, bool reversed = false) {
  std::ostringstream os;
  os.precision(17);
  os << "# written by the test\n";
  os << "r," << (with_beta ? "beta_deg," : "")
     << "l_hh_re,l_hh_im,l_ha_re,l_ha_im,l_ah_re,l_ah_im,l_aa_re,l_aa_im,"
        "l_wh_re,l_wh_im,l_wa_re,l_wa_im\n";
  const int n = t.size();
  for (int i = 0; i < n; ++i) {
    const int r = reversed ? n - 1 - i : i;
    const AeroCoefficients& c = t.per_r[r];
    os << r << ",";
    if (with_beta) os << 360.0 * r / n << ",";
    const std::complex<double> v[6] = {c.l_hh(), c.l_ha(), c.l_ah(), c.l_aa(), c.l_wh(), c.l_wa()};
    for (int k = 0; k < 6; ++k) os << v[k].real() << "," << v[k].imag() << (k < 5 ? "," : "\n");
    if (i == 1) os << "\n";  // a blank line is skipped
  }
  return os.str();
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    read_aero_table_csv(in, 0.0, "t.csv");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(AeroTableCsv, RoundTripsExactly) {
  const AeroTable t = test::random_table(7, 9, 0.25);
  for (bool beta : {false, true}) {
    for (bool reversed : {false, true}) {
      std::istringstream in(to_csv(t, beta, reversed));
      const AeroTable back = read_aero_table_csv(in, 0.25);
      ASSERT_EQ(back.size(), 7);
      EXPECT_EQ(back.elastic_axis, 0.25);
      for (int r = 0; r < 7; ++r) {
        EXPECT_EQ(back.per_r[r].motion, t.per_r[r].motion);
        EXPECT_EQ(back.per_r[r].wake, t.per_r[r].wake);
      }
    }
  }
}

TEST(AeroTableCsv, FileTableDrivesTheSolvers) {
  const AeroTable t = test::random_table(5, 4);
  const std::string path = ::testing::TempDir() + "bladerow_table.csv";
  {
    std::ofstream out(path);
    out << to_csv(t, true);
  }
  const AeroTable back = read_aero_table_csv_file(path, 0.0);
  std::remove(path.c_str());
  const BladeRow row = test::random_mistuned_row(5, DofModel::Coupled, 2, false);
  EXPECT_EQ(test::eigenvalues(eigen_e_matrix(row, back)),
            test::eigenvalues(eigen_e_matrix(row, t)));
  EXPECT_THROW(read_aero_table_csv_file(path + ".missing", 0.0), std::invalid_argument);
}

TEST(AeroTableCsv, ClearErrors) {
  const std::string header =
      "# comment\nr,beta_deg,l_hh_re,l_hh_im,l_ha_re,l_ha_im,l_ah_re,l_ah_im,l_aa_re,l_aa_im,"
      "l_wh_re,l_wh_im,l_wa_re,l_wa_im\n";
  struct Case {
    std::string text;
    std::string fragment;
  };
  const Case cases[] = {
      {"", "no header"},
      {header, "no data rows"},
      {"r,l_hh_re\n0,1\n", "missing column 'l_hh_im'"},
      {"r,l_hh_re,l_hh_im,l_ha_re,l_ha_im,l_ah_re,l_ah_im,l_aa_re,l_aa_im,l_wh_re,l_wh_im,"
       "l_wa_re,l_wa_imm\n",
       "unknown column 'l_wa_imm'"},
      {header + "0,0,1,2,3,4,5,6,7,8,9,10,11,abc\n",
       "t.csv:3: column l_wa_im: 'abc' is not a number"},
      {header + "0,0,1,2,3,4,5,6,7,8,9,10,11\n", "expected 14 fields, got 13"},
      {header + "0,0,1,2,3,4,5,6,7,8,9,10,11,nan\n", "not finite"},
      {header + "0,0,1,2,3,4,5,6,7,8,9,10,11,12\n0,180,1,2,3,4,5,6,7,8,9,10,11,12\n",
       "r = 0 repeated"},
      {header + "0,0,1,2,3,4,5,6,7,8,9,10,11,12\n2,180,1,2,3,4,5,6,7,8,9,10,11,12\n",
       "r = 2 out of range"},
      {header + "0,0,1,2,3,4,5,6,7,8,9,10,11,12\n1,90,1,2,3,4,5,6,7,8,9,10,11,12\n",
       "beta_deg = 90 does not match 360 r / N = 180"},
      {header + "1.5,0,1,2,3,4,5,6,7,8,9,10,11,12\n", "is not an integer"},
  };
  for (const Case& c : cases) {
    const std::string what = error_of(c.text);
    EXPECT_NE(what.find(c.fragment), std::string::npos) << "got: '" << what << "' for:\n" << c.text;
  }
}

}  // namespace
}  // namespace bladerow
