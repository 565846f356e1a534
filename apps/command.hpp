#pragma once
// The subcommands of the `bladerow` tool. A new command is one new file cmd_<name>.cpp that
// defines `int run_<name>(const std::vector<std::string>&, std::ostream&)`, plus one line in
// commands.cpp. main() handles dispatch, --version, the top-level --help and the exit codes.
#include <ostream>
#include <string>
#include <vector>

namespace bladerow::cli {

/// Exit statuses of the tool.
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,  ///< the computation failed (std::exception other than misuse)
  kExitUsage = 2,    ///< bad command line or inadmissible input (UsageError, invalid_argument)
};

/// `args` are the arguments after the command name; results go to `out` (stdout).
/// A command writes to `out` only once it has succeeded, and reports misuse by throwing
/// UsageError (args.hpp) or std::invalid_argument.
using CommandFn = int (*)(const std::vector<std::string>& args, std::ostream& out);

struct Command {
  const char* name;
  const char* summary;  ///< one line, for `bladerow --help`
  CommandFn run;
};

/// Every command, in the order `bladerow --help` lists them.
const std::vector<Command>& commands();

int run_aero(const std::vector<std::string>& args, std::ostream& out);
int run_run(const std::vector<std::string>& args, std::ostream& out);
int run_validate(const std::vector<std::string>& args, std::ostream& out);
int run_plot(const std::vector<std::string>& args, std::ostream& out);

}  // namespace bladerow::cli
