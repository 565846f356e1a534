#pragma once
// Reads the example inputs under examples/rotor12/ (key = value lines, '#' comments, numbers,
// "strings" and [lists]) into the library's model types, so the shipped files are exactly what
// the paper-reproduction tests run.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/structure/blade_row.hpp"

#ifndef BLADEROW_SOURCE_DIR
#error "BLADEROW_SOURCE_DIR must point at the repository root"
#endif

namespace bladerow::test {

class CaseInputs {
 public:
  explicit CaseInputs(const std::string& name)
      : path_(std::string(BLADEROW_SOURCE_DIR) + "/examples/rotor12/" + name) {
    std::ifstream in(path_);
    if (!in) throw std::runtime_error("cannot open " + path_);
    std::string line;
    while (std::getline(in, line)) {
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      const auto eq = line.find('=');
      if (eq == std::string::npos) continue;
      values_[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
    }
  }

  double number(const std::string& key) const { return parse(get(key)); }
  int integer(const std::string& key) const { return static_cast<int>(std::lround(number(key))); }
  std::string text(const std::string& key) const {
    const std::string v = get(key);
    if (v.size() < 2 || v.front() != '"' || v.back() != '"')
      throw std::runtime_error(path_ + ": " + key + " is not a string");
    return v.substr(1, v.size() - 2);
  }
  std::vector<double> numbers(const std::string& key) const {
    std::string v = get(key);
    if (v.size() < 2 || v.front() != '[' || v.back() != ']')
      throw std::runtime_error(path_ + ": " + key + " is not a list");
    std::vector<double> out;
    std::istringstream in(v.substr(1, v.size() - 2));
    std::string item;
    while (std::getline(in, item, ',')) out.push_back(parse(trim(item)));
    return out;
  }

  CascadeGeometry geometry() const {
    CascadeGeometry g;
    g.gap_chord = number("gap_chord");
    g.stagger = number("stagger_deg") * 3.14159265358979323846 / 180.0;
    return g;
  }

  /// The tuned row; `zeta` overrides zeta_h and zeta_alpha when >= 0.
  BladeRow tuned_row(double zeta = -1.0) const {
    BladeProperties b;
    b.mu = number("mu");
    b.r_alpha = number("r_alpha");
    b.x_alpha = number("x_alpha");
    b.a = number("a");
    b.omega_h = number("omega_h");
    b.omega_alpha = number("omega_alpha");
    b.zeta_h = zeta >= 0.0 ? zeta : number("zeta_h");
    b.zeta_alpha = zeta >= 0.0 ? zeta : number("zeta_alpha");
    return make_tuned_row(integer("blades"), b, DofModelFromString(text("dof")));
  }

 private:
  static std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
  }
  std::string get(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end()) throw std::runtime_error(path_ + ": missing key " + key);
    return it->second;
  }
  double parse(const std::string& v) const {
    std::size_t used = 0;
    const double x = std::stod(v, &used);
    if (used != v.size()) throw std::runtime_error(path_ + ": '" + v + "' is not a number");
    return x;
  }

  std::string path_;
  std::map<std::string, std::string> values_;
};

}  // namespace bladerow::test
