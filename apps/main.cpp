// bladerow: command-line front end of the library.
//   bladerow --version | --help | <command> [options]      (bladerow <command> --help)
// Exit status: 0 success, 1 failed computation, 2 bad command line (see command.hpp).
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "args.hpp"
#include "bladerow/version.hpp"
#include "command.hpp"

namespace {

using bladerow::cli::commands;

void print_usage(std::ostream& out) {
  out << "usage: bladerow --version | --help | <command> [options]\n\n"
         "Flutter and forced response of mistuned blade rows (Kaza & Kielb 1981).\n\n"
         "commands:\n";
  for (const auto& c : commands()) out << "  " << c.name << "  " << c.summary << "\n";
  out << "\n'bladerow <command> --help' describes the options of one command.\n";
}

int dispatch(const std::vector<std::string>& args) {
  using bladerow::cli::UsageError;
  if (args.empty()) throw UsageError("bladerow: missing command (see 'bladerow --help')");
  const std::string& first = args.front();
  if (first == "--version") {
    std::cout << "bladerow " << bladerow::version() << "\n";
    return bladerow::cli::kExitOk;
  }
  if (first == "--help" || first == "-h") {
    print_usage(std::cout);
    return bladerow::cli::kExitOk;
  }
  for (const auto& c : commands()) {
    if (first == c.name)
      return c.run(std::vector<std::string>(args.begin() + 1, args.end()), std::cout);
  }
  throw UsageError("bladerow: unknown command '" + first + "' (see 'bladerow --help')");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const bladerow::cli::UsageError& e) {
    std::cerr << e.what() << "\n";
    return bladerow::cli::kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "bladerow: invalid input: " << e.what() << "\n";
    return bladerow::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "bladerow: error: " << e.what() << "\n";
    return bladerow::cli::kExitFailure;
  }
}
