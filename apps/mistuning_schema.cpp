// [mistuning] and [[mistuning]] of a case file (case_schema.hpp, docs/app.md "Case files"):
// generated kinds (alternating, random-normal, rogue-blade) and explicit per-blade values,
// inline or from a CSV table (blade_csv.hpp).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "blade_csv.hpp"
#include "case_schema.hpp"
#include "input_file.hpp"

namespace bladerow::cli {
namespace {

const std::vector<std::string> kKindNames = {"none", "alternating", "random-normal", "rogue-blade",
                                             "explicit"};
const std::vector<std::string> kScaleNames = {"relative", "absolute"};

/// The keys that apply to `kind`.
std::vector<std::string> keys_of(MistuningKind kind) {
  switch (kind) {
    case MistuningKind::None:
      break;
    case MistuningKind::Alternating:
      return {"kind", "property", "scale", "level"};
    case MistuningKind::RandomNormal:
      return {"kind", "property", "scale", "level", "seed"};
    case MistuningKind::RogueBlade:
      return {"kind", "property", "scale", "level", "blade"};
    case MistuningKind::Explicit:
      return {"kind", "property", "values", "file", "column"};
  }
  return {"kind"};
}

/// Keys that do not apply to the kind are an error where the kind is set (a variant that
/// changes the kind may leave the base's other keys behind: those are ignored).
void check_applicable(Reader& r, const Scope& s, MistuningKind kind, const std::string& kind_name,
                      bool& ok) {
  const int kind_layer = s.layer_of("kind");
  const std::vector<std::string> applies = keys_of(kind);
  for (const char* key :
       {"property", "scale", "level", "seed", "blade", "values", "file", "column"}) {
    const Found f = s.find(key);
    if (f && f.layer == kind_layer &&
        std::find(applies.begin(), applies.end(), key) == applies.end()) {
      r.error(f, s.field(key), "does not apply to kind '" + kind_name + "'");
      ok = false;
    }
  }
}

/// alternating, random-normal, rogue-blade: scale, level, seed, blade.
void read_generated(Reader& r, const Scope& s, const RunSpec& run, Mistuning& m, bool& ok) {
  if (const auto i = r.choice(s, "scale", false, kScaleNames))
    m.spec.scale = MistuningScaleFromString(kScaleNames[*i]);
  else if (s.find("scale"))
    ok = false;
  const bool random = m.spec.kind == MistuningKind::RandomNormal;
  if (const auto v = r.real(s, "level", true, random ? rule::non_negative : rule::any,
                            random ? "(sigma) must be >= 0" : "")) {
    m.spec.level = *v;
  } else {
    ok = false;
  }
  if (random && run.statistics) {  // a study seeds its samples by statistics.seed
    if (const Found f = s.find("seed")) {
      r.error(f, s.field("seed"), "does not apply in a [statistics] study (statistics.seed does)");
      ok = false;
    }
  } else if (random) {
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
}

/// explicit with inline `values` of one property.
void read_inline_values(Reader& r, const Scope& s, const RunSpec& run, Mistuning& m, bool& ok) {
  if (!s.find("property")) {
    r.missing(s, "property", "missing: which blade property 'values' sets");
    ok = false;
  }
  if (s.find("column")) {
    r.error(s.find("column"), s.field("column"), "only applies with 'file'");
    ok = false;
  }
  const auto values = r.real_list(s, "values", true, rule::any, "", kMaxBlades);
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
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

/// explicit from a CSV `file` (all its property columns, or `column` alone).
void read_table_file(Reader& r, const Scope& s, const RunSpec& run, Mistuning& m, bool& ok) {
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
  std::error_code ec;
  if (std::filesystem::is_directory(resolved, ec)) {
    r.error(s.find("file"), s.field("file"), "'" + resolved + "' is a directory, not a CSV file");
    ok = false;
    return;
  }
  // A device (/dev/zero), a FIFO (opening it blocks) or a huge file is refused before it is
  // opened (input_file.hpp).
  if (const std::string p = input_file_problem(resolved, "a CSV file", kMaxTableFileBytes);
      !p.empty() && p.rfind("cannot", 0) != 0) {
    r.error(s.find("file"), s.field("file"), "'" + resolved + "' " + p);
    ok = false;
    return;
  }
  if (!std::ifstream(resolved)) {
    r.error(s.find("file"), s.field("file"), "cannot read '" + resolved + "'");
    ok = false;
    return;
  }

  std::string problem;
  const auto columns = read_blade_csv({resolved, run.blades, column, m.spec.field}, problem);
  if (!columns) {
    r.problems().push_back(problem);
    ok = false;
    return;
  }
  m.table.insert(m.table.end(), columns->begin(), columns->end());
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
  check_applicable(r, s, m.spec.kind, kKindNames[*kind], ok);
  if (m.spec.kind == MistuningKind::None) return;

  if (s.find("property")) {
    if (const auto i = r.choice(s, "property", false, blade_field_names()))
      m.spec.field = BladeFieldFromString(blade_field_names()[*i]);
    else
      ok = false;
  }
  if (m.spec.kind != MistuningKind::Explicit) {
    read_generated(r, s, run, m, ok);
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
  if (has_values)
    read_inline_values(r, s, run, m, ok);
  else
    read_table_file(r, s, run, m, ok);
}

}  // namespace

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

}  // namespace bladerow::cli
