// Per-blade CSV tables (blade_csv.hpp).
#include "blade_csv.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bladerow::cli {
namespace {

// A UTF-8 byte-order mark, as spreadsheets write it at the start of a CSV file: not part of the
// first column's name.
constexpr char kUtf8Bom[] = "\xEF\xBB\xBF";

/// The cells of one line, trimmed of blanks; a trailing ',' gives a last empty cell.
std::vector<std::string> split_cells(const std::string& s) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream is(s);
  while (std::getline(is, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t\r");
    const auto b = cell.find_last_not_of(" \t\r");
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!s.empty() && s.back() == ',') cells.emplace_back();
  return cells;
}

/// A column of blade-property values: its index in the header and the property.
struct Column {
  int index = 0;
  BladeField field = BladeField::OmegaAlpha;
};

/// One pass over the file; the first problem ends it.
class BladeCsvParser {
 public:
  explicit BladeCsvParser(const BladeCsvRequest& request) : req_(request), in_(request.path) {}

  std::optional<BladeColumns> parse(std::string& problem) {
    const bool ok = read_header() && map_columns() && read_rows();
    problem = problem_;
    if (!ok) return std::nullopt;
    BladeColumns out;
    for (std::size_t c = 0; c < columns_.size(); ++c)
      out.emplace_back(columns_[c].field, std::move(values_[c]));
    return out;
  }

 private:
  bool fail(const std::string& what) {
    problem_ = req_.path + ":" + std::to_string(line_no_) + ": " + what;
    return false;
  }

  bool read_header() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_no_;
      if (line_no_ == 1 && line.rfind(kUtf8Bom, 0) == 0) line.erase(0, sizeof(kUtf8Bom) - 1);
      if (line.find_first_not_of(" \t\r") == std::string::npos ||
          line[line.find_first_not_of(" \t")] == '#')
        continue;
      header_ = split_cells(line);
      break;
    }
    if (header_.empty()) return fail("no header row");
    return true;
  }

  /// The `blade` column and the property columns of the header.
  bool map_columns() {
    for (std::size_t j = 0; j < header_.size(); ++j) {
      const std::string& h = header_[j];
      const int index = static_cast<int>(j);
      if (h == "blade") {
        blade_col_ = index;
      } else if (!req_.only_column.empty()) {
        if (h == req_.only_column) columns_.push_back({index, req_.only_field});
      } else {
        try {
          columns_.push_back({index, BladeFieldFromString(h)});
        } catch (const std::invalid_argument&) {
          return fail("column '" + h + "' is not a blade property (expected blade, " +
                      join_field_names() + ")");
        }
      }
    }
    if (!unique_columns()) return false;
    if (columns_.empty())
      return fail(req_.only_column.empty() ? "no blade-property column"
                                           : "no column named '" + req_.only_column + "'");
    values_.assign(columns_.size(), std::vector<double>(static_cast<std::size_t>(req_.blades)));
    return true;
  }

  /// No column name twice (a later column would silently replace an earlier one), no two
  /// property columns setting the same property ("a" and its alias "elastic_axis").
  bool unique_columns() {
    for (std::size_t j = 0; j < header_.size(); ++j)
      for (std::size_t i = 0; i < j; ++i)
        if (!header_[j].empty() && header_[i] == header_[j])
          return fail("column '" + header_[j] + "' appears twice (columns " +
                      std::to_string(i + 1) + " and " + std::to_string(j + 1) + ")");
    for (std::size_t c = 0; c < columns_.size(); ++c)
      for (std::size_t b = 0; b < c; ++b)
        if (columns_[b].field == columns_[c].field)
          return fail("columns '" + header_[static_cast<std::size_t>(columns_[b].index)] +
                      "' and '" + header_[static_cast<std::size_t>(columns_[c].index)] +
                      "' both set " + ToString(columns_[c].field));
    return true;
  }

  bool read_rows() {
    std::vector<bool> seen(static_cast<std::size_t>(req_.blades), false);
    int rows = 0;
    std::string line;
    while (std::getline(in_, line)) {
      ++line_no_;
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      const std::vector<std::string> cells = split_cells(line);
      if (cells.size() != header_.size())
        return fail(std::to_string(cells.size()) + " cells, the header has " +
                    std::to_string(header_.size()));
      int s = rows;
      if (blade_col_ >= 0 && !blade_index(cells, s)) return false;
      if (s >= req_.blades)
        return fail("more than " + std::to_string(req_.blades) + " data rows (N = blades)");
      if (seen[static_cast<std::size_t>(s)])
        return fail("blade " + std::to_string(s) + " listed twice");
      seen[static_cast<std::size_t>(s)] = true;
      for (std::size_t c = 0; c < columns_.size(); ++c)
        if (!number(cells, columns_[c].index, values_[c][static_cast<std::size_t>(s)]))
          return false;
      ++rows;
    }
    if (rows != req_.blades)
      return fail(std::to_string(rows) + " data rows, need one per blade (" +
                  std::to_string(req_.blades) + ")");
    return true;
  }

  /// The blade column's index of this row, in [0, N-1].
  bool blade_index(const std::vector<std::string>& cells, int& s) {
    double v = 0.0;
    if (!number(cells, blade_col_, v)) return false;
    if (v != std::floor(v) || v < 0 || v >= req_.blades)
      return fail("column blade: " + cells[static_cast<std::size_t>(blade_col_)] +
                  " is not a blade index in [0, " + std::to_string(req_.blades - 1) + "]");
    s = static_cast<int>(v);
    return true;
  }

  /// The finite number in cell `col`.
  bool number(const std::vector<std::string>& cells, int col, double& v) {
    const std::string& c = cells[static_cast<std::size_t>(col)];
    const std::string& name = header_[static_cast<std::size_t>(col)];
    char* end = nullptr;
    v = c.empty() ? 0.0 : std::strtod(c.c_str(), &end);
    if (c.empty() || end != c.c_str() + c.size())
      return fail("column " + name + ": '" + c + "' is not a number");
    if (!std::isfinite(v)) return fail("column " + name + ": '" + c + "' is not finite");
    return true;
  }

  static std::string join_field_names() {
    std::string s;
    for (const std::string& n : blade_field_names()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }

  const BladeCsvRequest& req_;
  std::ifstream in_;
  int line_no_ = 0;
  std::vector<std::string> header_;
  int blade_col_ = -1;
  std::vector<Column> columns_;
  std::vector<std::vector<double>> values_;
  std::string problem_;
};

}  // namespace

const std::vector<std::string>& blade_field_names() {
  static const std::vector<std::string> names = {"mu",      "r_alpha",     "x_alpha", "a",
                                                 "omega_h", "omega_alpha", "zeta_h",  "zeta_alpha"};
  return names;
}

std::optional<BladeColumns> read_blade_csv(const BladeCsvRequest& request, std::string& problem) {
  return BladeCsvParser(request).parse(problem);
}

}  // namespace bladerow::cli
