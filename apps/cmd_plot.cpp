// bladerow plot DIR [-o FIGDIR]: PNG figures of a result directory, by scripts/plot_results.py
// run with Debian's matplotlib (/usr/bin/python3). The script is found at $BLADEROW_PLOT_SCRIPT,
// else next to the installed tool (../share/bladerow/plot_results.py), else in the source tree
// the tool was built from.
//
// Exit status: 0 the figures are written; 1 a plot failed (matplotlib, a write error) or the
// interpreter died; 2 bad input, one line on stderr and nothing plotted: DIR not a result
// directory (no, unreadable or damaged results.json), a damaged table (truncated, not
// numbers), an output folder that cannot be made (a path through a file), an interpreter
// (--python) that is not an executable file or cannot be started. The C++ side checks what it
// can before starting Python; plot_results.py reports the rest in one line (no traceback)
// with the same statuses.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include "args.hpp"
#include "command.hpp"
#include "positional_args.hpp"

#ifndef BLADEROW_SOURCE_PLOT_SCRIPT
#define BLADEROW_SOURCE_PLOT_SCRIPT ""
#endif

namespace bladerow::cli {
namespace {

namespace fs = std::filesystem;

std::string find_script() {
  if (const char* env = std::getenv("BLADEROW_PLOT_SCRIPT"); env && *env) return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed =
        self.parent_path().parent_path() / "share" / "bladerow" / "plot_results.py";
    if (fs::exists(installed)) return installed.string();
  }
  return BLADEROW_SOURCE_PLOT_SCRIPT;
}

// results.json exists, is readable and looks like a bladerow result (a JSON object with the
// format tag, complete to its closing brace); plot_results.py parses it fully.
void check_results(const std::string& dir) {
  const fs::path json = fs::path(dir) / "results.json";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UsageError("bladerow plot: " + dir + " is not a result directory (" +
                     (fs::exists(dir, ec) ? "not a directory" : "no such directory") + ")");
  if (!fs::exists(json, ec))
    throw UsageError("bladerow plot: " + dir + " is not a result directory (no results.json)");
  if (!fs::is_regular_file(json, ec))
    throw UsageError("bladerow plot: " + json.string() + " is not a file");
  std::ifstream in(json, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!in.good() && !in.eof()) throw UsageError("bladerow plot: cannot read " + json.string());
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const std::size_t last = text.find_last_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{' || text[last] != '}' ||
      text.find("\"bladerow-results\"") == std::string::npos) {
    throw UsageError("bladerow plot: " + json.string() + " is damaged or not a bladerow result (" +
                     (text.empty() ? std::string("empty") : "truncated or another format") + ")");
  }
}

// Every existing part of the output path is a directory (else: "inside a file").
void check_output(const std::string& figdir) {
  std::error_code ec;
  for (fs::path d = fs::path(figdir); !d.empty(); d = d.parent_path()) {
    if (fs::exists(d, ec)) {
      if (!fs::is_directory(d, ec))
        throw UsageError("bladerow plot: -o " + figdir + ": " + d.string() +
                         " exists and is not a directory");
      break;
    }
    if (d == d.parent_path()) break;
  }
}

}  // namespace

int run_plot(const std::vector<std::string>& args, std::ostream& out) {
  PositionalArgs p("bladerow plot", "bladerow plot DIR [-o FIGDIR] [--python PYTHON]",
                   "Makes PNG figures from a `bladerow run` result directory: root loci in the\n"
                   "(mu_bar, nu_bar) plane, mode shapes and their interblade-phase-angle spectra,\n"
                   "flutter speed against the swept parameter, forced response per blade with the\n"
                   "tuned curve. Default FIGDIR: DIR/figures.\n"
                   "Exit status: 0 figures written; 1 a plot failed; 2 bad input (DIR not a\n"
                   "result directory or damaged: results.json, a table; FIGDIR not creatable;\n"
                   "--python not an executable), one line on stderr.");
  p.option("--output", "-o", "FIGDIR", "where the PNGs go")
      .option("--python", "", "PYTHON",
              "interpreter path (default /usr/bin/python3; not an executable file: exit 2)")
      .positionals(1, {"DIR"});
  p.parse(args);
  if (p.help_requested()) {
    p.print_help(out);
    return kExitOk;
  }
  const std::string dir = p.positional().front();
  check_results(dir);
  if (p.has("--output")) check_output(p.value("--output"));
  const std::string script = find_script();
  if (script.empty() || !fs::exists(script))
    throw std::runtime_error("plot_results.py not found (set BLADEROW_PLOT_SCRIPT)");
  const std::string python = p.has("--python") ? p.value("--python") : "/usr/bin/python3";
  std::error_code ec;
  if (python.find('/') == std::string::npos)
    throw UsageError("bladerow plot: --python " + python +
                     ": give the interpreter's path (e.g. /usr/bin/python3)");
  if (!fs::is_regular_file(python, ec) || access(python.c_str(), X_OK) != 0)
    throw UsageError("bladerow plot: --python " + python + ": not an executable file");
  std::vector<std::string> argv = {python, script, dir};
  if (p.has("--output")) argv.insert(argv.end(), {"-o", p.value("--output")});
  out.flush();
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + python + ": " + std::strerror(errno));
  if (pid == 0) {
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    execv(python.c_str(), cargv.data());
    const std::string line =
        "bladerow plot: --python " + python + ": cannot run it: " + std::strerror(errno) + "\n";
    (void)!write(2, line.data(), line.size());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status)) {
    std::cerr << "bladerow plot: " << python << " ended by signal " << WTERMSIG(status) << "\n";
    return kExitFailure;
  }
  switch (WEXITSTATUS(status)) {
    case 0:
      return kExitOk;
    case 2:
    case 127:  // the interpreter could not be started (reported by the child)
      return kExitUsage;
    default:
      return kExitFailure;
  }
}

}  // namespace bladerow::cli
