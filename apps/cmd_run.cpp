// bladerow run CASE.toml [-o DIR]: every analysis of a case, tables and results.json in DIR.
//
// Order of events: the case is read and validated completely (nothing is written if it is
// not admissible); the output directory is checked; the results are written into a fresh
// temporary directory next to DIR (.NAME.partial-XXXXXX) and renamed to DIR only when every
// table is complete, so an interrupted or failed run never leaves a half-written result. With
// --force an existing DIR is replaced (it is renamed aside first and removed after the new
// one is in place).
//
// What is never lost or left behind (issue 13):
//  * --force replaces only a bladerow result (a directory holding results.json), and never one
//    that contains the case file or a file the case reads (its blade CSV tables): exit 2,
//    nothing touched.
//  * Missing parent folders of DIR are created only at the final rename (the temporary
//    directory goes into the nearest existing ancestor, on the same file system) and removed
//    again if that rename fails: a run that fails creates no folder.
//  * The final rename does not replace what appeared meanwhile (renameat2 RENAME_NOREPLACE):
//    of two runs to the same -o --force, one result is kept whole and the other run says so in
//    one line, exit 1.
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include "analysis_statistics.hpp"
#include "analysis_statistics_checkpoint.hpp"
#include "args.hpp"
#include "bladerow/statistics/study_mpi.hpp"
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
  PositionalArgs p("bladerow run",
                   "bladerow run CASE.toml [-o DIR] [--force] [--quiet] [--resume] [--threads N]",
                   "Runs every analysis of a case file (docs/app.md) and writes CSV tables and\n"
                   "results.json (units, the case, library version, solvers used) into DIR\n"
                   "(default: the case file's name with .out instead of .toml, next to it).\n"
                   "Cases with [[variants]] get one sub-folder per variant. The case is validated\n"
                   "completely first; nothing is written if it is not admissible (exit status 2).");
  p.option("--output", "-o", "DIR", "result directory (must not exist, unless --force)")
      .flag("--force", "-f", "replace DIR if it exists")
      .flag("--quiet", "-q", "no progress on stderr")
      .flag("--resume", "", "[statistics]: continue an interrupted study from its checkpoint")
      .option("--threads", "", "N", "[statistics]: threads of the study (default: the case's)")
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

// The nearest existing ancestor of DIR's parent (DIR's parent itself if it exists).
fs::path existing_ancestor(const fs::path& target) {
  fs::path d = target.parent_path();
  std::error_code ec;
  for (;;) {
    if (d.empty()) return ".";
    if (fs::is_directory(d, ec) || d == d.parent_path()) return d;
    d = d.parent_path();
  }
}

std::string make_temp_dir(const fs::path& where, const fs::path& target) {
  std::string templ = (where / ("." + target.filename().string() + ".partial-XXXXXX")).string();
  if (mkdtemp(templ.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary directory in " + where.string() + ": " +
                             std::strerror(errno));
  }
  const mode_t mask = umask(0);  // mkdtemp makes 0700; the result gets the usual permissions
  umask(mask);
  chmod(templ.c_str(), 0777 & ~mask);
  return templ;
}

// rename(2) that never replaces an existing target (an empty directory included); false with
// errno EEXIST/ENOTEMPTY when the target exists.
bool rename_no_replace(const std::string& from, const std::string& to) {
#ifdef RENAME_NOREPLACE
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return true;
  if (errno != ENOSYS && errno != EINVAL) return false;
#endif
  std::error_code ec;
  if (fs::exists(fs::symlink_status(to, ec))) {
    errno = EEXIST;
    return false;
  }
  return ::rename(from.c_str(), to.c_str()) == 0;
}

// Whether `inner` is `outer` or lies below it (both made absolute and normalised, symbolic
// links resolved where they exist).
bool is_within(const fs::path& inner, const fs::path& outer) {
  std::error_code ec;
  fs::path a = fs::weakly_canonical(fs::absolute(inner), ec);
  if (ec) a = fs::absolute(inner).lexically_normal();
  fs::path b = fs::weakly_canonical(fs::absolute(outer), ec);
  if (ec) b = fs::absolute(outer).lexically_normal();
  auto ai = a.begin();
  for (auto bi = b.begin(); bi != b.end(); ++bi, ++ai) {
    if (bi->empty()) continue;  // a trailing separator
    if (ai == a.end() || *ai != *bi) return false;
  }
  return true;
}

// --force on an existing DIR: only a bladerow result, never one holding what the case reads.
void check_replaceable(const fs::path& target, const Case& c) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (!fs::is_directory(fs::status(target, ec)))
    throw UsageError("bladerow run: " + target.string() +
                     " exists and is not a directory (not replaced)");
  if (fs::is_symlink(st))
    throw UsageError("bladerow run: " + target.string() +
                     " is a symbolic link; --force replaces only a result directory (not "
                     "replaced)");
  if (!fs::is_regular_file(target / "results.json", ec))
    throw UsageError("bladerow run: " + target.string() +
                     " is not a bladerow result (no results.json); --force replaces only a "
                     "result directory (not replaced)");
  std::vector<std::string> inputs = {c.path};
  for (const RunSpec& run : c.runs)
    for (const Mistuning& m : run.mistuning)
      if (!m.file.empty()) inputs.push_back(m.file);
  for (const std::string& f : inputs) {
    if (is_within(f, target))
      throw UsageError("bladerow run: " + target.string() + " contains " + f +
                       ", which this case reads; --force would delete it (not replaced; write "
                       "the results elsewhere with -o)");
  }
  if (is_within(fs::current_path(ec), target))
    throw UsageError("bladerow run: " + target.string() +
                     " contains the current directory (not replaced)");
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

// DIR: -o, else the case file's name with .out; it must name the result directory itself.
fs::path output_target(const PositionalArgs& p, const std::string& case_path) {
  const fs::path target =
      p.has("--output") ? fs::path(p.value("--output")) : fs::path(default_output(case_path));
  if (target.filename().empty() || target.filename() == "." || target.filename() == "..")
    throw UsageError("bladerow run: -o " + target.string() +
                     ": name the result directory itself (e.g. -o out/fig13)");
  return target;
}

// The nearest existing ancestor of DIR, checked: what lies between it and DIR is missing (not
// a file), and it is a directory this process can write in.
fs::path writable_base(const fs::path& target) {
  std::error_code ec;
  const fs::path base = existing_ancestor(target);
  for (fs::path d = target.parent_path(); !d.empty() && d != base; d = d.parent_path()) {
    if (fs::exists(fs::symlink_status(d, ec)) || d == d.parent_path()) {
      throw UsageError("bladerow run: -o " + target.string() + ": " + d.string() +
                       " is not a directory");
    }
  }
  if (!fs::is_directory(base, ec))
    throw UsageError("bladerow run: -o " + target.string() + ": " + base.string() +
                     " is not a directory");
  if (access(base.c_str(), W_OK | X_OK) != 0)
    throw UsageError("bladerow run: -o " + target.string() + ": cannot write in " + base.string() +
                     " (" + std::strerror(errno) + ")");
  return base;
}

// Every run of the case into tmp (a variant's run into its sub-folder) and results.json;
// returns the seconds since t0 that results.json records.
double write_results(const std::vector<std::string>& args, const std::string& case_path,
                     const Case& c, const std::string& tmp, bool quiet, const RunOptions& options,
                     std::chrono::steady_clock::time_point t0) {
  Progress progress(quiet, estimate_units(c));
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
    run_one(c, run, dir, progress, j, options);
  }
  j.end_array();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  j.value("seconds", seconds);
  j.end_object();
  write_text(tmp + "/results.json", j.str());
  progress.finish();
  return seconds;
}

// The missing parents of DIR, outermost first, each recorded in `created` (before any is made,
// so that a failure removes them all again).
void create_missing_parents(const fs::path& target, std::vector<fs::path>& created) {
  std::error_code ec;
  for (fs::path d = target.parent_path(); !d.empty() && !fs::exists(d, ec); d = d.parent_path()) {
    created.insert(created.begin(), d);
    if (d == d.parent_path()) break;
  }
  for (const fs::path& d : created) {
    if (!fs::create_directory(d, ec) && ec)
      throw std::runtime_error("cannot create " + d.string() + ": " + ec.message());
  }
}

// tmp renamed to DIR: the old result (if `exists`) aside first, the new one in (never over
// something that appeared meanwhile), the old one removed; on failure the old one is put back
// where it can be.
void move_into_place(const std::string& tmp, const fs::path& target, const fs::path& base,
                     bool exists) {
  std::string old;
  if (exists) {
    old = make_temp_dir(base, target);
    fs::remove(old);
    if (::rename(target.c_str(), old.c_str()) != 0) {
      if (errno != ENOENT)  // ENOENT: another run moved it away first
        throw std::runtime_error("cannot move the old " + target.string() +
                                 " aside: " + std::strerror(errno) + " (left in place)");
      old.clear();
    }
  }
  if (!rename_no_replace(tmp, target.string())) {
    const int err = errno;
    const bool taken = err == EEXIST || err == ENOTEMPTY;
    std::string kept;
    if (!old.empty() && !rename_no_replace(old, target.string())) {
      if (errno == EEXIST || errno == ENOTEMPTY)
        remove_quietly(old);  // superseded by the other run's result
      else
        kept = " (the previous result is in " + old + ")";
    }
    if (taken)
      throw std::runtime_error(target.string() +
                               " was written by another run at the same time (its result is "
                               "kept; this run's results were discarded)");
    throw std::runtime_error("cannot rename the results to " + target.string() + ": " +
                             std::strerror(err) + kept);
  }
  if (!old.empty()) remove_quietly(old);
}

// The [statistics] options: --threads, --resume and the study's checkpoint (a case without a
// study takes neither). A checkpoint left by an interrupted run is never overwritten: without
// --resume, or of another case, the run is refused (exit 2) and the file kept.
RunOptions study_options(const PositionalArgs& p, const Case& c, const fs::path& base,
                         const fs::path& target, bool quiet) {
  RunOptions o;
  bool study = false;
  for (const RunSpec& run : c.runs) study |= run.statistics.has_value();
  if (study && mpi_session() != nullptr) {  // no checkpoint under mpirun
    if (p.has("--resume")) throw UsageError("bladerow run: --resume is not available under mpirun");
    if (p.has("--threads")) o.threads = std::atoi(p.value("--threads").c_str());
    return o;
  }
  if (!study) {
    for (const char* flag : {"--resume", "--threads"})
      if (p.has(flag))
        throw UsageError(std::string("bladerow run: ") + flag +
                         " applies to a [statistics] case only");
    return o;
  }
  if (p.has("--threads")) {
    const std::string& v = p.value("--threads");
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n < 1 || n > 256)
      throw UsageError("bladerow run: invalid value '" + v + "' for --threads: need 1 .. 256");
    o.threads = static_cast<int>(n);
  }
  o.resume = p.has("--resume");
  o.case_hash = case_hash(c);
  o.checkpoint = checkpoint_path(base.string(), target.string());
  const CheckpointState state = checkpoint_state(o.checkpoint, o.case_hash);
  if (state == CheckpointState::OtherCase)
    throw UsageError("bladerow run: " + o.checkpoint +
                     " is the checkpoint of another case (or seed, or bladerow version): not "
                     "used, not replaced (delete it to start over)");
  if (state == CheckpointState::SameCase && !o.resume)
    throw UsageError("bladerow run: " + o.checkpoint +
                     " holds the finished samples of an interrupted run of this case: continue "
                     "with --resume (or delete it to start over)");
  if (state == CheckpointState::Absent && o.resume && !quiet)
    std::cerr << "bladerow run: --resume: no checkpoint " << o.checkpoint
              << "; starting from the first sample\n";
  return o;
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

  const fs::path target = output_target(p, case_path);
  const bool force = p.has("--force");
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(target, ec));
  if (exists && !force)
    throw UsageError("bladerow run: " + target.string() +
                     " already exists (use --force to replace it, or -o another directory)");
  if (exists) check_replaceable(target, c);
  const fs::path base = writable_base(target);
  const RunOptions options = study_options(p, c, base, target, p.has("--quiet"));

  // Under mpirun the ranks other than 0 compute their share of every study and write nothing.
  if (const MpiSession* m = mpi_session(); m != nullptr && !m->is_root()) {
    for (const RunSpec& run : c.runs)
      if (run.statistics)
        run_study_on_ranks(study_spec(run),
                           options.threads > 0 ? options.threads : run.statistics->threads, {});
    return kExitOk;
  }
  install_interrupt_handlers();
  const std::string tmp = make_temp_dir(base, target);
  std::vector<fs::path> created;  // parent folders made at the rename (removed on failure)
  const auto remove_created = [&] {
    for (auto it = created.rbegin(); it != created.rend(); ++it) {
      std::error_code e;
      fs::remove(*it, e);  // only if still empty
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const double seconds = write_results(args, case_path, c, tmp, p.has("--quiet"), options, t0);

    // Into place: the missing parents now, the old result aside, the new one in (never over
    // something that appeared meanwhile), the old one removed.
    create_missing_parents(target, created);
    move_into_place(tmp, target, base, exists);
    if (!options.checkpoint.empty()) remove_quietly(options.checkpoint);  // the study is complete

    out << "bladerow run: " << case_path << " -> " << target.string() << " (" << c.runs.size()
        << (c.runs.size() == 1 ? " run, " : " runs, ");
    out.precision(3);
    out << seconds << " s)\n";
    return kExitOk;
  } catch (const Interrupted&) {
    remove_quietly(tmp);
    remove_created();
    std::error_code e;
    if (!options.checkpoint.empty() && fs::exists(options.checkpoint, e))
      std::cerr << "\nbladerow run: interrupted; no result written; the finished samples are kept "
                   "in "
                << options.checkpoint << " (continue with --resume)\n";
    else
      std::cerr << "\nbladerow run: interrupted; nothing written\n";
    return 130;
  } catch (const fs::filesystem_error& e) {
    remove_quietly(tmp);
    remove_created();
    std::string what = e.code().message();
    if (!e.path1().empty()) what = e.path1().string() + ": " + what;
    throw std::runtime_error("cannot write the results (" + what + "); nothing written");
  } catch (...) {
    remove_quietly(tmp);
    remove_created();
    throw;
  }
}

}  // namespace bladerow::cli
