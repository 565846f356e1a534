// Hardening of the tool (issue 13), one test per class, several inputs each: the exit status,
// one clear line on stderr naming the field or file, and nothing written or deleted.
//  * output safety of `run`: --force replaces only a result, never the folder holding the case
//    or its CSV, no folder for a failed run, a concurrent loser's one clean line;
//  * results.json is valid UTF-8 JSON whatever the case file's name;
//  * a stdout write error is an error;
//  * `aero` rejects what the library's admissible domain rejects, prints only finite numbers;
//  * `plot`: damaged folders, truncated tables, an output path through a file, a bad --python.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "cli_cases.hpp"
#include "cli_process.hpp"

namespace bladerow::clitest {
namespace {

// A small row (N = 4), one [modes] k: runs in a few ms.
const std::string kCase = "title = \"hardening\"\n" + small_row(4) + "\n[modes]\nk = 0.7\n";

// ~0.1 s of computation (a root locus of 400 k on 16 blades): long enough for the race test to
// act while the run computes.
const std::string kRaceCase = "title = \"race\"\n" + small_row(16) + R"(
[rootlocus]
k_min = 0.2
k_max = 3.0
k_points = 400
)";

const std::string kCsvCase = "title = \"csv\"\n" + small_row(4) + R"(
[mistuning]
kind = "explicit"
file = "../tables/blades.csv"

[modes]
k = 0.7
)";

// Every path under dir (relative, with file sizes): the "nothing written or deleted" check.
std::set<std::string> snapshot(const std::string& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::end(it); it.increment(ec)) {
    std::string entry = fs::relative(it->path(), dir, ec).string();
    if (it->is_regular_file(ec)) entry += " " + std::to_string(it->file_size(ec));
    out.insert(entry);
  }
  return out;
}

// Exactly one non-empty line.
bool one_line(const std::string& err) {
  return !err.empty() && err.back() == '\n' && std::count(err.begin(), err.end(), '\n') == 1;
}

void expect_refused(const Result& r, int status, const std::string& names,
                    const std::string& what) {
  EXPECT_EQ(r.status, status) << what << "\n" << r.err;
  EXPECT_EQ(r.out, "") << what;
  EXPECT_TRUE(one_line(r.err)) << what << ": stderr is not one line:\n" << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << what << ": does not name " << names << "\n"
                                                  << r.err;
  EXPECT_EQ(r.err.find("filesystem error"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
}

int shell(const std::string& cmd) {
  const int raw = std::system(cmd.c_str());
  return (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
}

// ---- run: output safety ----------------------------------------------------------------------

TEST(CliHarden, ForceReplacesOnlyAResultAndNeverTheCaseFolder) {
  const std::string root = scratch_dir("force");
  write_file(root + "/case.toml", kCase);
  // A folder of the user's that is not a result: notes, no results.json.
  fs::create_directories(root + "/notes");
  write_file(root + "/notes/todo.txt", "keep me\n");
  // A folder that looks like a result but holds the case being run.
  fs::create_directories(root + "/proj");
  write_file(root + "/proj/case.toml", kCase);
  write_file(root + "/proj/results.json", "{}\n");
  fs::create_directories(root + "/tree/sub");  // a result folder above the case's folder
  write_file(root + "/tree/sub/case.toml", kCase);
  write_file(root + "/tree/results.json", "{}\n");
  // A result folder that holds the blade CSV the case reads (case in cases/, CSV in tables/).
  fs::create_directories(root + "/cases");
  fs::create_directories(root + "/tables");
  write_file(root + "/cases/csv.toml", kCsvCase);
  write_file(root + "/tables/blades.csv", "omega_alpha\n1.01\n0.99\n1.0\n1.02\n");
  write_file(root + "/tables/results.json", "{}\n");
  write_file(root + "/plain", "a file\n");
  fs::create_symlink("notes", root + "/link");

  struct Case {
    std::vector<std::string> args;
    std::string names;
  };
  const std::vector<Case> cases = {
      {{"run", root + "/case.toml", "-o", root + "/notes", "--force", "-q"}, "results.json"},
      {{"run", root + "/proj/case.toml", "-o", root + "/proj", "--force", "-q"}, "case.toml"},
      {{"run", root + "/tree/sub/case.toml", "-o", root + "/tree", "--force", "-q"}, "case.toml"},
      {{"run", root + "/cases/csv.toml", "-o", root + "/tables", "--force", "-q"}, "blades.csv"},
      {{"run", root + "/case.toml", "-o", root + "/plain", "--force", "-q"}, "not a directory"},
      {{"run", root + "/case.toml", "-o", root + "/link", "--force", "-q"}, "symbolic link"},
      {{"run", root + "/case.toml", "-o", root + "/notes/.", "--force", "-q"}, "-o"},
  };
  for (const Case& c : cases) {
    const auto before = snapshot(root);
    expect_refused(run_cli(c.args), 2, c.names, c.args[3]);
    EXPECT_EQ(snapshot(root), before) << c.args[3];
  }
  // The CSV case itself is fine written elsewhere, and then --force replaces that result.
  const Result ok = run_cli({"run", root + "/cases/csv.toml", "-o", root + "/r", "-q"});
  EXPECT_EQ(ok.status, 0) << ok.err;
  const Result again = run_cli({"run", root + "/cases/csv.toml", "-o", root + "/r", "-f", "-q"});
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_TRUE(fs::is_regular_file(root + "/r/results.json"));
  fs::remove_all(root);
}

TEST(CliHarden, FailedRunCreatesNoFolder) {
  const std::string root = scratch_dir("parents");
  write_file(root + "/case.toml", kCase);
  std::string bad = kCase;
  bad.replace(bad.find("k = 0.7"), 7, "k = 100.0");  // outside the aerodynamic domain
  write_file(root + "/bad.toml", bad);
  write_file(root + "/file", "x\n");
  struct Case {
    std::vector<std::string> args;
    std::string names;
  };
  const std::vector<Case> cases = {
      {{"run", root + "/bad.toml", "-o", root + "/a/b/c", "-q"}, "k"},
      {{"run", root + "/bad.toml", "-q"}, "k"},
      {{"run", root + "/case.toml", "-o", root + "/file/out", "-q"}, "not a directory"},
      {{"run", root + "/case.toml", "-o", root + "/new/file/out", "-q"}, ""},
  };
  write_file(root + "/new", "a file too\n");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto before = snapshot(root);
    const Result r = run_cli(cases[i].args);
    expect_refused(r, 2, cases[i].names, cases[i].args[1]);
    EXPECT_EQ(snapshot(root), before) << cases[i].args[1];
  }
  // An interrupted run (SIGTERM while it computes): exit 130, no parent folder, no partial.
  write_file(root + "/race.toml", kRaceCase);
  const std::string cmd = "cd " + quoted(root) + " && " + quoted(BLADEROW_CLI_PATH) +
                          " run race.toml -o a/b/c -q 2>run.err & p=$!; "
                          "until { set -- " +
                          quoted(root) +
                          "/.c.partial-*; [ -e \"$1\" ]; } || "
                          "! kill -0 $p 2>/dev/null; do :; done; kill -TERM $p; wait $p; "
                          "echo $? > " +
                          quoted(root + "/run.status");
  bool signalled = false;
  for (int attempt = 0; attempt < 3 && !signalled; ++attempt) {  // retry: ended before the signal
    for (const char* f : {"/a", "/run.status", "/run.err"}) fs::remove_all(root + f);
    const auto before = snapshot(root);
    ASSERT_EQ(shell("sh -c " + quoted(cmd)), 0);
    if (slurp(root + "/run.status") == "0\n") continue;
    EXPECT_EQ(slurp(root + "/run.status"), "130\n") << slurp(root + "/run.err");
    EXPECT_NE(slurp(root + "/run.err").find("interrupted; nothing written"), std::string::npos);
    fs::remove(root + "/run.status");
    fs::remove(root + "/run.err");
    EXPECT_EQ(snapshot(root), before);
    signalled = true;
  }
  EXPECT_TRUE(signalled) << "the run always ended before SIGTERM reached it";
  // A successful run makes the missing parents, and only at the end.
  const Result ok = run_cli({"run", root + "/case.toml", "-o", root + "/p/q/r", "-q"});
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::is_regular_file(root + "/p/q/r/results.json"));
  fs::remove_all(root);
}

// Two runs to the same DIR: the one that finds DIR taken at its final rename keeps the other's
// result whole and says so in one line, exit 1. Deterministic: a shell makes DIR (as the
// winner would) as soon as the run's temporary directory appears, i.e. while it computes.
TEST(CliHarden, ConcurrentLoserPrintsOneCleanLine) {
  const std::string root = scratch_dir("race");
  write_file(root + "/case.toml", kRaceCase);
  const std::string cli = quoted(BLADEROW_CLI_PATH), r = quoted(root);
  const std::string cmd = "cd " + r + " && { " + cli +
                          " run case.toml -o out -q >run.out 2>run.err; echo $? >run.status; } & "
                          "cd " +
                          r +
                          " && until { set -- .out.partial-*; [ -e \"$1\" ]; } || "
                          "[ -e run.status ]; do :; done; "
                          "mkdir out && echo '{\"winner\": 1}' > out/results.json; wait";
  // If the shell was not scheduled while the run computed (~0.1 s), the run simply succeeds
  // (status 0): try again, up to three times, rather than fail on a loaded machine.
  for (int attempt = 0; attempt < 3; ++attempt) {
    ASSERT_EQ(shell("sh -c " + quoted(cmd)), 0);
    if (slurp(root + "/run.status") != "0\n") break;
    for (const char* f : {"/out", "/run.status", "/run.err", "/run.out"}) fs::remove_all(root + f);
  }
  const std::string err = slurp(root + "/run.err");
  EXPECT_EQ(slurp(root + "/run.status"), "1\n") << err;
  EXPECT_TRUE(one_line(err)) << err;
  EXPECT_NE(err.find("another run"), std::string::npos) << err;
  EXPECT_EQ(err.find("filesystem error"), std::string::npos) << err;
  EXPECT_EQ(slurp(root + "/out/results.json"), "{\"winner\": 1}\n");  // kept whole
  EXPECT_EQ(slurp(root + "/run.out"), "");
  for (const auto& e : fs::directory_iterator(root))  // no temporary folder left
    EXPECT_EQ(e.path().filename().string().find(".out.partial"), std::string::npos);

  // Real pairs with --force: each exits 0 or 1 (one clean line), one complete result remains.
  fs::remove_all(root + "/out");
  ASSERT_EQ(run_cli({"run", root + "/case.toml", "-o", root + "/out", "-q"}).status, 0);
  write_file(root + "/case.toml", kCase);  // the pairs need no long computation
  for (int trial = 0; trial < 3; ++trial) {
    const std::string pair = "cd " + r + " && (" + cli +
                             " run case.toml -o out -f -q 2>e1; echo $? >s1) & (cd " + r + " && " +
                             cli + " run case.toml -o out -f -q 2>e2; echo $? >s2) & wait";
    ASSERT_EQ(shell("sh -c " + quoted(pair) + " >/dev/null"), 0);
    for (const char* n : {"1", "2"}) {
      const std::string s = slurp(root + "/s" + n), e = slurp(root + "/e" + n);
      EXPECT_TRUE(s == "0\n" || s == "1\n") << s << e;
      if (s == "1\n") {
        EXPECT_TRUE(one_line(e) && e.find("filesystem") == std::string::npos) << e;
      }
    }
    EXPECT_EQ(shell("/usr/bin/python3 -c 'import json,sys; json.load(open(sys.argv[1]))' " +
                    quoted(root + "/out/results.json")),
              0);
  }
  fs::remove_all(root);
}

// ---- results.json: valid UTF-8 JSON --------------------------------------------------------

TEST(CliHarden, NonUtf8CaseFileNameGivesValidJson) {
  const std::string root = scratch_dir("utf8");
  // 0xFF; an overlong '/' (C0 AF); a truncated euro sign (E2 82); a surrogate (ED A0 80);
  // Latin-1 e-acute (E9); and valid UTF-8 (C3 A9) that must pass through unchanged.
  const std::vector<std::string> names = {
      "c\xff"
      "ase",
      "over\xc0\xaflong",
      "trunc\xe2\x82",
      "sur\xed\xa0\x80",
      "caf\xe9",
      "caf\xc3\xa9"};
  for (const std::string& n : names) {
    const std::string file = root + "/" + n + ".toml", out = root + "/out";
    write_file(file, kCase);
    const Result r = run_cli({"run", file, "-o", out, "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string json = out + "/results.json";
    EXPECT_EQ(shell("/usr/bin/python3 -c 'import json,sys; json.load(open(sys.argv[1], "
                    "encoding=\"utf-8\", errors=\"strict\"))' " +
                    quoted(json)),
              0)
        << n;
    const std::string text = slurp(json);
    if (n == "caf\xc3\xa9")
      EXPECT_NE(text.find("caf\xc3\xa9.toml"), std::string::npos);
    else
      EXPECT_NE(text.find("\\ufffd"), std::string::npos) << n;
    fs::remove_all(out);
  }
  fs::remove_all(root);
}

// ---- stdout write errors ---------------------------------------------------------------------

TEST(CliHarden, StdoutWriteErrorIsAnError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string root = scratch_dir("full");
  write_file(root + "/case.toml", kCase);
  const std::string cli = quoted(BLADEROW_CLI_PATH);
  const std::vector<std::string> commands = {
      "aero --gap-chord 1 --stagger 0 --k 0.5 --blades 4 --axis 0",
      "aero --gap-chord 1 --stagger 0 --k 0.5 --beta 30 --axis 0",
      "--help",
      "--version",
      "aero --help",
      "run --help",
      "validate " + quoted(root + "/case.toml"),
  };
  for (const std::string& c : commands) {
    const std::string err = root + "/err";
    const int status = shell(cli + " " + c + " >/dev/full 2>" + quoted(err));
    const std::string e = slurp(err);
    EXPECT_EQ(status, 1) << c << "\n" << e;
    EXPECT_TRUE(one_line(e)) << c << "\n" << e;
    EXPECT_NE(e.find("standard output"), std::string::npos) << c << "\n" << e;
  }
  fs::remove_all(root);
}

// ---- aero: the library's admissible domain -----------------------------------------------------

std::vector<std::string> aero(std::vector<std::string> changes) {
  std::vector<std::string> base = {"--gap-chord", "1",      "--stagger", "0",      "--k",
                                   "0.5",         "--beta", "30",        "--axis", "0"};
  std::vector<std::string> args = {"aero"};
  for (std::size_t i = 0; i < base.size(); i += 2) {
    bool replaced = false;
    for (std::size_t j = 0; j + 1 < changes.size(); j += 2) replaced |= changes[j] == base[i];
    if (!replaced) args.insert(args.end(), {base[i], base[i + 1]});
  }
  args.insert(args.end(), changes.begin(), changes.end());
  return args;
}

TEST(CliHarden, AeroRejectsOutsideTheDomainAndPrintsOnlyFiniteNumbers) {
  struct Case {
    std::vector<std::string> change;
    std::string option;
  };
  const std::vector<Case> outside = {
      {{"--k", "1e-200"}, "--k"},
      {{"--k", "9e-7"}, "--k"},
      {{"--k", "1e6"}, "--k"},
      {{"--k", "40.1"}, "--k"},
      {{"--gap-chord", "1e-6"}, "--gap-chord"},
      {{"--gap-chord", "0.019"}, "--gap-chord"},
      {{"--gap-chord", "0.1", "--stagger", "85"}, "--gap-chord"},  // normal gap 0.0087
      {{"--gap-chord", "2e5"}, "--gap-chord"},
      {{"--gap-chord", "1e5", "--k", "1e-3"}, "--k"},  // near-upstream work: k >= 0.0068 here
      {{"--axis", "1e200"}, "--axis"},
      {{"--axis", "-100.5"}, "--axis"},
      {{"--stagger", "89.99"}, "--stagger"},
      {{"--stagger", "-88.01"}, "--stagger"},
      {{"--terms", "2"}, "--terms"},
      {{"--terms", "513"}, "--terms"},
  };
  for (const Case& c : outside) {
    const Result r = run_cli(aero(c.change));
    expect_refused(r, 2, c.option, c.change[0] + " " + c.change[1]);
    EXPECT_NE(r.err.find("admissible"), std::string::npos) << r.err;
  }
  const std::vector<std::vector<std::string>> inside = {
      {"--k", "1e-6"},        {"--k", "40"},      {"--gap-chord", "0.02"},
      {"--gap-chord", "1e5"}, {"--axis", "-100"}, {"--stagger", "88", "--gap-chord", "2"},
      {"--terms", "4"},
  };
  std::vector<std::vector<std::string>> runs;
  for (const auto& change : inside) runs.push_back(aero(change));
  runs.push_back({"aero", "--gap-chord", "0.534", "--stagger", "55.6", "--k", "1e-6", "--blades",
                  "3", "--axis", "0"});
  for (const auto& args : runs) {
    const Result r = run_cli(args);
    EXPECT_EQ(r.status, 0) << args[1] << " " << args[2] << "\n" << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
    EXPECT_GT(r.out.size(), 100u);
  }
}

// validate rejects what the library's domain would reject at run time, located as
// FILE:LINE: FIELD; run of the same file exits 2 with the same line and writes nothing.
TEST(CliHarden, ValidateRejectsWhatTheAerodynamicsWould) {
  const std::string root = scratch_dir("domain");
  struct Edit {
    std::string from, to, located;
  };
  const std::vector<Edit> edits = {
      {"k = 0.7", "k = 100.0", ":15: modes.k: "},
      {"k = 0.7", "k = [0.7, 1e-9]", ":15: modes.k: "},
      {"gap_chord = 0.8", "gap_chord = 0.01", ":4: row.gap_chord: "},
      {"stagger_deg = 40.0", "stagger_deg = 89.99", ":5: row.stagger_deg: "},
      {"omega_alpha = 1.0", "omega_alpha = 1.0\na = 1000.0", ":13: blade.a: "},
      {"[modes]", "[aero]\nterms = 2\n\n[modes]", ":15: aero.terms: "},
      {"[modes]\nk = 0.7", "[flutter]\nk_min = 0.2\nk_max = 50.0", ":16: flutter.k_max: "},
      {"[modes]\nk = 0.7",
       "[response]\nk = 41.0\nengine_orders = [1]\nomega_min = 0.9\n"
       "omega_max = 1.1",
       ":15: response.k: "},
  };
  for (const Edit& e : edits) {
    std::string text = kCase;
    text.replace(text.find(e.from), e.from.size(), e.to);
    const std::string file = root + "/case.toml";
    write_file(file, text);
    const auto before = snapshot(root);
    const Result v = run_cli({"validate", file});
    expect_refused(v, 2, file + e.located, e.to);
    EXPECT_NE(v.err.find("admissible"), std::string::npos) << v.err;
    const Result r = run_cli({"run", file, "-o", root + "/out/x", "-q"});
    expect_refused(r, 2, file + e.located, e.to);
    EXPECT_EQ(snapshot(root), before) << e.to;
  }
  fs::remove_all(root);
}

// ---- plot ------------------------------------------------------------------------------------

TEST(CliHarden, PlotReportsDamageInOneLine) {
  const std::string root = scratch_dir("plot");
  write_file(root + "/case.toml", kCase);
  const std::string good = root + "/good";
  ASSERT_EQ(run_cli({"run", root + "/case.toml", "-o", good, "-q"}).status, 0);
  const std::string json = slurp(good + "/results.json");
  const std::string eig = slurp(good + "/eigenvalues.csv");
  ASSERT_FALSE(eig.empty());
  const auto damaged = [&](const std::string& name, const std::string& results_json,
                           const std::string& table) {
    const std::string d = root + "/" + name;
    fs::create_directories(d);
    if (!results_json.empty() || name == "empty-json")
      write_file(d + "/results.json", results_json);
    if (!table.empty()) write_file(d + "/eigenvalues.csv", table);
    for (const char* f : {"blades.csv", "mode_shapes.csv", "mode_ibpa.csv"})
      if (fs::exists(good + "/" + f)) fs::copy_file(good + "/" + f, d + "/" + f);
    return d;
  };
  write_file(root + "/afile", "x\n");
  struct Case {
    std::vector<std::string> args;
    int status;
    std::string names;
  };
  const std::vector<Case> cases = {
      {{"plot", damaged("no-json", "", eig)}, 2, "results.json"},
      {{"plot", damaged("empty-json", "", eig)}, 2, "results.json"},
      {{"plot", damaged("cut-json", json.substr(0, json.size() / 2), eig)}, 2, "results.json"},
      {{"plot", damaged("not-json", "{\"format\": \"bladerow-results\", \"runs\": [}", eig)},
       2,
       "results.json"},
      {{"plot", damaged("other-json", "{\"format\": \"bladerow-results\"}", eig)},
       2,
       "results.json"},
      {{"plot", damaged("cut-table", json, eig.substr(0, eig.size() - 7))}, 2, "eigenvalues.csv"},
      {{"plot", root + "/missing"}, 2, "missing"},
      {{"plot", root + "/afile"}, 2, "afile"},
      {{"plot", good, "-o", root + "/afile/figs"}, 2, "afile"},
      {{"plot", good, "--python", root + "/no-python"}, 2, "--python"},
      {{"plot", good, "--python", root + "/afile"}, 2, "--python"},
      {{"plot", good, "--python", "python3"}, 2, "--python"},
  };
  for (const Case& c : cases) {
    const auto before = snapshot(root);
    expect_refused(run_cli(c.args), c.status, c.names, c.args[1]);
    EXPECT_EQ(snapshot(root), before) << c.args[1];  // nothing drawn, no figures folder
  }
  // A plot that fails (a folder where a PNG must go): exit 1, one line, no traceback.
  fs::create_directories(root + "/figs/good_rootlocus.png");
  const Result failed = run_cli({"plot", good, "-o", root + "/figs"});
  EXPECT_EQ(failed.status, 1) << failed.err;
  EXPECT_TRUE(one_line(failed.err)) << failed.err;
  EXPECT_NE(failed.err.find("good_rootlocus.png"), std::string::npos) << failed.err;
  EXPECT_EQ(failed.err.find("Traceback"), std::string::npos) << failed.err;
  fs::remove_all(root);
}

}  // namespace
}  // namespace bladerow::clitest
