#include "command.hpp"

namespace bladerow::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"aero", "unsteady cascade coefficients (Whitehead) as CSV, one row per beta", run_aero},
  };
  return list;
}

}  // namespace bladerow::cli
