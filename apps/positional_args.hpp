#pragma once
// Command lines of the case commands (run, validate, plot): positional arguments, flags and
// options with one value (`-o DIR`, `--output DIR`, `--output=DIR`). ArgParser (args.hpp) is
// the options-only parser of `bladerow aero`; this one adds what those commands need.
// Misuse throws UsageError naming the argument.
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace bladerow::cli {

class PositionalArgs {
 public:
  PositionalArgs(std::string command, std::string usage, std::string summary);

  /// A flag (no value), e.g. "--quiet". `alias` is an optional short form ("-q").
  PositionalArgs& flag(std::string name, std::string alias, std::string help);
  /// An option with a value, e.g. "--output" with alias "-o" and metavar "DIR".
  PositionalArgs& option(std::string name, std::string alias, std::string metavar,
                         std::string help);
  /// Exactly `count` positional arguments named in `usage`.
  PositionalArgs& positionals(std::size_t count, std::vector<std::string> names);

  void parse(const std::vector<std::string>& args);

  bool help_requested() const { return help_; }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  const std::string& value(const std::string& name) const { return values_.at(name); }
  const std::vector<std::string>& positional() const { return positional_; }
  void print_help(std::ostream& out) const;

 private:
  struct Item {
    std::string name, alias, metavar, help;
    bool takes_value;
  };
  [[noreturn]] void fail(const std::string& message) const;
  const Item* find(const std::string& name) const;

  std::string command_, usage_, summary_;
  std::vector<Item> items_;
  std::size_t count_ = 0;
  std::vector<std::string> names_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace bladerow::cli
