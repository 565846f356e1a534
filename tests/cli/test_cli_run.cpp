// `bladerow run`, `validate`, `plot`: the tool is spawned as a user runs it, and its tables are
// compared with the library called directly on the same model (the row built here, the
// coefficients computed here), so a wrong field mapping, a lost digit or a mis-ordered column
// shows up. Bad case files: exit status 2, `FILE:LINE: FIELD:` on stderr, no output directory.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "bladerow/structure/random_normal.hpp"
#include "bladerow/version.hpp"
#include "example_checks.hpp"

namespace {

using namespace bladerow;
using namespace bladerow::clitest;

const std::string kExamples = std::string(BLADEROW_SOURCE_DIR) + "/examples/rotor12/";

// ---- the examples (run and checked against the library in test_cli_examples.cpp) ---------

TEST(CliRun, EveryExampleValidates) {
  for (const char* name :
       {"fig04", "fig05", "fig06", "fig08", "fig09", "fig10", "fig11", "fig12", "fig13", "fig14"}) {
    const Result r = run_cli({"validate", kExamples + name + ".toml"});
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_NE(r.out.find("valid"), std::string::npos) << r.out;
  }
}

// ---- small cases written here ----------------------------------------------------------------

const char* kSmallRow = R"(
[row]
blades = 5
gap_chord = 0.8
stagger_deg = 40.0
dof = "coupled"

[blade]
mu = 60.0
r_alpha = 0.6
x_alpha = 0.1
a = -0.2
omega_h = 0.6
omega_alpha = 1.0
zeta_h = 0.001
zeta_alpha = 0.002
)";

BladeRow small_tuned_row() {
  BladeProperties b;
  b.mu = 60.0;
  b.r_alpha = 0.6;
  b.x_alpha = 0.1;
  b.a = -0.2;
  b.omega_h = 0.6;
  b.omega_alpha = 1.0;
  b.zeta_h = 0.001;
  b.zeta_alpha = 0.002;
  return make_tuned_row(5, b, DofModel::Coupled);
}

// Forced response with an explicit per-blade table from a CSV file (two properties at once):
// every response row against response_e_matrix, the tuned table against response_tuned.
TEST(CliRun, ResponseWithCsvMistuningMatchesLibrary) {
  const std::string dir = scratch_dir("response");
  write_file(dir + "/blades.csv",
             "# per-blade values\nblade,omega_alpha,mu\n0,1.01,60\n1,0.99,61\n2,1.0,59.5\n"
             "3,1.02,60\n4,0.98,60.5\n");
  write_file(dir + "/case.toml", std::string(kSmallRow) + R"(
[mistuning]
kind = "explicit"
file = "blades.csv"

[response]
k = 0.8
engine_orders = [1, 3]
omega_min = 0.9
omega_max = 1.1
points = 21
wake_amplitude = 0.5
)");
  const Result r = run_cli({"run", dir + "/case.toml", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string out = dir + "/case.out";  // default: next to the case

  BladeRow row = small_tuned_row();
  row = set_blade_values(row, BladeField::OmegaAlpha, {1.01, 0.99, 1.0, 1.02, 0.98});
  row = set_blade_values(row, BladeField::Mu, {60, 61, 59.5, 60, 60.5});
  const AeroTable table = table_at(0.8, 40.0, 0.8, 5, -0.2);

  for (const char* name : {"response.csv", "response_tuned.csv"}) {
    const bool tuned = std::string(name) == "response_tuned.csv";
    SCOPED_TRACE(name);
    const Table t = read_table(out + "/" + name);
    ASSERT_GE(t.rows.size(), 2u * 21u * 5u);  // refinement adds points
    expect_response_rows(t, tuned ? small_tuned_row() : row, table, 0.8, tuned, 7, 0.5);
  }
  const Table peaks = read_table(out + "/response_peaks.csv");
  EXPECT_EQ(join_header(peaks.header), "R,row,dof,omega_ratio,blade,amplitude");
  EXPECT_EQ(peaks.rows.size(), 8u);  // 2 R x (mistuned, tuned) x (torsion, bending)
  for (std::size_t i = 0; i < peaks.rows.size(); ++i) {
    WakeExcitation wake;
    wake.engine_order = static_cast<int>(peaks.number(i, "R"));
    wake.amplitude = 0.5;
    const double w = peaks.number(i, "omega_ratio");
    const ForcedResponse at = peaks.text(i, "row") == "tuned"
                                  ? response_tuned(small_tuned_row(), table, wake, w)
                                  : response_e_matrix(row, table, wake, w);
    const int col = peaks.text(i, "dof") == "torsion" ? 1 : 0;
    EXPECT_NEAR(peaks.number(i, "amplitude"), at.blades.col(col).cwiseAbs().maxCoeff(),
                1e-10 * peaks.number(i, "amplitude"));
  }
}

// A flutter search and a sweep: whatever back-end ran, the reported point must be a neutral
// eigenvalue of the dense E-matrix problem at k_F, with V_F = nu_F / k_F (eq. 13).
TEST(CliRun, FlutterPointIsNeutralEigenvalue) {
  const std::string dir = scratch_dir("flutter");
  write_file(dir + "/case.toml", std::string(kSmallRow) + R"(
[mistuning]
kind = "rogue-blade"
property = "omega_alpha"
level = 0.03
blade = 2

[flutter]
k_min = 0.05
k_max = 3.0
k_points = 40

[rootlocus]
k_min = 0.05
k_max = 3.0
k_points = 12
)");
  const std::string out = dir + "/out";
  const Result r = run_cli({"run", dir + "/case.toml", "-o", out, "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Table f = read_table(out + "/flutter.csv");
  EXPECT_EQ(join_header(f.header), "parameter,value,k_F,nu_F,V_F,omega_F,dominant_r,status");
  ASSERT_EQ(f.rows.size(), 1u);
  EXPECT_EQ(f.text(0, "parameter"), "none");
  ASSERT_EQ(f.text(0, "status"), "flutter") << "this row flutters inside the k range";
  const double k_F = f.number(0, "k_F"), nu_F = f.number(0, "nu_F");
  EXPECT_NEAR(f.number(0, "V_F"), nu_F / k_F, 1e-14 * nu_F / k_F);
  EXPECT_EQ(f.number(0, "omega_F"), nu_F);

  BladeRow row = small_tuned_row();
  row = apply_deviations(row, BladeField::OmegaAlpha, rogue_blade_deviations(5, 2, 0.03));
  const EigenResult res = eigen_e_matrix(row, table_at(0.8, 40.0, k_F, 5, -0.2));
  double best = 1e300;
  for (const Eigenmode& m : res.modes)
    if (std::abs(m.frequency.nu_bar - nu_F) < 1e-6)
      best = std::min(best, std::abs(m.frequency.mu_bar));
  EXPECT_LE(best, 1e-9) << "no neutral eigenvalue with nu_bar = " << nu_F << " at k = " << k_F;

  // The root locus: every tracked branch at every k, the k grid ascending, both ends exact.
  const Table locus = read_table(out + "/eigenvalues.csv");
  ASSERT_GE(locus.rows.size(), 12u * 10u);
  EXPECT_EQ(locus.number(0, "k"), 0.05);
  EXPECT_EQ(locus.number(locus.rows.size() - 1, "k"), 3.0);
  EXPECT_EQ(locus.rows.size() % 10, 0u);  // 10 branches (5 blades x 2 DOFs)
}

TEST(CliRun, SweepWritesOneRowPerValue) {
  const std::string dir = scratch_dir("sweep");
  write_file(dir + "/case.toml", std::string(kSmallRow) + R"(
[sweep]
parameter = "damping"
values = [0.0, 0.01]
k_min = 0.05
k_max = 3.0
k_points = 30
)");
  const std::string out = dir + "/out";
  const Result r = run_cli({"run", dir + "/case.toml", "-o", out, "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Table f = read_table(out + "/flutter.csv");
  ASSERT_EQ(f.rows.size(), 2u);
  EXPECT_EQ(f.text(0, "parameter"), "damping");
  EXPECT_EQ(f.number(0, "value"), 0.0);
  EXPECT_EQ(f.number(1, "value"), 0.01);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string status = f.text(i, "status");
    EXPECT_TRUE(status == "flutter" || status == "stable-in-range" || status == "unstable-at-k-max")
        << status;
  }
  if (f.text(0, "status") == "flutter" && f.text(1, "status") == "flutter") {
    EXPECT_GT(f.number(1, "V_F"), f.number(0, "V_F")) << "damping raises the flutter speed";
  }
}

TEST(CliRun, ExistingOutputNeedsForce) {
  const std::string dir = scratch_dir("force");
  write_file(dir + "/case.toml", std::string(kSmallRow) + "\n[modes]\nk = [0.4, 0.8]\n");
  const std::string out = dir + "/out";
  ASSERT_EQ(run_cli({"run", dir + "/case.toml", "-o", out, "-q"}).status, 0);
  write_file(out + "/marker", "x");
  const Result again = run_cli({"run", dir + "/case.toml", "-o", out, "-q"});
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("already exists"), std::string::npos) << again.err;
  EXPECT_TRUE(fs::exists(out + "/marker")) << "an existing result must be left alone";
  const Result forced = run_cli({"run", dir + "/case.toml", "-o", out, "-q", "--force"});
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_FALSE(fs::exists(out + "/marker")) << "--force replaces the directory";
  EXPECT_EQ(read_table(out + "/eigenvalues.csv").rows.size(), 2u * 10u);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".out.partial"), std::string::npos)
        << "left behind: " << e.path();
}

TEST(CliRun, HelpOfEachCommand) {
  for (const char* cmd : {"run", "validate", "plot"}) {
    const Result r = run_cli({cmd, "--help"});
    EXPECT_EQ(r.status, 0) << cmd << ": " << r.err;
    EXPECT_NE(r.out.find(std::string("usage: bladerow ") + cmd), std::string::npos) << r.out;
  }
  const Result top = run_cli({"--help"});
  for (const char* cmd : {"aero", "run", "validate", "plot"})
    EXPECT_NE(top.out.find(cmd), std::string::npos) << top.out;
}

// `bladerow plot` with Debian's matplotlib: one root-locus and one mode-shape PNG.
TEST(CliRun, PlotMakesPngs) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no matplotlib (scripts/setup-debian.sh installs it)";
  const std::string dir = scratch_dir("plot");
  write_file(dir + "/case.toml", std::string(kSmallRow) + "\n[modes]\nk = 0.8\n");
  ASSERT_EQ(run_cli({"run", dir + "/case.toml", "-o", dir + "/res", "-q"}).status, 0);
  const Result r = run_cli({"plot", dir + "/res", "-o", dir + "/figs"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* png : {"res_rootlocus.png", "res_modeshape.png"}) {
    const std::string bytes = slurp(dir + "/figs/" + png);
    ASSERT_GT(bytes.size(), 1000u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
}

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
     {kC + "15: solver.method: 'fast' is not one of: automatic, e-matrix, physical, auto, dense, "
           "tuned, woodbury, krylov, schur, truncated"}},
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
