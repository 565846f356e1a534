// The generic validating TOML reader (toml_reader.hpp).
#include "toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bladerow::cli {
namespace {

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

}  // namespace

std::string join_names(const std::vector<std::string>& items, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

std::string message_number(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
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

Found Scope::find(const std::string& key) const {
  for (const auto& [table, layer] : layers)
    if (const toml::node* n = table->get(key)) return {n, layer};
  return {};
}

void Reader::error(int line, const std::string& field, const std::string& what, int layer) {
  std::string message = file_ + ":" + std::to_string(line) + ": " + field + ": " + what;
  if (layer >= 0 && layer == variant_layer_) message += " [variant '" + variant_ + "']";
  if (std::find(problems_.begin(), problems_.end(), message) == problems_.end())
    problems_.push_back(message);
}

void Reader::missing(const Scope& s, const std::string& key, const std::string& what) {
  error(s.anchor_line, s.field(key), what.empty() ? "missing (required)" : what, s.anchor_layer);
}

void Reader::check_keys(const Scope& s, const std::vector<std::string>& allowed) {
  for (const auto& [table, layer] : s.layers) check_keys(*table, s.path, allowed, layer);
}

void Reader::check_keys(const toml::table& table, const std::string& path,
                        const std::vector<std::string>& allowed, int layer) {
  for (const auto& entry : table) {
    const toml::key& key = entry.first;
    const std::string k(key.str());
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string what = "unknown key '" + k + "'";
    std::string best;
    int best_d = 3;
    for (const std::string& a : allowed) {
      const int d = edit_distance(k, a);
      if (d < best_d) best_d = d, best = a;
    }
    what += best.empty() ? " (expected one of: " + join_names(allowed) + ")"
                         : " (did you mean '" + best + "'?)";
    error(static_cast<int>(key.source().begin.line), path.empty() ? k : path + "." + k, what,
          layer);
  }
}

Scope Reader::child(const Scope& s, const std::string& key) {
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

std::optional<Number> Reader::number(const Scope& s, const std::string& key, bool required) {
  const Found f = s.find(key);
  if (!f) {
    if (required) missing(s, key);
    return std::nullopt;
  }
  return number_node(*f.node, s.field(key), f.layer);
}

std::optional<Number> Reader::number_node(const toml::node& n, const std::string& field,
                                          int layer) {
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
    error(line_of(n), field, "must be a finite number, got " + message_number(v), layer);
    return std::nullopt;
  }
  return Number{v, line_of(n), layer};
}

std::optional<long long> Reader::integer(const Scope& s, const std::string& key, bool required,
                                         long long lo, long long hi) {
  const Found f = s.find(key);
  if (!f) {
    if (required) missing(s, key);
    return std::nullopt;
  }
  return integer_node(*f.node, s.field(key), f.layer, lo, hi);
}

std::optional<long long> Reader::integer_node(const toml::node& n, const std::string& field,
                                              int layer, long long lo, long long hi) {
  const auto* i = n.as_integer();
  if (i == nullptr) {
    std::string what = "must be an integer, got " + type_name(n);
    if (const auto* d = n.as_floating_point()) what += " (" + message_number(d->get()) + ")";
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

std::optional<std::string> Reader::text(const Scope& s, const std::string& key, bool required) {
  const Found f = s.find(key);
  if (!f) {
    if (required) missing(s, key);
    return std::nullopt;
  }
  if (const auto* str = f.node->as_string()) return str->get();
  error(f, s.field(key), "must be a string, got " + type_name(*f.node));
  return std::nullopt;
}

std::optional<bool> Reader::boolean(const Scope& s, const std::string& key) {
  const Found f = s.find(key);
  if (!f) return std::nullopt;
  if (const auto* b = f.node->as_boolean()) return b->get();
  error(f, s.field(key), "must be true or false, got " + type_name(*f.node));
  return std::nullopt;
}

std::optional<std::size_t> Reader::choice(const Scope& s, const std::string& key, bool required,
                                          const std::vector<std::string>& names) {
  const auto t = text(s, key, required);
  if (!t) return std::nullopt;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (*t == names[i]) return i;
  error(s.find(key), s.field(key), "'" + *t + "' is not one of: " + join_names(names));
  return std::nullopt;
}

std::optional<std::vector<long long>> Reader::integer_list(const Scope& s, const std::string& key,
                                                           bool required, long long lo,
                                                           long long hi) {
  const auto items = list_items(s, key, required, 0);
  if (!items) return std::nullopt;
  const Found f = s.find(key);
  std::vector<long long> values;
  bool good = true;
  for (std::size_t i = 0; i < items->size(); ++i) {
    const auto v = integer_node(*(*items)[i], item_field(s, key, f, i), f.layer, lo, hi);
    if (v)
      values.push_back(*v);
    else
      good = false;
  }
  if (!good) return std::nullopt;
  return values;
}

std::optional<std::vector<const toml::node*>> Reader::list_items(const Scope& s,
                                                                 const std::string& key,
                                                                 bool required,
                                                                 std::size_t max_size) {
  const Found f = s.find(key);
  if (!f) {
    if (required) missing(s, key);
    return std::nullopt;
  }
  std::vector<const toml::node*> items;
  const auto* a = f.node->as_array();
  if (a == nullptr) return std::vector<const toml::node*>{f.node};
  for (const toml::node& n : *a) items.push_back(&n);
  if (max_size == 0 && items.empty()) {
    error(f, s.field(key), "must list at least one value");
    return std::nullopt;
  }
  if (max_size > 0 && (items.empty() || items.size() > max_size)) {
    error(f, s.field(key),
          "must list 1 to " + std::to_string(max_size) + " values, got " +
              std::to_string(items.size()));
    return std::nullopt;
  }
  return items;
}

std::string Reader::item_field(const Scope& s, const std::string& key, const Found& f,
                               std::size_t i) {
  return s.field(key) + (f.node->is_array() ? "[" + std::to_string(i) + "]" : "");
}

}  // namespace bladerow::cli
