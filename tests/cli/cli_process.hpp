#pragma once
// Helpers of the `bladerow run` / `validate` / `plot` tests: spawn the built tool through the
// shell, read CSV tables back, make scratch directories.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace bladerow::clitest {

namespace fs = std::filesystem;

struct Result {
  int status = -1;  // exit code, or -1 if the process did not exit normally
  std::string out, err;
};

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A fresh empty directory under the test temp dir (removed by the caller or left for CTest).
inline std::string scratch_dir(const std::string& tag) {
  std::string name = ::testing::TempDir() + "bladerow_cli_" + tag + "_XXXXXX";
  if (mkdtemp(name.data()) == nullptr) ADD_FAILURE() << "mkdtemp " << name;
  return name;
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// Runs `bladerow ARGS...` with stdout/stderr captured; stdin is /dev/null.
inline Result run_cli(const std::vector<std::string>& args) {
  const std::string dir = scratch_dir("io");
  const std::string out_file = dir + "/out", err_file = dir + "/err";
  std::string cmd = quoted(BLADEROW_CLI_PATH);
  for (const std::string& a : args) cmd += " " + quoted(a);
  cmd += " </dev/null >" + quoted(out_file) + " 2>" + quoted(err_file);
  const int raw = std::system(cmd.c_str());
  Result r;
  r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  std::error_code ec;
  fs::remove_all(dir, ec);
  return r;
}

/// A CSV table with a header row, every cell kept as text.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    for (std::size_t j = 0; j < header.size(); ++j)
      if (header[j] == name) return static_cast<int>(j);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double number(std::size_t row, const std::string& name) const {
    return std::strtod(rows.at(row).at(static_cast<std::size_t>(column(name))).c_str(), nullptr);
  }
  const std::string& text(std::size_t row, const std::string& name) const {
    return rows.at(row).at(static_cast<std::size_t>(column(name)));
  }
};

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

inline Table read_table(const std::string& path) {
  Table t;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::string line;
  if (std::getline(in, line)) t.header = split_csv_line(line);
  while (std::getline(in, line)) {
    t.rows.push_back(split_csv_line(line));
    EXPECT_EQ(t.rows.back().size(), t.header.size()) << path << ": " << line;
  }
  return t;
}

inline std::string join_header(const std::vector<std::string>& h) {
  std::string s;
  for (std::size_t i = 0; i < h.size(); ++i) s += (i ? "," : "") + h[i];
  return s;
}

}  // namespace bladerow::clitest
