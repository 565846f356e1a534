#include "command.hpp"

namespace bladerow::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"aero", "unsteady cascade coefficients (Whitehead) as CSV, one row per beta", run_aero},
      {"run", "run every analysis of a TOML case file into a result directory", run_run},
      {"validate", "check a TOML case file without running it", run_validate},
      {"plot", "PNG figures of a result directory (matplotlib)", run_plot},
  };
  return list;
}

}  // namespace bladerow::cli
