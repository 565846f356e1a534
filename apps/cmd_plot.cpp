// bladerow plot DIR [-o FIGDIR]: PNG figures of a result directory, by scripts/plot_results.py
// run with Debian's matplotlib (/usr/bin/python3). The script is found at $BLADEROW_PLOT_SCRIPT,
// else next to the installed tool (../share/bladerow/plot_results.py), else in the source tree
// the tool was built from.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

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

}  // namespace

int run_plot(const std::vector<std::string>& args, std::ostream& out) {
  PositionalArgs p("bladerow plot", "bladerow plot DIR [-o FIGDIR] [--python PYTHON]",
                   "Makes PNG figures from a `bladerow run` result directory: root loci in the\n"
                   "(mu_bar, nu_bar) plane, mode shapes and their interblade-phase-angle spectra,\n"
                   "flutter speed against the swept parameter, forced response per blade with the\n"
                   "tuned curve. Default FIGDIR: DIR/figures.");
  p.option("--output", "-o", "FIGDIR", "where the PNGs go")
      .option("--python", "", "PYTHON", "interpreter (default /usr/bin/python3)")
      .positionals(1, {"DIR"});
  p.parse(args);
  if (p.help_requested()) {
    p.print_help(out);
    return kExitOk;
  }
  const std::string dir = p.positional().front();
  if (!fs::exists(fs::path(dir) / "results.json"))
    throw UsageError("bladerow plot: " + dir + " is not a result directory (no results.json)");
  const std::string script = find_script();
  if (script.empty() || !fs::exists(script))
    throw std::runtime_error("plot_results.py not found (set BLADEROW_PLOT_SCRIPT)");
  const std::string python = p.has("--python") ? p.value("--python") : "/usr/bin/python3";
  std::vector<std::string> argv = {python, script, dir};
  if (p.has("--output")) argv.insert(argv.end(), {"-o", p.value("--output")});
  out.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + python);
  if (pid == 0) {
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    execv(python.c_str(), cargv.data());
    std::cerr << "bladerow plot: cannot run " << python << "\n";
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : kExitFailure;
}

}  // namespace bladerow::cli
