// libFuzzer target: the command line of `bladerow aero` and the library's admissible domain
// (apps/cmd_aero.cpp read_aero_request, args.cpp, lib aero/admissible_domain.cpp). The input is
// the argument list, one argument per line. The coefficients themselves are not computed (a
// call may take up to ~0.4 s inside the domain); tests/cli/test_cli_property.cpp runs the tool.
//
// Contract checked: a request inside the domain (every check_aero_domain field passes, the
// lowest admissible k is finite and <= k), or a UsageError; nothing else.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "aero_request.hpp"
#include "args.hpp"
#include "bladerow/aero/admissible_domain.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args(1);
  for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
    if (data[i] == '\n')
      args.emplace_back();
    else
      args.back() += static_cast<char>(data[i]);
  }
  try {
    const bladerow::cli::AeroRequest q = bladerow::cli::read_aero_request(args);
    if (q.help) return 0;
    if (!bladerow::check_aero_domain(q.geometry, q.k, q.axis, q.options)) std::abort();
    const double lowest = bladerow::lowest_admissible_k(q.geometry, q.options);
    if (!(lowest <= q.k)) std::abort();
  } catch (const bladerow::cli::UsageError&) {
  }
  return 0;
}
