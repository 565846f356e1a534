// eigenvalues.csv (eigen_table.hpp).
#include "eigen_table.hpp"

#include "analysis.hpp"

namespace bladerow::cli {

const std::vector<std::string>& eigen_table_columns() {
  static const std::vector<std::string> columns = {"k",      "mode",   "gamma_re",  "gamma_im",
                                                   "mu_bar", "nu_bar", "dominant_r"};
  return columns;
}

void add_eigen_row(CsvWriter& csv, double k, int mode, std::complex<double> gamma,
                   const ComplexFrequency& frequency, int dominant_r) {
  csv.add(k)
      .add(mode)
      .add(gamma.real())
      .add(gamma.imag())
      .add(frequency.mu_bar)
      .add(frequency.nu_bar)
      .add(dominant_r);
  csv.end_row();
}

void describe_eigen_table(JsonWriter& j) {
  describe_table(j, "eigenvalues.csv",
                 "every eigenvalue at every k ([modes]: mode = rank, least stable first; "
                 "[rootlocus]: mode = tracked branch)",
                 {{"k", "omega b / V"},
                  {"mode", "index"},
                  {"gamma_re", "(omega0/omega)^2"},
                  {"gamma_im", "(omega0/omega)^2"},
                  {"mu_bar", "growth rate / omega0, flutter when > 0"},
                  {"nu_bar", "frequency / omega0"},
                  {"dominant_r", "argmax_r |Y_r|, beta = 360 r / N deg"}});
}

}  // namespace bladerow::cli
