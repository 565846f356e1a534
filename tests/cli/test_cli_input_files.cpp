// Input files as users hand them over (issue 13, "CSV usability"): a UTF-8 byte-order mark at
// the start of a blade CSV or of the case file (as spreadsheets and some editors write it) is
// not part of the text; a duplicated CSV column is an error; a directory given as the case file
// or as the blade CSV is reported as such. Every rejected input: exit status 2, one line on
// stderr naming the file (and the field), nothing on stdout, nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli_process.hpp"

namespace {

using namespace bladerow::clitest;

const char* kBom = "\xEF\xBB\xBF";

// A four-blade row whose explicit mistuning is read from blades.csv (line 13: the file key).
const char* kCsvCase =
    "[row]\n"                   // 1
    "blades = 4\n"              // 2
    "gap_chord = 1.0\n"         // 3
    "stagger_deg = 30.0\n"      // 4
    "dof = \"torsion-only\"\n"  // 5
    "[blade]\n"                 // 6
    "mu = 100.0\n"              // 7
    "r_alpha = 0.5\n"           // 8
    "omega_h = 0.5\n"           // 9
    "omega_alpha = 1.0\n"       // 10
    "[mistuning]\n"             // 11
    "kind = \"explicit\"\n"     // 12
    "file = \"blades.csv\"\n"   // 13
    "[modes]\n"                 // 14
    "k = 0.5\n";                // 15

const char* kFrequencies = "blade,omega_alpha\n0,1.01\n1,0.99\n2,1.02\n3,0.98\n";

/// The lines of a text (a last line without '\n' counts).
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

/// The names in `dir`.
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// `run CASE -o DIR/out` and `validate CASE` both reject the case with exactly one stderr line
/// holding every piece of `expected`, print nothing on stdout, and write nothing into `dir`.
void expect_rejected(const std::string& dir, const std::string& case_path,
                     const std::vector<std::string>& expected) {
  const std::vector<std::string> before = listing(dir);
  for (const char* command : {"run", "validate"}) {
    SCOPED_TRACE(command);
    std::vector<std::string> args = {command, case_path};
    if (std::string(command) == "run") args.insert(args.end(), {"-o", dir + "/out"});
    const Result r = run_cli(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");
    ASSERT_EQ(lines_of(r.err).size(), 1u) << r.err;
    for (const std::string& e : expected)
      EXPECT_NE(r.err.find(e), std::string::npos) << "stderr lacks '" << e << "':\n" << r.err;
    EXPECT_EQ(listing(dir), before) << "something was written or removed";
  }
}

TEST(CliInputFiles, BladeCsvWithByteOrderMarkIsRead) {
  const std::string dir = scratch_dir("csvbom");
  write_file(dir + "/case.toml", kCsvCase);
  write_file(dir + "/blades.csv", std::string(kBom) + kFrequencies);
  const Result r = run_cli({"run", dir + "/case.toml", "-o", dir + "/out", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Table blades = read_table(dir + "/out/blades.csv");
  ASSERT_EQ(blades.rows.size(), 4u);
  EXPECT_EQ(blades.text(0, "omega_alpha"), "1.01");
  EXPECT_EQ(blades.text(3, "omega_alpha"), "0.98");
}

TEST(CliInputFiles, CaseFileWithByteOrderMarkIsReadAndNotRecorded) {
  const std::string dir = scratch_dir("tomlbom");
  write_file(dir + "/case.toml", std::string(kBom) + kCsvCase);
  write_file(dir + "/blades.csv", kFrequencies);
  const Result v = run_cli({"validate", dir + "/case.toml"});
  EXPECT_EQ(v.status, 0) << v.err;
  const Result r = run_cli({"run", dir + "/case.toml", "-o", dir + "/out", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(dir + "/out/results.json").find(kBom), std::string::npos)
      << "the byte-order mark was recorded in results.json";
  // Line numbers are unchanged: a bad value on line 7 is reported there.
  const std::string bad_dir = scratch_dir("tomlbombad");
  std::string bad = kCsvCase;
  bad.replace(bad.find("mu = 100.0"), 10, "mu = -1.0");
  write_file(bad_dir + "/case.toml", std::string(kBom) + bad);
  write_file(bad_dir + "/blades.csv", kFrequencies);
  expect_rejected(bad_dir, bad_dir + "/case.toml", {"case.toml:7: blade.mu: must be > 0"});
}

TEST(CliInputFiles, DuplicatedCsvColumnIsAnError) {
  const std::string dir = scratch_dir("csvdup");
  write_file(dir + "/case.toml", kCsvCase);
  write_file(dir + "/blades.csv",
             "blade,omega_alpha,omega_alpha\n0,1.01,1\n1,0.99,1\n2,1.02,1\n3,0.98,1\n");
  expect_rejected(dir, dir + "/case.toml",
                  {dir + "/blades.csv:1:", "column 'omega_alpha' appears twice (columns 2 and 3)"});
  // The same property under its two names.
  write_file(dir + "/blades.csv", "blade,a,elastic_axis\n0,0,0\n1,0,0\n2,0,0\n3,0,0\n");
  expect_rejected(dir, dir + "/case.toml",
                  {dir + "/blades.csv:1:", "columns 'a' and 'elastic_axis' both set a"});
  // A duplicated blade column.
  write_file(dir + "/blades.csv", "blade,omega_alpha,blade\n0,1,0\n1,1,1\n2,1,2\n3,1,3\n");
  expect_rejected(dir, dir + "/case.toml",
                  {dir + "/blades.csv:1:", "column 'blade' appears twice (columns 1 and 3)"});
}

TEST(CliInputFiles, DirectoryAsCaseFileIsReportedAsSuch) {
  const std::string dir = scratch_dir("casedir");
  fs::create_directory(dir + "/case.toml");
  expect_rejected(dir, dir + "/case.toml", {dir + "/case.toml: is a directory, not a case file"});
}

TEST(CliInputFiles, DirectoryAsBladeCsvIsReportedAsSuch) {
  const std::string dir = scratch_dir("csvdir");
  write_file(dir + "/case.toml", kCsvCase);
  fs::create_directory(dir + "/blades.csv");
  expect_rejected(dir, dir + "/case.toml",
                  {dir + "/case.toml:13: mistuning.file:", "blades.csv' is a directory"});
}

}  // namespace
