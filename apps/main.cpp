// bladerow: command-line front end of the library.
//   bladerow --version | --help | <command> [options]      (bladerow <command> --help)
// Exit status: 0 success, 1 failed computation, 2 bad command line (see command.hpp).
// A command's output that cannot be written (stdout on a full disk, /dev/full, a closed pipe
// reader's EIO) is a failure: stdout is flushed and checked before the status is returned, and
// the loss is reported in one line on stderr with exit status 1.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis_statistics.hpp"
#include "args.hpp"
#include "bladerow/statistics/study_mpi.hpp"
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

// kExitFailure, with one line on stderr, if what the command wrote to stdout did not all get
// out (the C++ stream and the C stdio buffer, which the plot command flushes before forking).
int check_stdout(int status) {
  errno = 0;
  std::cout.flush();
  const bool stream_ok = static_cast<bool>(std::cout);
  const bool stdio_ok = std::fflush(stdout) == 0 && !std::ferror(stdout);
  if (stream_ok && stdio_ok) return status;
  const int err = errno;
  std::cerr << "bladerow: error writing to standard output"
            << (err != 0 ? std::string(": ") + std::strerror(err) : std::string())
            << " (the output is incomplete)\n";
  return status == bladerow::cli::kExitOk ? bladerow::cli::kExitFailure : status;
}

int main(int argc, char** argv) {
  try {
    // MPI only when started by mpirun (statistics/study_mpi.hpp): [statistics] studies split
    // their samples over the ranks, rank 0 writes (apps/analysis_statistics_mpi.cpp).
    const bladerow::MpiSession mpi(&argc, &argv);
    bladerow::cli::set_mpi_session(&mpi);
    return check_stdout(dispatch(std::vector<std::string>(argv + 1, argv + argc)));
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
