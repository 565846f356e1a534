#pragma once
// The case schema: which keys a case file has and what each admits (docs/app.md "Case files").
// case_reader.cpp reads the file and its variants; case_schema.cpp the sections of one run
// ([row], [blade], [aero], [solver], then every analysis of analysis_registry.hpp, then the
// rows the run builds); mistuning_schema.cpp [mistuning]; each analysis file its own table.
#include <optional>
#include <string>
#include <vector>

#include "case.hpp"
#include "toml_reader.hpp"

namespace bladerow::cli {

// N: the fast paths run to 2^20 blades; what a dense analysis can hold is checked by
// check_paths (analysis_paths.hpp) against solver.memory_limit_gib.
inline constexpr int kMaxBlades = 1 << 20;

/// The keys of a case file's root table and of one [[variants]] table.
const std::vector<std::string>& root_keys();
const std::vector<std::string>& variant_keys();

/// One run: the base file (`root` = its table) or a variant over it (two layers). Clears `ok`
/// when something is wrong (every problem is recorded in `r`).
RunSpec read_run(Reader& r, const Scope& root, bool& ok);

/// [mistuning] or [[mistuning]] of `root` into run.mistuning (mistuning_schema.cpp).
void read_mistuning(Reader& r, const Scope& root, RunSpec& run, bool& ok);

/// The k range keys of [rootlocus], [flutter] and [sweep], and their reader.
const std::vector<std::string>& k_range_keys();
bool read_k_range(Reader& r, const Scope& s, KRange& range);

/// An analysis table that is a k range only ([rootlocus], [flutter]): its keys checked, read into
/// `out` (set even when a key is wrong); false when something is wrong.
template <class KRangeAnalysis>
bool read_k_range_analysis(Reader& r, const Scope& s, std::optional<KRangeAnalysis>& out) {
  r.check_keys(s, k_range_keys());
  KRangeAnalysis a;
  const bool ok = read_k_range(r, s, a.range);
  out = a;
  return ok;
}

}  // namespace bladerow::cli
