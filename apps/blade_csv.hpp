#pragma once
// Per-blade tables in CSV (an explicit mistuning's `file`, docs/app.md "Case files"):
//
//   blade,omega_alpha,zeta_alpha     <- header: optional `blade`, then blade-property columns
//   0,1.005,0.002                    <- one data row per blade (any order with a blade column)
//
// Blank lines and lines starting with '#' are skipped; cells are trimmed of blanks.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bladerow/structure/blade_field.hpp"

namespace bladerow::cli {

/// The blade-property names: the [blade] keys, `property` values and CSV column names.
const std::vector<std::string>& blade_field_names();

/// (field, one value per blade) for every column read.
using BladeColumns = std::vector<std::pair<BladeField, std::vector<double>>>;

/// What to read from a blade table.
struct BladeCsvRequest {
  std::string path;         ///< the file (as messages name it)
  int blades = 0;           ///< N: exactly one data row per blade
  std::string only_column;  ///< non-empty: read this column alone (other columns ignored) ...
  BladeField only_field = BladeField::OmegaAlpha;  ///< ... as this property
};

/// Reads the table, or sets `problem` to the first thing wrong with it, as
/// `PATH:LINE: what is wrong` (e.g. `blades.csv:3: column omega_alpha: '1.o1' is not a number`).
std::optional<BladeColumns> read_blade_csv(const BladeCsvRequest& request, std::string& problem);

}  // namespace bladerow::cli
