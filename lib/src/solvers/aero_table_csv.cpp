#include "bladerow/solvers/aero_table_csv.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace bladerow {

namespace {
const std::array<const char*, 12> kCoefficientColumns = {
    "l_hh_re", "l_hh_im", "l_ha_re", "l_ha_im", "l_ah_re", "l_ah_im",
    "l_aa_re", "l_aa_im", "l_wh_re", "l_wh_im", "l_wa_re", "l_wa_im"};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw std::invalid_argument(source + ":" + std::to_string(line) + ": " + what);
}

double parse_number(const std::string& text, const std::string& source, int line,
                    const std::string& column) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size()) {
    fail(source, line, "column " + column + ": '" + text + "' is not a number");
  }
  if (!std::isfinite(value)) fail(source, line, "column " + column + ": value is not finite");
  return value;
}

struct Row {
  int line;
  int r;
  double beta_deg;
  std::array<double, 12> values;
};
}  // namespace

AeroTable read_aero_table_csv(std::istream& in, double elastic_axis, const std::string& source) {
  if (!std::isfinite(elastic_axis)) {
    throw std::invalid_argument("read_aero_table_csv: elastic_axis must be finite");
  }
  std::string text;
  int line_no = 0;
  std::map<std::string, std::size_t> column_of;
  std::size_t columns = 0;
  bool have_header = false;
  std::vector<Row> rows;
  while (std::getline(in, text)) {
    ++line_no;
    const std::string line = trim(text);
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = split(line);
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string& name = fields[i];
        bool known = name == "r" || name == "beta_deg";
        for (const char* c : kCoefficientColumns) known = known || name == c;
        if (!known) fail(source, line_no, "unknown column '" + name + "'");
        if (column_of.count(name)) fail(source, line_no, "duplicate column '" + name + "'");
        column_of[name] = i;
      }
      if (!column_of.count("r")) fail(source, line_no, "missing column 'r'");
      for (const char* c : kCoefficientColumns) {
        if (!column_of.count(c)) fail(source, line_no, std::string("missing column '") + c + "'");
      }
      columns = fields.size();
      have_header = true;
      continue;
    }
    if (fields.size() != columns) {
      fail(source, line_no,
           "expected " + std::to_string(columns) + " fields, got " + std::to_string(fields.size()));
    }
    Row row{};
    row.line = line_no;
    const double r = parse_number(fields[column_of["r"]], source, line_no, "r");
    if (r != std::floor(r) || r < 0 || r > 1e9) {
      fail(source, line_no, "column r: '" + fields[column_of["r"]] + "' is not an integer >= 0");
    }
    row.r = static_cast<int>(r);
    row.beta_deg = column_of.count("beta_deg")
                       ? parse_number(fields[column_of["beta_deg"]], source, line_no, "beta_deg")
                       : NAN;
    for (std::size_t k = 0; k < kCoefficientColumns.size(); ++k) {
      row.values[k] = parse_number(fields[column_of[kCoefficientColumns[k]]], source, line_no,
                                   kCoefficientColumns[k]);
    }
    rows.push_back(row);
  }
  if (!have_header) throw std::invalid_argument(source + ": no header row");
  if (rows.empty()) throw std::invalid_argument(source + ": no data rows");

  const int n = static_cast<int>(rows.size());
  AeroTable table;
  table.elastic_axis = elastic_axis;
  table.per_r.resize(rows.size());
  std::vector<int> seen(rows.size(), 0);
  for (const Row& row : rows) {
    if (row.r >= n) {
      fail(source, row.line,
           "r = " + std::to_string(row.r) + " out of range: with " + std::to_string(n) +
               " rows r must be 0 .. " + std::to_string(n - 1));
    }
    if (seen[row.r]++) fail(source, row.line, "r = " + std::to_string(row.r) + " repeated");
    if (!std::isnan(row.beta_deg)) {
      const double expected = 360.0 * row.r / n;
      if (std::abs(row.beta_deg - expected) > 1e-6) {
        std::ostringstream os;
        os.precision(12);
        os << "beta_deg = " << row.beta_deg << " does not match 360 r / N = " << expected
           << " deg (N = " << n << ")";
        fail(source, row.line, os.str());
      }
    }
    const auto& v = row.values;
    AeroCoefficients& c = table.per_r[row.r];
    c.motion << std::complex<double>(v[0], v[1]), std::complex<double>(v[2], v[3]),
        std::complex<double>(v[4], v[5]), std::complex<double>(v[6], v[7]);
    c.wake << std::complex<double>(v[8], v[9]), std::complex<double>(v[10], v[11]);
  }
  return table;
}

AeroTable read_aero_table_csv_file(const std::string& path, double elastic_axis) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("read_aero_table_csv_file: cannot open '" + path + "'");
  return read_aero_table_csv(in, elastic_axis, path);
}

}  // namespace bladerow
