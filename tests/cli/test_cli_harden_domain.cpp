// Hardening (issue 13), session 6: the structural admissible domain through the tool and input
// files that are not plain files. Each hostile input: `validate` and `run` both exit 2 with the
// same located line naming the field and the value, nothing written; each value at a bound is
// accepted by validate and run without a non-finite number.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cli_cases.hpp"
#include "cli_process.hpp"

namespace bladerow::clitest {
namespace {

const std::string kModes = "\n[modes]\nk = 0.7\n";
const std::string kResponse =
    "\n[response]\nk = 1.0\nengine_orders = [1]\nomega_min = 0.9\nomega_max = 1.1\npoints = 9\n";

// A small row with [row] extra lines (`row_extra`), [blade] extra lines, then `tail`.
std::string row_case(const std::string& row_extra, const std::string& blade_extra,
                     const std::string& tail) {
  std::string c = small_row(4, blade_extra);
  c.insert(c.find("\n[blade]"), "\n" + row_extra);
  return c + tail;
}

struct Hostile {
  std::string what, text, field, value;
};

// validate and run: exit 2, the same one located line naming `field` and `value`, no output.
void expect_rejected_alike(const Hostile& h) {
  SCOPED_TRACE(h.what);
  const std::string dir = scratch_dir("domain");
  const std::string path = dir + "/case.toml";
  write_file(path, h.text);
  const Result v = run_cli({"validate", path});
  const Result r = run_cli({"run", path, "-o", dir + "/out", "--quiet"});
  EXPECT_EQ(v.status, 2) << v.err;
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(v.err, r.err);
  EXPECT_EQ(std::count(v.err.begin(), v.err.end(), '\n'), 1) << v.err;
  EXPECT_EQ(v.err.rfind(path + ":", 0), 0u) << v.err;
  EXPECT_NE(v.err.find(": " + h.field + ": "), std::string::npos) << v.err;
  EXPECT_NE(v.err.find(h.value), std::string::npos) << v.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST(CliHardenDomain, StructuralExtremesAreRejectedByValidateAsByRun) {
  // Each of these passed validate in session 5 and failed in run with a library message
  // ("eigen_tuned: eigen-solver failed", "frequency_from_gamma: gamma must be finite",
  // "DenseOperator: matrix is not finite", "singular system ... gamma = 0").
  const std::vector<Hostile> cases = {
      {"omega0 tiny", row_case("omega0 = 1e-300", "", kModes), "row.omega0", "1e-300"},
      {"omega0 subnormal", row_case("omega0 = 5e-324", "", kModes), "row.omega0", "4.94066e-324"},
      {"omega0 huge", row_case("omega0 = 1e300", "", kModes), "row.omega0", "1e+300"},
      {"mu huge", row_case("", "", kModes), "blade.mu", "1e+300"},
      {"mu subnormal", row_case("", "", kModes), "blade.mu", "4.94066e-324"},
      {"r_alpha huge", row_case("", "x_alpha = 1e153\n", kModes), "blade.r_alpha", "1e+154"},
      {"omega_h tiny", row_case("", "", kModes), "blade.omega_h", "1e-300"},
      {"zeta_h huge", row_case("", "zeta_h = 1e300\n", kModes), "blade.zeta_h", "1e+300"},
      {"near-singular mass matrix", row_case("", "x_alpha = 0.59999999999999\n", kModes),
       "blade.x_alpha", "0.6"},
      {"forcing tiny", row_case("", "", kResponse), "response.omega_min", "1e-300"},
      {"wake subnormal", row_case("", "", kResponse + "wake_amplitude = 5e-324\n"),
       "response.wake_amplitude", "4.9406564584124654e-324"},
      {"per-blade zeta_h",
       row_case("", "", kResponse) +
           "\n[mistuning]\nkind = \"explicit\"\nproperty = \"zeta_h\"\nvalues = [0, 1e300, 0, "
           "0]\n",
       "mistuning", "blade 1: zeta_h"},
      {"per-blade omega_alpha",
       row_case("", "", kModes) +
           "\n[mistuning]\nkind = \"explicit\"\nproperty = \"omega_alpha\"\nvalues = [1, "
           "5e-324, 1, 1]\n",
       "mistuning", "blade 1: omega_alpha"},
      {"sweep of mu",
       row_case("", "", "") +
           "\n[sweep]\nparameter = \"mu\"\nvalues = [60, 1e300]\nk_min = 0.2\nk_max = 1.5\n",
       "sweep.values", "1e+300"},
      {"rogue blade level",
       row_case("", "", kModes) +
           "\n[mistuning]\nkind = \"rogue-blade\"\nproperty = \"mu\"\nlevel = 1e7\nblade = 2\n",
       "mistuning", "blade 2: mu"},
  };
  // Substitutions of the base values for the cases that change a base key.
  for (Hostile h : cases) {
    const auto set = [&](const std::string& from, const std::string& to) {
      const auto at = h.text.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      h.text.replace(at, from.size(), to);
    };
    if (h.what == "mu huge") set("mu = 60.0", "mu = 1e300");
    if (h.what == "mu subnormal") set("mu = 60.0", "mu = 5e-324");
    if (h.what == "r_alpha huge") set("r_alpha = 0.6", "r_alpha = 1e154");
    if (h.what == "omega_h tiny") set("omega_h = 0.6", "omega_h = 1e-300");
    if (h.what == "forcing tiny") set("omega_min = 0.9", "omega_min = 1e-300");
    expect_rejected_alike(h);
  }
}

TEST(CliHardenDomain, ValuesAtTheBoundsRun) {
  const std::vector<std::string> cases = {
      row_case("", "zeta_h = 10.0\nzeta_alpha = 10.0\n", kModes),
      row_case("omega0 = 1e-99", "", kModes),  // with the blade's frequencies scaled below
      row_case("", "x_alpha = 0.5\n", kResponse + "wake_amplitude = 1e100\n"),
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::string text = cases[i];
    if (i == 1) {
      text.replace(text.find("omega_h = 0.6"), 13, "omega_h = 0.6e-99");
      text.replace(text.find("omega_alpha = 1.0"), 17, "omega_alpha = 1e-99");
    }
    SCOPED_TRACE(text);
    const std::string dir = scratch_dir("bound");
    write_file(dir + "/case.toml", text);
    EXPECT_EQ(run_cli({"validate", dir + "/case.toml"}).status, 0);
    const Result r = run_cli({"run", dir + "/case.toml", "-o", dir + "/out", "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    for (const auto& e : fs::directory_iterator(dir + "/out")) {
      if (e.path().extension() != ".csv") continue;
      const Table t = read_table(e.path().string());
      for (const auto& row : t.rows)
        for (const std::string& cell : row) {
          char* end = nullptr;
          const double v = std::strtod(cell.c_str(), &end);
          if (*end == '\0' && !cell.empty()) {
            EXPECT_TRUE(std::isfinite(v)) << e.path() << cell;
          }
        }
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
}

TEST(CliHardenDomain, InputsThatAreNotPlainFilesAreRefusedUpFront) {
  const std::string dir = scratch_dir("devices");
  const std::string fifo = dir + "/table.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& file : {std::string("/dev/zero"), fifo}) {
    SCOPED_TRACE(file);
    write_file(
        dir + "/case.toml",
        row_case("", "", kModes) + "\n[mistuning]\nkind = \"explicit\"\nfile = \"" + file + "\"\n");
    // Without the check: /dev/zero grew one endless line until bad_alloc, the FIFO blocked.
    const Result v = run_cli({"validate", dir + "/case.toml"});
    EXPECT_EQ(v.status, 2) << v.err;
    EXPECT_NE(v.err.find("mistuning.file: '" + file + "' is not a regular file"), std::string::npos)
        << v.err;
  }
  // The case file itself: /dev/zero is cut at the size limit; a pipe is read.
  const Result zero = run_cli({"validate", "/dev/zero"});
  EXPECT_EQ(zero.status, 2);
  EXPECT_EQ(zero.err, "/dev/zero: is longer than the 64 MiB a case file may have\n");
  write_file(dir + "/good.toml", row_case("", "", kModes));
  const std::string cmd = quoted(BLADEROW_CLI_PATH) + " validate /dev/stdin < " +
                          quoted(dir + "/good.toml") + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace bladerow::clitest
