// bladerow run CASE.toml [-o DIR]: every analysis of a case, tables and results.json in DIR.
//
// Order of events: the case is read and validated completely (nothing is written if it is
// not admissible); the output directory is checked; the results are written into a fresh
// temporary directory next to DIR (.NAME.partial-XXXXXX) and renamed to DIR only when every
// table is complete, so an interrupted or failed run never leaves a half-written result. With
// --force an existing DIR is replaced (it is renamed aside first and removed after the new
// one is in place).
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include "args.hpp"
#include "bladerow/version.hpp"
#include "case_reader.hpp"
#include "command.hpp"
#include "flutter_engine.hpp"
#include "json_writer.hpp"
#include "positional_args.hpp"
#include "progress.hpp"
#include "run_case.hpp"

namespace bladerow::cli {
namespace {

namespace fs = std::filesystem;

PositionalArgs make_parser() {
  PositionalArgs p("bladerow run", "bladerow run CASE.toml [-o DIR] [--force] [--quiet]",
                   "Runs every analysis of a case file (docs/app.md) and writes CSV tables and\n"
                   "results.json (units, the case, library version, solvers used) into DIR\n"
                   "(default: the case file's name with .out instead of .toml, next to it).\n"
                   "Cases with [[variants]] get one sub-folder per variant. The case is validated\n"
                   "completely first; nothing is written if it is not admissible (exit status 2).");
  p.option("--output", "-o", "DIR", "result directory (must not exist, unless --force)")
      .flag("--force", "-f", "replace DIR if it exists")
      .flag("--quiet", "-q", "no progress on stderr")
      .positionals(1, {"CASE.toml"});
  return p;
}

std::string default_output(const std::string& case_path) {
  fs::path p(case_path);
  if (p.extension() == ".toml") p.replace_extension("");
  return p.string() + ".out";
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string make_temp_dir(const fs::path& target) {
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fs::create_directories(parent);
  std::string templ = (parent / ("." + target.filename().string() + ".partial-XXXXXX")).string();
  if (mkdtemp(templ.data()) == nullptr)
    throw std::runtime_error("cannot create a temporary directory in " + parent.string());
  const mode_t mask = umask(0);  // mkdtemp makes 0700; the result gets the usual permissions
  umask(mask);
  chmod(templ.c_str(), 0777 & ~mask);
  return templ;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("write error on " + path);
}

void remove_quietly(const std::string& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
}

}  // namespace

int run_run(const std::vector<std::string>& args, std::ostream& out) {
  PositionalArgs p = make_parser();
  p.parse(args);
  if (p.help_requested()) {
    p.print_help(out);
    return kExitOk;
  }
  const std::string case_path = p.positional().front();
  const Case c = read_case(case_path);  // CaseError: exit 2, nothing written

  const fs::path target =
      p.has("--output") ? fs::path(p.value("--output")) : fs::path(default_output(case_path));
  const bool force = p.has("--force");
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(target, ec));
  if (exists && !force)
    throw UsageError("bladerow run: " + target.string() +
                     " already exists (use --force to replace it, or -o another directory)");
  if (exists && !fs::is_directory(target))
    throw UsageError("bladerow run: " + target.string() + " exists and is not a directory");

  install_interrupt_handlers();
  const std::string tmp = make_temp_dir(target);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    Progress progress(p.has("--quiet"), estimate_units(c));
    JsonWriter j;
    j.begin_object();
    j.value("format", "bladerow-results").value("format_version", 1);
    j.value("bladerow_version", bladerow::version());
    j.value("created_utc", now_utc());
    std::string command = "bladerow run";
    for (const std::string& a : args) command += " " + a;
    j.value("command", command);
    j.begin_object("case");
    j.value("file", fs::absolute(case_path).lexically_normal().string());
    j.value("title", c.title).value("description", c.description);
    j.value("variants", c.has_variants);
    j.value("text", c.text);
    j.end_object();
    j.begin_object("flutter_backend");
    j.value("name", FlutterEngine::backend_name())
        .value("description", FlutterEngine::backend_description());
    j.end_object();
    describe_conventions(j);
    describe_tables(j);
    j.begin_array("runs");
    for (const RunSpec& run : c.runs) {
      const std::string dir = run.name.empty() ? tmp : tmp + "/" + run.name;
      if (!run.name.empty()) fs::create_directory(dir);
      run_one(c, run, dir, progress, j);
    }
    j.end_array();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    j.value("seconds", seconds);
    j.end_object();
    write_text(tmp + "/results.json", j.str());
    progress.finish();

    // Into place.
    std::string old;
    if (exists) {
      old = make_temp_dir(target);
      fs::remove(old);
      fs::rename(target, old);
    }
    fs::rename(tmp, target);
    if (!old.empty()) remove_quietly(old);

    out << "bladerow run: " << case_path << " -> " << target.string() << " (" << c.runs.size()
        << (c.runs.size() == 1 ? " run, " : " runs, ");
    out.precision(3);
    out << seconds << " s)\n";
    return kExitOk;
  } catch (const Interrupted&) {
    remove_quietly(tmp);
    std::cerr << "\nbladerow run: interrupted; nothing written\n";
    return 130;
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
}

}  // namespace bladerow::cli
