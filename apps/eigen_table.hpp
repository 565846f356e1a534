#pragma once
// eigenvalues.csv, written by [modes] (mode = rank, least stable first) and by [rootlocus]
// (mode = tracked branch):  k,mode,gamma_re,gamma_im,mu_bar,nu_bar,dominant_r
#include <complex>
#include <string>
#include <vector>

#include "bladerow/solvers/complex_frequency.hpp"
#include "csv_writer.hpp"
#include "json_writer.hpp"

namespace bladerow::cli {

const std::vector<std::string>& eigen_table_columns();
/// One row of eigenvalues.csv.
void add_eigen_row(CsvWriter& csv, double k, int mode, std::complex<double> gamma,
                   const ComplexFrequency& frequency, int dominant_r);
/// Its entry in results.json's "tables".
void describe_eigen_table(JsonWriter& j);

}  // namespace bladerow::cli
