// libFuzzer target: the TOML case reader and the case schema (apps/case_reader.cpp,
// toml_reader.cpp, case_schema.cpp, mistuning_schema.cpp, the analyses' readers, blade_csv.cpp
// through an explicit mistuning's `file`), as `bladerow validate` runs them.
//
// Contract checked: any bytes are either a case (read_case returns) or a CaseError /
// UsageError (the tool's exit 2 with located messages); any other exception, a crash, a leak
// or a sanitizer report is a finding. Every message must start with the file's path (the
// `FILE:LINE: FIELD` form) or the CSV's path.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "case_reader.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bladerow::fuzz::scratch().write("case.toml", data, size);
  try {
    (void)bladerow::cli::read_case(path);
  } catch (const bladerow::cli::CaseError& e) {
    const std::string dir = path.substr(0, path.rfind('/') + 1);
    for (const std::string& p : e.problems())
      if (p.rfind(dir, 0) != 0) std::abort();  // a message that does not say where
  } catch (const bladerow::cli::UsageError&) {
  }
  return 0;
}
