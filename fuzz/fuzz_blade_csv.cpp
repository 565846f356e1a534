// libFuzzer target: the per-blade CSV reader (apps/blade_csv.cpp) of an explicit mistuning's
// `file`. The first input byte chooses N (2 .. 17) and whether one named column is read
// (`column = "omega_alpha"` as `zeta_h`); the rest is the file.
//
// Contract checked: a table with N rows of finite values per column read, or one problem
// `PATH:LINE: ...`; never an exception, crash, leak or sanitizer report.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "blade_csv.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int blades = 2 + (data[0] & 15);
  const bool one_column = (data[0] & 16) != 0;
  const std::string path = bladerow::fuzz::scratch().write("blades.csv", data + 1, size - 1);
  bladerow::cli::BladeCsvRequest request;
  request.path = path;
  request.blades = blades;
  if (one_column) {
    request.only_column = "omega_alpha";
    request.only_field = bladerow::BladeField::ZetaH;
  }
  std::string problem;
  const auto columns = bladerow::cli::read_blade_csv(request, problem);
  if (!columns) {
    if (problem.rfind(path + ":", 0) != 0) std::abort();
    return 0;
  }
  if (columns->empty()) std::abort();
  for (const auto& column : *columns) {
    if (static_cast<int>(column.second.size()) != blades) std::abort();
    for (const double v : column.second)
      if (!std::isfinite(v)) std::abort();
  }
  return 0;
}
