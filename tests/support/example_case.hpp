#pragma once
// Reads a shipped case file (examples/<folder>/<name>.toml) for the tests and benchmarks, so
// that the numbers they run are the ones the examples ship. A minimal reader of the subset the
// examples use: [table] headers, key = value lines (numbers, "strings", [number lists]),
// """multi-line strings""" (skipped), '#' comments, and the [[variants]] array whose entries
// may override a table with an inline table (mistuning = { level = 0.01 }). The CLI's own
// validating reader is apps/toml_reader.* (not linked into the tests).
//
// Keys are "table.key" ("row.blades", "blade.mu", "modes.k"); a variant's override of
// `blade = { zeta_h = 0.002 }` is its key "blade.zeta_h".
#include <cmath>
#include <cstddef>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/structure/blade_row.hpp"

#ifndef BLADEROW_EXAMPLES_DIR
#error "BLADEROW_EXAMPLES_DIR must point at the repository's examples/ folder"
#endif

namespace bladerow::test {

class ExampleCase {
 public:
  /// examples/<path>, e.g. ExampleCase("rotor12/fig04.toml").
  explicit ExampleCase(const std::string& path)
      : path_(std::string(BLADEROW_EXAMPLES_DIR) + "/" + path) {
    std::ifstream in(path_);
    if (!in) throw std::runtime_error("cannot open " + path_);
    std::string line, table;
    std::map<std::string, std::string>* values = &base_;
    while (std::getline(in, line)) {
      line = trim(strip_comment(line));
      if (line.empty()) continue;
      if (line == "[[variants]]") {
        variants_.emplace_back();
        values = &variants_.back();
        table.clear();
        continue;
      }
      if (line.front() == '[') {
        if (line.back() != ']') fail("bad table header '" + line + "'");
        table = trim(line.substr(1, line.size() - 2)) + ".";
        continue;
      }
      const auto eq = line.find('=');
      if (eq == std::string::npos) fail("no '=' in '" + line + "'");
      const std::string key = table + trim(line.substr(0, eq));
      const std::string value = trim(line.substr(eq + 1));
      if (value.rfind("\"\"\"", 0) == 0) {  // multi-line string: skipped to its closing quotes
        while (value.find("\"\"\"", 3) == std::string::npos && std::getline(in, line) &&
               line.find("\"\"\"") == std::string::npos) {
        }
        continue;
      }
      if (value.size() >= 2 && value.front() == '{' && value.back() == '}') {
        std::istringstream items(value.substr(1, value.size() - 2));
        std::string item;
        while (std::getline(items, item, ',')) {
          const auto e = item.find('=');
          if (e == std::string::npos) fail("no '=' in inline table item '" + item + "'");
          (*values)[key + "." + trim(item.substr(0, e))] = trim(item.substr(e + 1));
        }
        continue;
      }
      (*values)[key] = value;
    }
  }

  int variants() const { return static_cast<int>(variants_.size()); }
  /// Whether the base case sets `key`.
  bool has(const std::string& key) const { return base_.count(key) != 0; }

  /// The base case's value, or variant v's override of it (v >= 0).
  double number(const std::string& key, int v = -1) const { return parse(get(key, v)); }
  int integer(const std::string& key, int v = -1) const {
    return static_cast<int>(std::lround(number(key, v)));
  }
  std::string text(const std::string& key, int v = -1) const {
    const std::string s = get(key, v);
    if (s.size() < 2 || s.front() != '"' || s.back() != '"') fail(key + " is not a string");
    return s.substr(1, s.size() - 2);
  }
  std::vector<double> numbers(const std::string& key, int v = -1) const {
    const std::string s = get(key, v);
    if (s.size() < 2 || s.front() != '[' || s.back() != ']') fail(key + " is not a list");
    std::vector<double> out;
    std::istringstream in(s.substr(1, s.size() - 2));
    std::string item;
    while (std::getline(in, item, ',')) out.push_back(parse(trim(item)));
    return out;
  }
  /// `key` of every variant in order (the base value where a variant does not override it).
  std::vector<double> per_variant(const std::string& key) const {
    std::vector<double> out;
    for (int v = 0; v < variants(); ++v) out.push_back(number(key, v));
    return out;
  }

  /// [row] gap_chord and stagger_deg.
  CascadeGeometry geometry() const {
    CascadeGeometry g;
    g.gap_chord = number("row.gap_chord");
    g.stagger = number("row.stagger_deg") * 3.14159265358979323846 / 180.0;
    return g;
  }

  /// [blade] (or variant v's).
  BladeProperties blade(int v = -1) const {
    BladeProperties b;
    b.mu = number("blade.mu", v);
    b.r_alpha = number("blade.r_alpha", v);
    b.x_alpha = number("blade.x_alpha", v);
    b.a = number("blade.a", v);
    b.omega_h = number("blade.omega_h", v);
    b.omega_alpha = number("blade.omega_alpha", v);
    b.zeta_h = number("blade.zeta_h", v);
    b.zeta_alpha = number("blade.zeta_alpha", v);
    return b;
  }

  /// The tuned row of [row] and [blade]; `zeta` overrides zeta_h and zeta_alpha when >= 0.
  BladeRow tuned_row(double zeta = -1.0) const {
    BladeProperties b = blade();
    if (zeta >= 0.0) b.zeta_h = b.zeta_alpha = zeta;
    return make_tuned_row(integer("row.blades"), b, DofModelFromString(text("row.dof")));
  }

 private:
  static std::string strip_comment(const std::string& s) {
    bool quoted = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '"') quoted = !quoted;
      if (s[i] == '#' && !quoted) return s.substr(0, i);
    }
    return s;
  }
  static std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": " + what);
  }
  std::string get(const std::string& key, int v) const {
    if (v >= 0) {
      if (v >= variants()) fail("no variant " + std::to_string(v));
      const auto& over = variants_[static_cast<std::size_t>(v)];
      const auto it = over.find(key);
      if (it != over.end()) return it->second;
    }
    const auto it = base_.find(key);
    if (it == base_.end()) fail("missing key " + key);
    return it->second;
  }
  double parse(const std::string& s) const {
    std::size_t used = 0;
    const double x = std::stod(s, &used);
    if (used != s.size()) fail("'" + s + "' is not a number");
    return x;
  }

  std::string path_;
  std::map<std::string, std::string> base_;
  std::vector<std::map<std::string, std::string>> variants_;
};

}  // namespace bladerow::test
