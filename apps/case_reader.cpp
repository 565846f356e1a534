// TOML case files -> Case (case_reader.hpp). toml++ (Debian's libtomlplusplus-dev) parses;
// everything else here is checking.
//
// Variants are read as layers: a variant's tables are looked up first, then the base file's,
// key by key (tables merge, values and arrays replace). The nodes keep their own source
// positions, so a message always points at the line that holds the offending text.
#include "case_reader.hpp"

#include "analysis_paths.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace bladerow::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;
// N: the fast paths run to 2^20 blades; what a dense analysis can hold is checked by
// check_paths (analysis_paths.hpp) against solver.memory_limit_gib.
constexpr int kMaxBlades = 1 << 20;
constexpr int kMaxThreads = 256;
constexpr int kMaxKPoints = 10000;
constexpr int kMaxResponsePoints = 1000000;

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date/time";
  }
}

int line_of(const toml::node& n) {
  return static_cast<int>(n.source().begin.line);
}

/// A value found in one of the layers of a scope.
struct Found {
  const toml::node* node = nullptr;
  int layer = -1;
  explicit operator bool() const { return node != nullptr; }
};

/// A table as seen through the layers (variant first, then base).
struct Scope {
  std::string path;                                        ///< dotted, for messages ("" = root)
  std::vector<std::pair<const toml::table*, int>> layers;  ///< (table, layer), priority order
  int anchor_line = 1;                                     ///< where "missing" is reported
  int anchor_layer = -1;                                   ///< and in which layer

  std::string field(const std::string& key) const { return path.empty() ? key : path + "." + key; }
  bool empty() const { return layers.empty(); }
  Found find(const std::string& key) const {
    for (const auto& [table, layer] : layers)
      if (const toml::node* n = table->get(key)) return {n, layer};
    return {};
  }
  /// The layer that holds `key`, or -1.
  int layer_of(const std::string& key) const { return find(key).layer; }
};

struct Number {
  double value = 0.0;
  int line = 0;
  int layer = -1;
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::vector<std::string>& problems() { return problems_; }

  /// The run being read: its variant name (for messages) and the layer index of the variant.
  void set_variant(const std::string& name, int layer) {
    variant_ = name;
    variant_layer_ = layer;
  }

  void error(int line, const std::string& field, const std::string& what, int layer) {
    std::string message = file_ + ":" + std::to_string(line) + ": " + field + ": " + what;
    if (layer >= 0 && layer == variant_layer_) message += " [variant '" + variant_ + "']";
    if (std::find(problems_.begin(), problems_.end(), message) == problems_.end())
      problems_.push_back(message);
  }
  void error(const Found& f, const std::string& field, const std::string& what) {
    error(line_of(*f.node), field, what, f.layer);
  }
  void error(const Number& n, const std::string& field, const std::string& what) {
    error(n.line, field, what, n.layer);
  }
  void missing(const Scope& s, const std::string& key, const std::string& what = "") {
    error(s.anchor_line, s.field(key), what.empty() ? "missing (required)" : what, s.anchor_layer);
  }

  /// Unknown keys in every layer of `s`.
  void check_keys(const Scope& s, const std::vector<std::string>& allowed) {
    for (const auto& [table, layer] : s.layers) check_keys(*table, s.path, allowed, layer);
  }
  void check_keys(const toml::table& table, const std::string& path,
                  const std::vector<std::string>& allowed, int layer) {
    for (const auto& [key, node] : table) {
      const std::string k(key.str());
      if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
      std::string what = "unknown key '" + k + "'";
      std::string best;
      int best_d = 3;
      for (const std::string& a : allowed) {
        const int d = edit_distance(k, a);
        if (d < best_d) best_d = d, best = a;
      }
      what += best.empty() ? " (expected one of: " + join(allowed) + ")"
                           : " (did you mean '" + best + "'?)";
      error(static_cast<int>(key.source().begin.line), path.empty() ? k : path + "." + k, what,
            layer);
      (void)node;
    }
  }

  /// The sub-table `key` of `s`, merged over layers; an error if it is there but not a table.
  Scope child(const Scope& s, const std::string& key) {
    Scope c;
    c.path = s.field(key);
    c.anchor_line = s.anchor_line;
    c.anchor_layer = s.anchor_layer;
    bool first = true;
    for (const auto& [table, layer] : s.layers) {
      const toml::node* n = table->get(key);
      if (n == nullptr) continue;
      if (const toml::table* t = n->as_table()) {
        // "missing" is reported at the lowest layer's table (the base file's, usually): that
        // is where the field belongs, and the message is then the same for every variant.
        c.anchor_line = line_of(*t), c.anchor_layer = layer;
        c.layers.emplace_back(t, layer);
        first = false;
        continue;
      }
      if (first) error(line_of(*n), c.path, "must be a table, got " + type_name(*n), layer);
      break;  // a value hides the tables below it
    }
    return c;
  }

  std::optional<Number> number(const Scope& s, const std::string& key, bool required) {
    const Found f = s.find(key);
    if (!f) {
      if (required) missing(s, key);
      return std::nullopt;
    }
    return number_node(*f.node, s.field(key), f.layer);
  }

  std::optional<Number> number_node(const toml::node& n, const std::string& field, int layer) {
    double v = 0.0;
    if (const auto* d = n.as_floating_point()) {
      v = d->get();
    } else if (const auto* i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else {
      error(line_of(n), field, "must be a number, got " + type_name(n), layer);
      return std::nullopt;
    }
    if (!std::isfinite(v)) {
      error(line_of(n), field, "must be a finite number, got " + fmt(v), layer);
      return std::nullopt;
    }
    return Number{v, line_of(n), layer};
  }

  /// A number that must satisfy `ok`; `rule` says what is admissible ("must be > 0").
  template <typename Pred>
  std::optional<double> real(const Scope& s, const std::string& key, bool required, Pred ok,
                             const std::string& rule) {
    const auto n = number(s, key, required);
    if (!n) return std::nullopt;
    if (!ok(n->value)) {
      error(*n, s.field(key), rule + ", got " + fmt(n->value));
      return std::nullopt;
    }
    return n->value;
  }

  std::optional<long long> integer(const Scope& s, const std::string& key, bool required,
                                   long long lo, long long hi) {
    const Found f = s.find(key);
    if (!f) {
      if (required) missing(s, key);
      return std::nullopt;
    }
    return integer_node(*f.node, s.field(key), f.layer, lo, hi);
  }

  std::optional<long long> integer_node(const toml::node& n, const std::string& field, int layer,
                                        long long lo, long long hi) {
    const auto* i = n.as_integer();
    if (i == nullptr) {
      std::string what = "must be an integer, got " + type_name(n);
      if (const auto* d = n.as_floating_point()) what += " (" + fmt(d->get()) + ")";
      error(line_of(n), field, what, layer);
      return std::nullopt;
    }
    const long long v = i->get();
    if (v < lo || v > hi) {
      error(line_of(n), field,
            "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                std::to_string(v),
            layer);
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> text(const Scope& s, const std::string& key, bool required) {
    const Found f = s.find(key);
    if (!f) {
      if (required) missing(s, key);
      return std::nullopt;
    }
    if (const auto* str = f.node->as_string()) return str->get();
    error(f, s.field(key), "must be a string, got " + type_name(*f.node));
    return std::nullopt;
  }

  std::optional<bool> boolean(const Scope& s, const std::string& key) {
    const Found f = s.find(key);
    if (!f) return std::nullopt;
    if (const auto* b = f.node->as_boolean()) return b->get();
    error(f, s.field(key), "must be true or false, got " + type_name(*f.node));
    return std::nullopt;
  }

  /// One of `names` (a string); the index into names.
  std::optional<std::size_t> choice(const Scope& s, const std::string& key, bool required,
                                    const std::vector<std::string>& names) {
    const auto t = text(s, key, required);
    if (!t) return std::nullopt;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (*t == names[i]) return i;
    error(s.find(key), s.field(key), "'" + *t + "' is not one of: " + join(names));
    return std::nullopt;
  }

  /// A number or an array of numbers (each checked with `ok`).
  template <typename Pred>
  std::optional<std::vector<double>> real_list(const Scope& s, const std::string& key,
                                               bool required, Pred ok, const std::string& rule,
                                               std::size_t max_size) {
    const Found f = s.find(key);
    if (!f) {
      if (required) missing(s, key);
      return std::nullopt;
    }
    std::vector<const toml::node*> items;
    if (const auto* a = f.node->as_array()) {
      for (const toml::node& n : *a) items.push_back(&n);
      if (items.empty() || items.size() > max_size) {
        error(f, s.field(key),
              "must list 1 to " + std::to_string(max_size) + " values, got " +
                  std::to_string(items.size()));
        return std::nullopt;
      }
    } else {
      items.push_back(f.node);
    }
    std::vector<double> values;
    bool good = true;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string field =
          s.field(key) + (f.node->is_array() ? "[" + std::to_string(i) + "]" : "");
      const auto n = number_node(*items[i], field, f.layer);
      if (!n) {
        good = false;
        continue;
      }
      if (!ok(n->value)) {
        error(*n, field, rule + ", got " + fmt(n->value));
        good = false;
        continue;
      }
      values.push_back(n->value);
    }
    if (!good) return std::nullopt;
    return values;
  }

  std::optional<std::vector<long long>> integer_list(const Scope& s, const std::string& key,
                                                     bool required, long long lo, long long hi) {
    const Found f = s.find(key);
    if (!f) {
      if (required) missing(s, key);
      return std::nullopt;
    }
    std::vector<const toml::node*> items;
    if (const auto* a = f.node->as_array()) {
      for (const toml::node& n : *a) items.push_back(&n);
      if (items.empty()) {
        error(f, s.field(key), "must list at least one value");
        return std::nullopt;
      }
    } else {
      items.push_back(f.node);
    }
    std::vector<long long> values;
    bool good = true;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string field =
          s.field(key) + (f.node->is_array() ? "[" + std::to_string(i) + "]" : "");
      const auto v = integer_node(*items[i], field, f.layer, lo, hi);
      if (v) {
        values.push_back(*v);
      } else {
        good = false;
      }
    }
    if (!good) return std::nullopt;
    return values;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::string variant_;
  int variant_layer_ = -1;
  std::vector<std::string> problems_;
};

// ---- the sections -------------------------------------------------------------------------

const std::vector<std::string> kRootKeys = {
    "title", "description", "row",     "blade",    "mistuning", "aero",    "solver",
    "modes", "rootlocus",   "flutter", "response", "sweep",     "variants"};
const std::vector<std::string> kVariantKeys = {"name",      "label",   "row",      "blade",
                                               "mistuning", "aero",    "solver",   "modes",
                                               "rootlocus", "flutter", "response", "sweep"};
const std::vector<std::string> kDofNames = {"coupled", "torsion-only", "bending-only"};
const std::vector<std::string> kKindNames = {"none", "alternating", "random-normal", "rogue-blade",
                                             "explicit"};
const std::vector<std::string> kScaleNames = {"relative", "absolute"};
const std::vector<std::string> kSpacingNames = {"logarithmic", "linear"};
const std::vector<std::string> kFieldNames = {"mu",      "r_alpha",     "x_alpha", "a",
                                              "omega_h", "omega_alpha", "zeta_h",  "zeta_alpha"};

bool positive(double v) {
  return v > 0.0;
}
bool non_negative(double v) {
  return v >= 0.0;
}
bool any(double) {
  return true;
}

void read_row(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const Scope s = r.child(root, "row");
  if (s.empty()) {
    r.missing(root, "row", "missing table [row] (blades, gap_chord, stagger_deg, dof)");
    ok = false;
    return;
  }
  r.check_keys(s, {"blades", "gap_chord", "stagger_deg", "dof", "omega0"});
  if (const auto n = r.integer(s, "blades", true, 2, kMaxBlades))
    run.blades = static_cast<int>(*n);
  else
    ok = false;
  if (const auto v = r.real(s, "gap_chord", true, positive, "must be > 0"))
    run.geometry.gap_chord = *v;
  else
    ok = false;
  if (const auto v = r.real(
          s, "stagger_deg", true, [](double x) { return std::abs(x) < 90.0; },
          "must satisfy |stagger_deg| < 90")) {
    run.stagger_deg = *v;
    run.geometry.stagger = *v * kPi / 180.0;
  } else {
    ok = false;
  }
  if (const auto i = r.choice(s, "dof", true, kDofNames))
    run.dof = DofModelFromString(kDofNames[*i]);
  else
    ok = false;
  if (s.find("omega0")) {
    if (const auto v = r.real(s, "omega0", false, positive, "must be > 0"))
      run.omega0 = *v;
    else
      ok = false;
  }
}

void read_blade(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const Scope s = r.child(root, "blade");
  if (s.empty()) {
    r.missing(root, "blade", "missing table [blade] (mu, r_alpha, omega_h, omega_alpha, ...)");
    ok = false;
    return;
  }
  r.check_keys(s, kFieldNames);
  BladeProperties& b = run.blade;
  const auto get = [&](const char* key, bool required, auto pred, const char* rule, double& out) {
    if (!s.find(key) && !required) return;
    if (const auto v = r.real(s, key, required, pred, rule))
      out = *v;
    else
      ok = false;
  };
  get("mu", true, positive, "must be > 0", b.mu);
  get("r_alpha", true, positive, "must be > 0", b.r_alpha);
  get("x_alpha", false, any, "", b.x_alpha);
  get("a", false, any, "", b.a);
  get("omega_h", true, positive, "must be > 0", b.omega_h);
  get("omega_alpha", true, positive, "must be > 0", b.omega_alpha);
  get("zeta_h", false, non_negative, "must be >= 0", b.zeta_h);
  get("zeta_alpha", false, non_negative, "must be >= 0", b.zeta_alpha);
  if (ok && !(b.r_alpha * b.r_alpha > b.x_alpha * b.x_alpha)) {
    const Found f = s.find("x_alpha") ? s.find("x_alpha") : s.find("r_alpha");
    r.error(f, s.field(s.find("x_alpha") ? "x_alpha" : "r_alpha"),
            "the section mass matrix must be positive definite: need r_alpha^2 > x_alpha^2 "
            "(r_alpha = " +
                fmt(b.r_alpha) + ", x_alpha = " + fmt(b.x_alpha) + ")");
    ok = false;
  }
}

/// A CSV table of per-blade values: optional `blade` column, then blade-field columns.
/// `only_column` non-empty: read that column alone (other columns ignored).
/// Problems are reported as `CSVFILE:LINE: column X: what is wrong`.
bool read_blade_csv(Reader& r, const std::string& path, int blades, const std::string& only_column,
                    BladeField only_field, Mistuning& m) {
  std::ifstream in(path);
  const auto fail = [&](int line, const std::string& what) {
    r.problems().push_back(path + ":" + std::to_string(line) + ": " + what);
    return false;
  };
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  const auto split = [](const std::string& s) {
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
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos ||
        line[line.find_first_not_of(" \t")] == '#')
      continue;
    header = split(line);
    break;
  }
  if (header.empty()) return fail(line_no, "no header row");
  int blade_col = -1;
  std::vector<std::pair<int, BladeField>> columns;
  for (std::size_t j = 0; j < header.size(); ++j) {
    const std::string& h = header[j];
    if (h == "blade") {
      blade_col = static_cast<int>(j);
    } else if (!only_column.empty()) {
      if (h == only_column) columns.emplace_back(static_cast<int>(j), only_field);
    } else {
      try {
        columns.emplace_back(static_cast<int>(j), BladeFieldFromString(h));
      } catch (const std::invalid_argument&) {
        return fail(line_no, "column '" + h + "' is not a blade property (expected blade, " +
                                 join(kFieldNames) + ")");
      }
    }
  }
  if (columns.empty())
    return fail(line_no, only_column.empty() ? "no blade-property column"
                                             : "no column named '" + only_column + "'");
  std::vector<std::vector<double>> values(columns.size(), std::vector<double>(blades, 0.0));
  std::vector<bool> seen(blades, false);
  int rows = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      return fail(line_no, std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    const auto parse = [&](int col, double& v) {
      const std::string& c = cells[static_cast<std::size_t>(col)];
      char* end = nullptr;
      v = c.empty() ? 0.0 : std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size())
        return fail(line_no, "column " + header[static_cast<std::size_t>(col)] + ": '" + c +
                                 "' is not a number");
      if (!std::isfinite(v))
        return fail(line_no, "column " + header[static_cast<std::size_t>(col)] + ": '" + c +
                                 "' is not finite");
      return true;
    };
    int s = rows;
    if (blade_col >= 0) {
      double v = 0.0;
      if (!parse(blade_col, v)) return false;
      if (v != std::floor(v) || v < 0 || v >= blades)
        return fail(line_no, "column blade: " + cells[static_cast<std::size_t>(blade_col)] +
                                 " is not a blade index in [0, " + std::to_string(blades - 1) +
                                 "]");
      s = static_cast<int>(v);
    }
    if (s >= blades)
      return fail(line_no, "more than " + std::to_string(blades) + " data rows (N = blades)");
    if (seen[static_cast<std::size_t>(s)])
      return fail(line_no, "blade " + std::to_string(s) + " listed twice");
    seen[static_cast<std::size_t>(s)] = true;
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (!parse(columns[c].first, values[c][static_cast<std::size_t>(s)])) return false;
    ++rows;
  }
  if (rows != blades)
    return fail(line_no, std::to_string(rows) + " data rows, need one per blade (" +
                             std::to_string(blades) + ")");
  for (std::size_t c = 0; c < columns.size(); ++c)
    m.table.emplace_back(columns[c].second, values[c]);
  return true;
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

void read_one_mistuning(Reader& r, const Scope& s, const RunSpec& run, Mistuning& m, bool& ok) {
  r.check_keys(s,
               {"kind", "property", "scale", "level", "seed", "blade", "values", "file", "column"});
  const auto kind = r.choice(s, "kind", true, kKindNames);
  if (!kind) {
    ok = false;
    return;
  }
  m.spec.kind = MistuningKindFromString(kKindNames[*kind]);
  const int kind_layer = s.layer_of("kind");
  // Keys that do not apply to the kind are an error where the kind is set (a variant that
  // changes the kind may leave the base's other keys behind: those are ignored).
  std::vector<std::string> applies = {"kind"};
  switch (m.spec.kind) {
    case MistuningKind::None:
      break;
    case MistuningKind::Alternating:
      applies = {"kind", "property", "scale", "level"};
      break;
    case MistuningKind::RandomNormal:
      applies = {"kind", "property", "scale", "level", "seed"};
      break;
    case MistuningKind::RogueBlade:
      applies = {"kind", "property", "scale", "level", "blade"};
      break;
    case MistuningKind::Explicit:
      applies = {"kind", "property", "values", "file", "column"};
      break;
  }
  for (const char* key :
       {"property", "scale", "level", "seed", "blade", "values", "file", "column"}) {
    const Found f = s.find(key);
    if (f && f.layer == kind_layer &&
        std::find(applies.begin(), applies.end(), key) == applies.end()) {
      r.error(f, s.field(key), "does not apply to kind '" + kKindNames[*kind] + "'");
      ok = false;
    }
  }
  if (m.spec.kind == MistuningKind::None) return;

  const bool generated = m.spec.kind != MistuningKind::Explicit;
  if (s.find("property")) {
    if (const auto i = r.choice(s, "property", false, kFieldNames))
      m.spec.field = BladeFieldFromString(kFieldNames[*i]);
    else
      ok = false;
  }
  if (generated) {
    if (const auto i = r.choice(s, "scale", false, kScaleNames))
      m.spec.scale = MistuningScaleFromString(kScaleNames[*i]);
    else if (s.find("scale"))
      ok = false;
    const bool random = m.spec.kind == MistuningKind::RandomNormal;
    if (const auto v = r.real(s, "level", true, random ? non_negative : any,
                              random ? "(sigma) must be >= 0" : "")) {
      m.spec.level = *v;
    } else {
      ok = false;
    }
    if (random) {
      if (const auto v = r.integer(s, "seed", true, 0, std::numeric_limits<long long>::max()))
        m.spec.seed = static_cast<std::uint64_t>(*v);
      else
        ok = false;
    }
    if (m.spec.kind == MistuningKind::RogueBlade && run.blades >= 2) {
      if (const auto v = r.integer(s, "blade", true, 0, run.blades - 1))
        m.spec.blade = static_cast<int>(*v);
      else
        ok = false;
    }
    return;
  }
  // Explicit: inline values of one property, or a CSV file.
  const bool has_values = static_cast<bool>(s.find("values"));
  const bool has_file = static_cast<bool>(s.find("file"));
  if (has_values == has_file) {
    r.error(s.anchor_line, s.path, "an explicit mistuning needs exactly one of 'values' and 'file'",
            s.anchor_layer);
    ok = false;
    return;
  }
  if (has_values) {
    if (!s.find("property")) {
      r.missing(s, "property", "missing: which blade property 'values' sets");
      ok = false;
    }
    if (s.find("column")) {
      r.error(s.find("column"), s.field("column"), "only applies with 'file'");
      ok = false;
    }
    const auto values = r.real_list(s, "values", true, any, "", kMaxBlades);
    if (!values) {
      ok = false;
      return;
    }
    if (run.blades >= 2 && static_cast<int>(values->size()) != run.blades) {
      r.error(s.find("values"), s.field("values"),
              "must list one value per blade: " + std::to_string(run.blades) + " values, got " +
                  std::to_string(values->size()));
      ok = false;
      return;
    }
    m.spec.values = *values;
    m.table.emplace_back(m.spec.field, *values);
    return;
  }
  const auto file = r.text(s, "file", true);
  if (!file) {
    ok = false;
    return;
  }
  std::string column;
  if (s.find("column")) {
    const auto c = r.text(s, "column", false);
    if (!c) {
      ok = false;
      return;
    }
    column = *c;
    if (!s.find("property")) {
      try {
        m.spec.field = BladeFieldFromString(column);
      } catch (const std::invalid_argument&) {
        r.missing(
            s, "property",
            "missing: column '" + column + "' is not a property name, say which property it sets");
        ok = false;
        return;
      }
    }
  } else if (s.find("property")) {
    column = ToString(m.spec.field);  // the property's own column
  }
  if (run.blades < 2) return;  // reported with [row]
  const std::string resolved =
      (!file->empty() && file->front() == '/') ? *file : directory_of(r.file()) + *file;
  m.file = resolved;
  if (!std::ifstream(resolved)) {
    r.error(s.find("file"), s.field("file"), "cannot read '" + resolved + "'");
    ok = false;
    return;
  }
  if (!read_blade_csv(r, resolved, run.blades, column, m.spec.field, m)) ok = false;
}

void read_mistuning(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const Found f = root.find("mistuning");
  if (!f) return;
  if (const auto* array = f.node->as_array()) {
    int i = 0;
    for (const toml::node& item : *array) {
      const std::string path = "mistuning[" + std::to_string(i++) + "]";
      const auto* t = item.as_table();
      if (t == nullptr) {
        r.error(line_of(item), path, "must be a table, got " + type_name(item), f.layer);
        ok = false;
        continue;
      }
      Scope s;
      s.path = path;
      s.layers.emplace_back(t, f.layer);
      s.anchor_line = line_of(*t);
      s.anchor_layer = f.layer;
      Mistuning m;
      read_one_mistuning(r, s, run, m, ok);
      run.mistuning.push_back(m);
    }
    return;
  }
  const Scope s = r.child(root, "mistuning");
  if (s.empty()) {
    ok = false;  // not a table: reported by child()
    return;
  }
  Mistuning m;
  read_one_mistuning(r, s, run, m, ok);
  run.mistuning.push_back(m);
}

void read_aero_and_solver(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const Scope aero = r.child(root, "aero");
  r.check_keys(aero, {"terms"});
  if (aero.find("terms")) {
    if (const auto t = r.integer(aero, "terms", false, 0, 400))
      run.aero.terms = static_cast<int>(*t);
    else
      ok = false;
  }
  const Scope solver = r.child(root, "solver");
  r.check_keys(solver, {"method", "threads", "memory_limit_gib"});
  if (solver.find("method")) {
    if (const auto i = r.choice(solver, "method", false, solver_method_names())) {
      const std::string& name = solver_method_names()[*i];
      run.solver_spec.method = name;
      // The flutter engine's eigen-solver; "dense" is the library's physical formulation.
      if (name == "e-matrix")
        run.solver = SolverMethod::EMatrix;
      else if (name == "physical" || name == "dense")
        run.solver = SolverMethod::Physical;
      else if (name == "tuned")
        run.solver = SolverMethod::Tuned;
      else
        run.solver = SolverMethod::Automatic;
      if (name != "automatic" && name != "auto" && !run.solver_spec.dense_formulation())
        run.solver_spec.forced = SolverChoiceFromString(name);
    } else {
      ok = false;
    }
  }
  if (solver.find("threads")) {
    if (const auto t = r.integer(solver, "threads", false, 1, kMaxThreads))
      run.solver_spec.threads = static_cast<int>(*t);
    else
      ok = false;
  }
  if (solver.find("memory_limit_gib")) {
    if (const auto v = r.real(solver, "memory_limit_gib", false, positive, "must be > 0"))
      run.solver_spec.memory_limit_gib = *v;
    else
      ok = false;
  }
}

bool read_k_range(Reader& r, const Scope& s, KRange& range) {
  bool ok = true;
  if (const auto v = r.real(s, "k_min", true, positive, "must be > 0"))
    range.k_min = *v;
  else
    ok = false;
  if (const auto v = r.real(s, "k_max", true, positive, "must be > 0"))
    range.k_max = *v;
  else
    ok = false;
  if (ok && !(range.k_max > range.k_min)) {
    r.error(s.find("k_max"), s.field("k_max"),
            "must be > k_min (" + fmt(range.k_min) + "), got " + fmt(range.k_max));
    ok = false;
  }
  if (s.find("k_points")) {
    if (const auto n = r.integer(s, "k_points", false, 2, kMaxKPoints))
      range.k_points = static_cast<int>(*n);
    else
      ok = false;
  }
  if (s.find("spacing")) {
    if (const auto i = r.choice(s, "spacing", false, kSpacingNames))
      range.logarithmic = *i == 0;
    else
      ok = false;
  }
  return ok;
}

void read_analyses(Reader& r, const Scope& root, RunSpec& run, bool& ok) {
  const std::vector<std::string> range_keys = {"k_min", "k_max", "k_points", "spacing"};
  if (const Scope s = r.child(root, "modes"); !s.empty()) {
    r.check_keys(s, {"k", "count"});
    ModesAnalysis a;
    if (const auto k = r.real_list(s, "k", true, positive, "must be > 0", 1000))
      a.k = *k;
    else
      ok = false;
    if (s.find("count") && run.blades >= 2) {
      const long long modes = static_cast<long long>(run.blades) * dofs_per_blade(run.dof);
      if (const auto n = r.integer(s, "count", false, 1, modes))
        a.count = static_cast<int>(*n);
      else
        ok = false;
    }
    run.modes = a;
  }
  if (const Scope s = r.child(root, "rootlocus"); !s.empty()) {
    r.check_keys(s, range_keys);
    RootLocusAnalysis a;
    ok &= read_k_range(r, s, a.range);
    run.rootlocus = a;
  }
  if (const Scope s = r.child(root, "flutter"); !s.empty()) {
    r.check_keys(s, range_keys);
    FlutterAnalysis a;
    ok &= read_k_range(r, s, a.range);
    run.flutter = a;
  }
  if (const Scope s = r.child(root, "response"); !s.empty()) {
    r.check_keys(
        s, {"k", "engine_orders", "omega_min", "omega_max", "points", "refine", "wake_amplitude"});
    ResponseAnalysis a;
    if (const auto v = r.real(s, "k", true, positive, "must be > 0"))
      a.k = *v;
    else
      ok = false;
    if (run.blades >= 2) {
      if (const auto orders = r.integer_list(s, "engine_orders", true, 0, run.blades - 1)) {
        std::set<long long> unique(orders->begin(), orders->end());
        if (unique.size() != orders->size()) {
          r.error(s.find("engine_orders"), s.field("engine_orders"), "lists an engine order twice");
          ok = false;
        }
        for (const long long o : *orders) a.engine_orders.push_back(static_cast<int>(o));
      } else {
        ok = false;
      }
    }
    if (const auto v = r.real(s, "omega_min", true, positive, "must be > 0"))
      a.omega_min = *v;
    else
      ok = false;
    if (const auto v = r.real(s, "omega_max", true, positive, "must be > 0"))
      a.omega_max = *v;
    else
      ok = false;
    if (a.omega_min > 0 && a.omega_max > 0 && !(a.omega_max > a.omega_min)) {
      r.error(s.find("omega_max"), s.field("omega_max"),
              "must be > omega_min (" + fmt(a.omega_min) + "), got " + fmt(a.omega_max));
      ok = false;
    }
    if (s.find("points")) {
      if (const auto n = r.integer(s, "points", false, 2, kMaxResponsePoints))
        a.points = static_cast<int>(*n);
      else
        ok = false;
    }
    if (const auto b = r.boolean(s, "refine"))
      a.refine = *b;
    else if (s.find("refine"))
      ok = false;
    if (s.find("wake_amplitude")) {
      if (const auto v = r.real(s, "wake_amplitude", false, positive, "must be > 0"))
        a.wake_amplitude = *v;
      else
        ok = false;
    }
    run.response = a;
  }
  if (const Scope s = r.child(root, "sweep"); !s.empty()) {
    std::vector<std::string> keys = range_keys;
    keys.insert(keys.end(), {"parameter", "values"});
    r.check_keys(s, keys);
    SweepAnalysis a;
    if (const auto i = r.choice(s, "parameter", true, sweep_parameter_names()))
      a.parameter = static_cast<SweepParameter>(*i);
    else
      ok = false;
    if (const auto v = r.real_list(s, "values", true, any, "", 10000))
      a.values = *v;
    else
      ok = false;
    ok &= read_k_range(r, s, a.range);
    run.sweep = a;
  }

  const int count = run.modes.has_value() + run.rootlocus.has_value() + run.flutter.has_value() +
                    run.response.has_value() + run.sweep.has_value();
  if (count == 0) {
    r.error(root.anchor_line, root.path.empty() ? "case" : root.path,
            "no analysis: add at least one of [modes], [rootlocus], [flutter], [response], [sweep]",
            root.anchor_layer);
    ok = false;
  }
  const auto line_of_table = [&](const char* key) { return root.find(key); };
  if (run.modes && run.rootlocus) {
    r.error(
        line_of_table("rootlocus"), root.field("rootlocus"),
        "[modes] and [rootlocus] both write eigenvalues.csv: use one per case (or per variant)");
    ok = false;
  }
  if (run.flutter && run.sweep) {
    r.error(line_of_table("sweep"), root.field("sweep"),
            "[flutter] and [sweep] both write flutter.csv: use one per case (or per variant)");
    ok = false;
  }
}

/// Checks that need the whole run: the rows the library will build.
void check_rows(Reader& r, const Scope& root, const RunSpec& run, bool ok) {
  if (!ok) return;  // the row is incomplete: its own errors say why
  const Found blade_table = root.find("blade");
  const Found mistuning_table = root.find("mistuning");
  const Found where = mistuning_table ? mistuning_table : blade_table;
  try {
    const BladeRow row = build_row(run);
    if (run.solver == SolverMethod::Tuned && !is_tuned(row)) {
      r.error(root.find("solver"), root.field("solver.method"),
              "'tuned' needs a tuned row, but the mistuning makes the blades differ");
    }
    const Scope solver = r.child(root, "solver");
    for (const PathProblem& p : check_paths(run, row)) {
      const Found at = p.key == "solver.method" ? solver.find("method") : root.find(p.key);
      r.error(at ? at : root.find("row"), root.field(p.key), p.what);
    }
  } catch (const std::invalid_argument& e) {
    r.error(where, mistuning_table ? "mistuning" : "blade",
            std::string("the row is not admissible: ") + e.what());
    return;
  }
  if (!run.sweep) return;
  const Scope s = r.child(root, "sweep");
  if (run.sweep->parameter == SweepParameter::MistuningLevel && swept_mistuning_index(run) < 0) {
    r.error(s.find("parameter"), s.field("parameter"),
            "'mistuning-level' needs exactly one alternating, random-normal or rogue-blade "
            "mistuning in the case");
    return;
  }
  const Found values = s.find("values");
  for (const double v : run.sweep->values) {
    try {
      const BladeRow row = sweep_row(run, run.sweep->parameter, v);
      if (run.solver == SolverMethod::Tuned && !is_tuned(row)) {
        r.error(values, s.field("values"),
                "value " + fmt(v) + " gives a mistuned row, but solver.method is 'tuned'");
        return;
      }
    } catch (const std::invalid_argument& e) {
      r.error(values, s.field("values"),
              "value " + fmt(v) + " gives a row that is not admissible: " + e.what());
      return;
    }
  }
}

RunSpec read_run(Reader& r, const Scope& root, bool& ok) {
  RunSpec run;
  read_row(r, root, run, ok);
  read_blade(r, root, run, ok);
  read_mistuning(r, root, run, ok);
  read_aero_and_solver(r, root, run, ok);
  read_analyses(r, root, run, ok);
  check_rows(r, root, run, ok);
  return run;
}

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  if (!std::isalnum(static_cast<unsigned char>(name.front()))) return false;
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-' &&
        c != '+')
      return false;
  return true;
}

}  // namespace

CaseError::CaseError(const std::vector<std::string>& problems)
    : UsageError([&] {
        std::string s;
        for (std::size_t i = 0; i < problems.size(); ++i) s += (i ? "\n" : "") + problems[i];
        return s;
      }()),
      problems_(problems) {}

Case read_case(const std::string& path) {
  Case c;
  c.path = path;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CaseError({path + ": cannot read the case file"});
    std::ostringstream text;
    text << in.rdbuf();
    c.text = text.str();
  }
  toml::table doc;
  try {
    doc = toml::parse(c.text, path);
  } catch (const toml::parse_error& e) {
    throw CaseError({path + ":" + std::to_string(e.source().begin.line) +
                     ": toml: " + std::string(e.description())});
  }

  Reader r(path);
  Scope root;
  root.layers.emplace_back(&doc, 1);
  r.check_keys(doc, "", kRootKeys, 1);
  if (const auto t = r.text(root, "title", false)) c.title = *t;
  if (const auto t = r.text(root, "description", false)) c.description = *t;

  const toml::node* variants = doc.get("variants");
  if (variants == nullptr) {
    bool ok = true;
    RunSpec run = read_run(r, root, ok);
    c.runs.push_back(std::move(run));
  } else if (const auto* array = variants->as_array(); array == nullptr || array->empty()) {
    r.error(line_of(*variants), "variants",
            array ? "must list at least one [[variants]] table"
                  : "must be an array of tables ([[variants]]), got " + type_name(*variants),
            1);
  } else {
    c.has_variants = true;
    std::set<std::string> names;
    int i = 0;
    for (const toml::node& item : *array) {
      const std::string path_i = "variants[" + std::to_string(i++) + "]";
      const auto* t = item.as_table();
      if (t == nullptr) {
        r.error(line_of(item), path_i, "must be a table, got " + type_name(item), 1);
        continue;
      }
      r.check_keys(*t, path_i, kVariantKeys, 0);
      Scope one;
      one.path = path_i;
      one.layers.emplace_back(t, 0);
      one.anchor_line = line_of(*t);
      one.anchor_layer = 0;
      const auto name = r.text(one, "name", true);
      std::string shown = name.value_or(path_i);
      if (name && !valid_name(*name)) {
        r.error(one.find("name"), one.field("name"),
                "'" + *name +
                    "' is not a folder name: letters, digits, '.', '_', '-', '+', "
                    "starting with a letter or digit, at most 64 characters");
      } else if (name && !names.insert(*name).second) {
        r.error(one.find("name"), one.field("name"), "'" + *name + "' is used by two variants");
      }
      const auto label = r.text(one, "label", false);
      r.set_variant(shown, 0);
      Scope merged;
      merged.layers.emplace_back(t, 0);
      merged.layers.emplace_back(&doc, 1);  // anchor: line 1 of the base file
      bool ok = true;
      RunSpec run = read_run(r, merged, ok);
      run.name = shown;
      run.label = label.value_or(shown);
      c.runs.push_back(std::move(run));
    }
  }
  if (!r.problems().empty()) {
    // In file order (problems in other files, e.g. a CSV table, after those of the case).
    std::vector<std::string> sorted = r.problems();
    const std::string prefix = path + ":";
    const auto line = [&](const std::string& m) {
      if (m.rfind(prefix, 0) != 0) return std::numeric_limits<long>::max();
      return std::strtol(m.c_str() + prefix.size(), nullptr, 10);
    };
    std::stable_sort(sorted.begin(), sorted.end(),
                     [&](const std::string& a, const std::string& b) { return line(a) < line(b); });
    throw CaseError(sorted);
  }
  return c;
}

}  // namespace bladerow::cli
