// TOML case files -> Case (case_reader.hpp): the file, its syntax (toml++, Debian's
// libtomlplusplus-dev), the base case or its [[variants]], and the order of the messages.
// What each section admits is the case schema (case_schema.hpp); the typed look-ups are
// toml_reader.hpp's.
#include "case_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "case_schema.hpp"
#include "input_file.hpp"

namespace bladerow::cli {
namespace {

constexpr char kUtf8Bom[] = "\xEF\xBB\xBF";

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  if (!std::isalnum(static_cast<unsigned char>(name.front()))) return false;
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-' &&
        c != '+')
      return false;
  return true;
}

/// The file's text without a UTF-8 byte-order mark (as some editors write it; it is not part
/// of the TOML and is not recorded in results.json), or a CaseError.
std::string read_text(const std::string& path) {
  // A pipe (/dev/stdin) is read; a directory, or anything longer than the limit (a huge file,
  // /dev/zero) is refused.
  const std::string problem = input_file_problem(path, "a case file", kMaxCaseFileBytes, true);
  if (!problem.empty() && problem.rfind("cannot", 0) != 0) throw CaseError({path + ": " + problem});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError({path + ": cannot read the case file"});
  std::string s;
  char chunk[65536];
  while (s.size() <= kMaxCaseFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    s.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (s.size() > kMaxCaseFileBytes)
    throw CaseError({path + ": is longer than the " + std::to_string(kMaxCaseFileBytes >> 20) +
                     " MiB a case file may have"});
  if (s.rfind(kUtf8Bom, 0) == 0) s.erase(0, sizeof(kUtf8Bom) - 1);
  return s;
}

toml::table parse(const std::string& text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw CaseError({path + ":" + std::to_string(e.source().begin.line) +
                     ": toml: " + std::string(e.description())});
  }
}

/// One [[variants]] table `t` (index i) over the base file `doc`; appends its run to c.runs.
void read_variant(Reader& r, const toml::table& doc, const toml::table& t, int i,
                  std::set<std::string>& names, Case& c) {
  const std::string path_i = "variants[" + std::to_string(i) + "]";
  r.check_keys(t, path_i, variant_keys(), 0);
  Scope one;
  one.path = path_i;
  one.layers.emplace_back(&t, 0);
  one.anchor_line = line_of(t);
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
  merged.layers.emplace_back(&t, 0);
  merged.layers.emplace_back(&doc, 1);  // anchor: line 1 of the base file
  bool ok = true;
  RunSpec run = read_run(r, merged, ok);
  run.name = shown;
  run.label = label.value_or(shown);
  c.runs.push_back(std::move(run));
}

/// The runs of the file: the base case alone, or one per variant.
void read_runs(Reader& r, const toml::table& doc, Case& c) {
  Scope root;
  root.layers.emplace_back(&doc, 1);
  const toml::node* variants = doc.get("variants");
  if (variants == nullptr) {
    bool ok = true;
    c.runs.push_back(read_run(r, root, ok));
    return;
  }
  const auto* array = variants->as_array();
  if (array == nullptr || array->empty()) {
    r.error(line_of(*variants), "variants",
            array ? "must list at least one [[variants]] table"
                  : "must be an array of tables ([[variants]]), got " + type_name(*variants),
            1);
    return;
  }
  c.has_variants = true;
  std::set<std::string> names;
  int i = 0;
  for (const toml::node& item : *array) {
    const auto* t = item.as_table();
    if (t == nullptr)
      r.error(line_of(item), "variants[" + std::to_string(i) + "]",
              "must be a table, got " + type_name(item), 1);
    else
      read_variant(r, doc, *t, i, names, c);
    ++i;
  }
}

/// The problems in file order (problems in other files, e.g. a CSV table, after those of
/// the case).
std::vector<std::string> in_file_order(std::vector<std::string> problems, const std::string& path) {
  const std::string prefix = path + ":";
  const auto line = [&](const std::string& m) {
    if (m.rfind(prefix, 0) != 0) return std::numeric_limits<long>::max();
    return std::strtol(m.c_str() + prefix.size(), nullptr, 10);
  };
  std::stable_sort(problems.begin(), problems.end(),
                   [&](const std::string& a, const std::string& b) { return line(a) < line(b); });
  return problems;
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
  c.text = read_text(path);
  const toml::table doc = parse(c.text, path);

  Reader r(path);
  Scope root;
  root.layers.emplace_back(&doc, 1);
  r.check_keys(doc, "", root_keys(), 1);
  if (const auto t = r.text(root, "title", false)) c.title = *t;
  if (const auto t = r.text(root, "description", false)) c.description = *t;
  read_runs(r, doc, c);
  if (!r.problems().empty()) throw CaseError(in_file_order(r.problems(), path));
  return c;
}

}  // namespace bladerow::cli
