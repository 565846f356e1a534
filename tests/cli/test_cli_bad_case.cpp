// `bladerow run` and `validate` on bad case files: exit status 2, `FILE:LINE: FIELD:` on stderr,
// nothing on stdout, no output directory and nothing else written (the runs themselves are
// test_cli_run.cpp's).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "example_checks.hpp"

namespace {

using namespace bladerow::clitest;

// ---- bad case files ----------------------------------------------------------------------------

// A valid base case; each bad case edits it. Line numbers below refer to this text.
const char* kBase =
    "title = \"bad-input base\"\n"  // 1
    "[row]\n"                       // 2
    "blades = 4\n"                  // 3
    "gap_chord = 1.0\n"             // 4
    "stagger_deg = 30.0\n"          // 5
    "dof = \"torsion-only\"\n"      // 6
    "[blade]\n"                     // 7
    "mu = 100.0\n"                  // 8
    "r_alpha = 0.5\n"               // 9
    "omega_h = 0.5\n"               // 10
    "omega_alpha = 1.0\n"           // 11
    "[modes]\n"                     // 12
    "k = 0.5\n";                    // 13

/// kBase with line `line` (1-based) replaced by `text` ("" deletes it), then `append` added.
std::string edited(int line, const std::string& text, const std::string& append = "") {
  std::istringstream in(kBase);
  std::string s, l;
  for (int i = 1; std::getline(in, l); ++i) {
    if (i == line) {
      if (!text.empty()) s += text + "\n";
    } else {
      s += l + "\n";
    }
  }
  return s + append;
}

/// kBase with `blades` blades (line 3).
std::string with_blades(const std::string& toml, int blades) {
  const std::string from = "blades = 4\n";
  std::string s = toml;
  s.replace(s.find(from), from.size(), "blades = " + std::to_string(blades) + "\n");
  return s;
}

/// kBase with [flutter] (lines 12-14) instead of [modes], then `append`.
std::string flutter_base(const std::string& append) {
  const std::string base(kBase);
  return base.substr(0, base.find("[modes]")) + "[flutter]\nk_min = 0.1\nk_max = 1.0\n" + append;
}

struct BadCase {
  const char* name;
  std::string toml;
  std::vector<std::string> expected;  // substrings of stderr (e.g. "case.toml:8: blade.mu:")
  std::string csv = "";               // written as blades.csv next to the case when non-empty
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

class CliBadCase : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadCase, ExitsTwoWithLocatedMessageAndWritesNothing) {
  const BadCase& c = GetParam();
  const std::string dir = scratch_dir("bad");
  write_file(dir + "/case.toml", c.toml);
  if (!c.csv.empty()) write_file(dir + "/blades.csv", c.csv);
  const std::string out = dir + "/out";
  for (const char* command : {"run", "validate"}) {
    SCOPED_TRACE(command);
    std::vector<std::string> args = {command, dir + "/case.toml"};
    if (std::string(command) == "run") args.insert(args.end(), {"-o", out});
    const Result r = run_cli(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");
    for (const std::string& e : c.expected)
      EXPECT_NE(r.err.find(e), std::string::npos) << "stderr lacks '" << e << "':\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << "an output directory appeared";
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string f = entry.path().filename().string();
      EXPECT_TRUE(f == "case.toml" || f == "blades.csv") << "written on error: " << f;
    }
  }
}

const std::string kC = "case.toml:";

const BadCase kBadCases[] = {
    {"TomlSyntax", edited(8, "mu = "), {kC + "8: toml:"}},
    {"UnknownKeyTypo",
     edited(8, "muu = 100.0"),
     {kC + "8: blade.muu: unknown key 'muu' (did you mean 'mu'?)", kC + "7: blade.mu: missing"}},
    {"UnknownTopLevelKey", edited(1, "titel = \"x\""), {kC + "1: titel: unknown key"}},
    {"MissingRequired", edited(9, ""), {kC + "7: blade.r_alpha: missing (required)"}},
    {"MissingTable", edited(2, "[rowx]"), {"rowx: unknown key", "row: missing table [row]"}},
    {"StringForInteger",
     edited(3, "blades = \"4\""),
     {kC + "3: row.blades: must be an integer, got a string"}},
    {"FloatForInteger",
     edited(3, "blades = 4.5"),
     {kC + "3: row.blades: must be an integer, got a float (4.5)"}},
    {"TooFewBlades", edited(3, "blades = 1"), {kC + "3: row.blades: must be an integer in [2,"}},
    {"NanValue", edited(8, "mu = nan"), {kC + "8: blade.mu: must be a finite number"}},
    {"InfValue", edited(4, "gap_chord = inf"), {kC + "4: row.gap_chord: must be a finite number"}},
    {"NegativeMassRatio", edited(8, "mu = -1.0"), {kC + "8: blade.mu: must be > 0, got -1"}},
    {"StaggerOutOfRange",
     edited(5, "stagger_deg = 95"),
     {kC + "5: row.stagger_deg: must satisfy |stagger_deg| < 90"}},
    {"UnknownDof",
     edited(6, "dof = \"torsional\""),
     {kC + "6: row.dof: 'torsional' is not one of: coupled, torsion-only, bending-only"}},
    {"NegativeDamping",
     edited(11, "omega_alpha = 1.0\nzeta_alpha = -0.01"),
     {kC + "12: blade.zeta_alpha: must be >= 0"}},
    {"MassMatrixNotPositive",
     edited(9, "r_alpha = 0.5\nx_alpha = 0.6"),
     {kC + "10: blade.x_alpha: the section mass matrix must be positive definite"}},
    {"UnknownMistuningKind",
     std::string(kBase) + "[mistuning]\nkind = \"alternate\"\nlevel = 0.01\n",
     {kC + "15: mistuning.kind: 'alternate' is not one of"}},
    {"RandomWithoutSeed",
     std::string(kBase) + "[mistuning]\nkind = \"random-normal\"\nlevel = 0.01\n",
     {kC + "14: mistuning.seed: missing (required)"}},
    {"KeyNotForKind",
     std::string(kBase) + "[mistuning]\nkind = \"alternating\"\nlevel = 0.01\nseed = 3\n",
     {kC + "17: mistuning.seed: does not apply to kind 'alternating'"}},
    {"RogueBladeOutOfRange",
     std::string(kBase) + "[mistuning]\nkind = \"rogue-blade\"\nlevel = 0.01\nblade = 4\n",
     {kC + "17: mistuning.blade: must be an integer in [0, 3], got 4"}},
    {"ExplicitWrongCount",
     std::string(kBase) + "[mistuning]\nkind = \"explicit\"\nproperty = \"omega_alpha\"\nvalues = "
                          "[1.0, 1.01, 0.99]\n",
     {kC + "17: mistuning.values: must list one value per blade: 4 values, got 3"}},
    {"MistuningMakesFrequencyNegative",
     std::string(kBase) + "[mistuning]\nkind = \"alternating\"\nlevel = 2.5\n",
     {kC + "14: mistuning: the row is not admissible"}},
    {"CsvFileMissing",
     std::string(kBase) + "[mistuning]\nkind = \"explicit\"\nfile = \"nowhere.csv\"\n",
     {kC + "16: mistuning.file: cannot read"}},
    {"CsvBadNumber",
     std::string(kBase) + "[mistuning]\nkind = \"explicit\"\nfile = \"blades.csv\"\n",
     {"blades.csv:3: column omega_alpha: '1.o1' is not a number"},
     "blade,omega_alpha\n0,1.0\n1,1.o1\n2,1\n3,1\n"},
    {"CsvUnknownColumn",
     std::string(kBase) + "[mistuning]\nkind = \"explicit\"\nfile = \"blades.csv\"\n",
     {"blades.csv:1: column 'omega_alfa' is not a blade property"},
     "blade,omega_alfa\n0,1\n1,1\n2,1\n3,1\n"},
    {"NonPositiveK", edited(13, "k = [0.5, 0.0]"), {kC + "13: modes.k[1]: must be > 0, got 0"}},
    {"KRangeReversed",
     edited(12, "[rootlocus]\nk_min = 1.0\nk_max = 0.5", ""),
     {kC + "14: rootlocus.k_max: must be > k_min"}},
    {"EngineOrderTooLarge",
     std::string(kBase) +
         "[response]\nk = 0.5\nengine_orders = [1, 4]\nomega_min = 0.9\nomega_max = 1.1\n",
     {kC + "16: response.engine_orders[1]: must be an integer in [0, 3], got 4"}},
    {"OmegaRangeReversed",
     std::string(kBase) +
         "[response]\nk = 0.5\nengine_orders = 1\nomega_min = 1.1\nomega_max = 0.9\n",
     {kC + "18: response.omega_max: must be > omega_min"}},
    {"NoAnalysis",
     edited(12, "", "").substr(0, edited(12, "").find("k = 0.5")),
     {kC + "1: case: no analysis"}},
    {"ModesAndRootLocus",
     std::string(kBase) + "[rootlocus]\nk_min = 0.1\nk_max = 1.0\n",
     {kC + "14: rootlocus: [modes] and [rootlocus] both write eigenvalues.csv"}},
    {"UnknownSweepParameter",
     std::string(kBase) +
         "[sweep]\nparameter = \"stiffness\"\nvalues = [1]\nk_min = 0.1\nk_max = 1.0\n",
     {kC + "15: sweep.parameter: 'stiffness' is not one of"}},
    {"SweepLevelWithoutMistuning",
     std::string(kBase) +
         "[sweep]\nparameter = \"mistuning-level\"\nvalues = [0.01]\nk_min = 0.1\nk_max = 1.0\n",
     {kC + "15: sweep.parameter: 'mistuning-level' needs exactly one"}},
    {"TunedSolverForMistunedRow",
     std::string(kBase) +
         "[solver]\nmethod = \"tuned\"\n[mistuning]\nkind = \"alternating\"\nlevel = 0.01\n",
     {"solver.method: 'tuned' needs a tuned row"}},
    {"DuplicateVariantName",
     std::string(kBase) + "[[variants]]\nname = \"a\"\n[[variants]]\nname = \"a\"\n",
     {kC + "17: variants[1].name: 'a' is used by two variants"}},
    {"VariantBadValue",
     std::string(kBase) + "[[variants]]\nname = \"heavy\"\nblade = { mu = -5.0 }\n",
     {kC + "16: blade.mu: must be > 0, got -5 [variant 'heavy']"}},
    {"VariantNameNotAFolder",
     std::string(kBase) + "[[variants]]\nname = \"../up\"\n",
     {kC + "15: variants[0].name: '../up' is not a folder name"}},
    // Solvers and sizes (analysis_paths.hpp): N up to 2^20, dense analyses within the memory
    // limit, a forced path that serves every analysis of the case.
    {"TooManyBlades",
     edited(3, "blades = 1048577"),
     {kC + "3: row.blades: must be an integer in [2, 1048576], got 1048577"}},
    {"AllModesTooLarge",
     edited(3, "blades = 100000"),
     {kC + "12: modes: [modes] without count keeps all N d = 100000 modes",
      "more than the memory limit of 8 GiB (solver.memory_limit_gib); set modes.count"}},
    {"DenseResponseTooLarge",
     with_blades(edited(13, "k = 0.5\ncount = 2",
                        "[solver]\nmethod = \"e-matrix\"\n[mistuning]\nkind = "
                        "\"alternating\"\nlevel = 0.01\n[response]\nk = 0.5\n"
                        "engine_orders = 1\nomega_min = 0.9\nomega_max = 1.1\n"),
                 30000),
     {"modes: [modes] with solver.method 'e-matrix' is a dense eigen-solve of N d = 30000",
      "response: [response] with solver.method 'e-matrix' is a dense LU of N d = 30000"}},
    // Forced dense: under automatic this row (no period) takes the least-stable subset path.
    {"DenseFlutterTooLarge",
     with_blades(flutter_base("[mistuning]\nkind = \"rogue-blade\"\nlevel = 0.01\nblade = 3\n"
                              "[solver]\nmethod = \"physical\"\n"),
                 20000),
     {kC + "12: flutter: [flutter] solves every eigenvalue at each k by a dense eigen-solve of "
           "N d = 20000"}},
    {"MemoryLimitLowered",
     edited(13, "k = 0.5\ncount = 2", "[solver]\nmethod = \"dense\"\nmemory_limit_gib = 1e-9\n"),
     {kC + "12: modes: [modes] with solver.method 'dense' is a dense eigen-solve of N d = 4"}},
    {"MemoryLimitNotPositive",
     std::string(kBase) + "[solver]\nmemory_limit_gib = 0\n",
     {kC + "15: solver.memory_limit_gib: must be > 0, got 0"}},
    {"UnknownSolverMethod",
     std::string(kBase) + "[solver]\nmethod = \"fast\"\n",
     {kC + "15: solver.method: 'fast' is not one of: automatic, dense-e-matrix, dense-physical, "
           "tuned, woodbury, krylov, schur, truncated, auto, e-matrix, physical, dense"}},
    {"KrylovForFlutter",
     flutter_base("[solver]\nmethod = \"krylov\"\n"),
     {kC + "16: solver.method: 'krylov' serves [response] and [modes] only; [flutter] solves"}},
    {"KrylovAllModes",
     std::string(kBase) + "[solver]\nmethod = \"krylov\"\n",
     {kC + "15: solver.method: 'krylov' finds the least stable modes, not all of them: set "
           "modes.count"}},
    {"SchurForModes",
     std::string(kBase) + "[solver]\nmethod = \"schur\"\n",
     {kC + "15: solver.method: 'schur' is a forced-response path and does not serve [modes]"}},
    {"WoodburyMistunedAxes",
     std::string(kBase) + "[solver]\nmethod = \"woodbury\"\n[mistuning]\nkind = "
                          "\"alternating\"\nproperty = \"a\"\nscale = \"absolute\"\n"
                          "level = 0.02\n",
     {kC + "15: solver.method: 'woodbury' needs one elastic axis for every blade"}},
    {"ModesCountTooLarge",
     edited(13, "k = 0.5\ncount = 5"),
     {kC + "14: modes.count: must be an integer in [1, 4], got 5"}},
    {"ThreadsNotPositive",
     std::string(kBase) + "[solver]\nthreads = 0\n",
     {kC + "15: solver.threads: must be an integer in [1, 256], got 0"}},
};

INSTANTIATE_TEST_SUITE_P(Cli, CliBadCase, ::testing::ValuesIn(kBadCases),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(CliRun, MissingCaseFile) {
  const std::string dir = scratch_dir("nofile");
  const Result r = run_cli({"run", dir + "/absent.toml", "-o", dir + "/out"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("absent.toml: cannot read the case file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(CliRun, BadCommandLines) {
  struct Line {
    std::vector<std::string> args;
    const char* mentioned;
  };
  for (const Line& l :
       std::vector<Line>{{{"run"}, "missing CASE.toml"},
                         {{"run", "a.toml", "b.toml"}, "unexpected argument 'b.toml'"},
                         {{"run", "a.toml", "--fast"}, "unknown option '--fast'"},
                         {{"run", "a.toml", "-o"}, "needs a value DIR"},
                         {{"validate"}, "missing CASE.toml"},
                         {{"plot", "/nonexistent-dir"}, "not a result directory"}}) {
    const Result r = run_cli(l.args);
    EXPECT_EQ(r.status, 2) << l.args.front();
    EXPECT_NE(r.err.find(l.mentioned), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

}  // namespace
