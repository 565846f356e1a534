#pragma once
// Reading a user's per-r coefficient table (CFD, experiment, another theory) from CSV.
//
// Format: one header row naming the columns, then one row per r (any order, each r in
// 0 .. N-1 exactly once; N = number of data rows). Required columns (any order):
//   r, l_hh_re, l_hh_im, l_ha_re, l_ha_im, l_ah_re, l_ah_im, l_aa_re, l_aa_im,
//   l_wh_re, l_wh_im, l_wa_re, l_wa_im
// Optional: beta_deg (checked against 360 r / N to 1e-6 deg). Other columns are an error
// (likely typos). Blank lines and lines starting with '#' are skipped. This is exactly the
// output of `bladerow aero --blades N`, so such output can be read back.
// The coefficients mean what aero/coefficients.hpp says (eq. (8)-(9)), at one k, about
// elastic axis `elastic_axis`.
#include <istream>
#include <string>

#include "bladerow/solvers/aero_table.hpp"

namespace bladerow {

/// Parses CSV text from `in`; errors (std::invalid_argument) name `source`, the line and the
/// column, e.g. "table.csv:4: column l_hh_im: 'x1' is not a number".
AeroTable read_aero_table_csv(std::istream& in, double elastic_axis,
                              const std::string& source = "<stream>");

/// Opens `path` (std::invalid_argument if it cannot be read) and parses it.
AeroTable read_aero_table_csv_file(const std::string& path, double elastic_axis);

}  // namespace bladerow
