#pragma once
// The case schema: which keys a case file has and what each admits (docs/app.md "Case files").
// case_reader.cpp reads the file and its variants; case_schema.cpp the sections of one run
// ([row], [blade], [aero], [solver], then every analysis of analysis_registry.hpp, then the
// rows the run builds); mistuning_schema.cpp [mistuning]; each analysis file its own table.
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

}  // namespace bladerow::cli
