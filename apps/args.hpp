#pragma once
// A tiny command-line parser for the bladerow subcommands: long options that take one value
// (`--k 0.5` or `--k=0.5`), plus `--help` / `-h`. No positional arguments.
//
// Misuse (unknown or repeated option, missing value, non-numeric or non-finite number) throws
// UsageError with a message that names the option and the value as typed; main() prints it on
// stderr and exits with kExitUsage, so nothing reaches stdout.
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bladerow::cli {

/// A command line the program cannot run: exit status kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ArgParser {
 public:
  /// `command` is the full name used in messages and help, e.g. "bladerow aero".
  ArgParser(std::string command, std::string summary);

  /// Declares `--name VALUE`. `metavar` names the value in the help ("S", "DEG").
  /// `required` only changes the help text; commands check presence with has() or get them
  /// with a getter, which throws UsageError when the option is missing.
  ArgParser& option(std::string name, std::string metavar, std::string help, bool required = true);

  /// Reads the arguments after the command name. If `--help` or `-h` occurs anywhere, only
  /// help_requested() is set and nothing else is checked.
  void parse(const std::vector<std::string>& args);

  bool help_requested() const { return help_requested_; }
  bool has(const std::string& name) const { return values_.count(name) != 0; }

  /// The value as typed; throws UsageError if the option was not given.
  const std::string& text(const std::string& name) const;
  /// A finite double (strtod syntax, the whole value must parse).
  double real(const std::string& name) const;
  /// An integer in [lo, hi].
  long integer(const std::string& name, long lo, long hi) const;

  /// Throws UsageError "<command>: invalid value 'V' for --name: <why>" unless ok.
  void require(bool ok, const std::string& name, const std::string& why) const;

  void print_help(std::ostream& out) const;
  const std::string& command() const { return command_; }

 private:
  struct Option {
    std::string name, metavar, help;
    bool required;
  };
  const Option* find(const std::string& name) const;
  [[noreturn]] void fail(const std::string& message) const;

  std::string command_, summary_;
  std::vector<Option> options_;
  std::map<std::string, std::string> values_;
  bool help_requested_ = false;
};

}  // namespace bladerow::cli
