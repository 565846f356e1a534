#pragma once
// Reading and validating a TOML case file (docs/app.md describes every field).
//
// Every field is checked before anything is computed: its type (a number where a number is
// expected; integers where a count is expected; no nan/inf), its range, required fields,
// unknown keys (likely typos), combinations (e.g. a random mistuning needs a seed), and the
// rows themselves (the library's BladeRow/MistuningSpec validation, applied to every row a
// sweep will build). Problems are collected and reported together, one per line, as
//   FILE:LINE: FIELD: what is wrong
// (LINE is where the offending value, key or table is; FIELD is the dotted TOML path, e.g.
// `blade.mu`, `mistuning[1].level`, `variants[2].blade.zeta_alpha`).
#include <string>
#include <vector>

#include "args.hpp"
#include "case.hpp"

namespace bladerow::cli {

/// An inadmissible case file: what() holds every problem, one per line. Exit status 2.
class CaseError : public UsageError {
 public:
  explicit CaseError(const std::vector<std::string>& problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Reads, parses and validates `path`. Throws CaseError listing every problem found.
Case read_case(const std::string& path);

}  // namespace bladerow::cli
