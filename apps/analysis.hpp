#pragma once
// One analysis of `bladerow run` ([modes], [rootlocus], [flutter], [sweep], [response]): how
// its case table is read, how it runs, what it writes and how much work it is. Each analysis
// is one file analysis_<name>.cpp defining one Analysis; analysis_registry.cpp lists them.
// Adding an analysis is a new file, one line in the registry and its field in RunSpec.
#include <cstdint>
#include <string>
#include <vector>

#include "bladerow/structure/blade_row.hpp"
#include "case.hpp"
#include "flutter_engine.hpp"
#include "json_writer.hpp"
#include "progress.hpp"

namespace bladerow::cli {

class Reader;
struct Scope;

/// What `bladerow run`'s command line adds for the analyses (the [statistics] study's).
struct RunOptions {
  int threads = 0;              ///< --threads N of a study; 0: statistics.threads
  bool resume = false;          ///< --resume: continue the study from its checkpoint
  std::string checkpoint;       ///< the study's checkpoint file (analysis_statistics_checkpoint)
  std::uint64_t case_hash = 0;  ///< what the checkpoint must belong to
};

/// What an analysis runs on: one run of the case, its row, the shared engine (aerodynamic
/// tables, eigen-solves) and the result directory.
struct AnalysisContext {
  const RunSpec& run;
  const BladeRow& row;
  FlutterEngine& engine;
  const std::string& dir;
  Progress& progress;
  const RunOptions& options;
};

struct Analysis {
  /// The case table, e.g. "modes" for [modes].
  const char* key;
  /// The result tables it writes (two analyses writing the same first table exclude each other).
  std::vector<std::string> tables;
  /// Whether `run` asks for it.
  bool (*present)(const RunSpec& run);
  /// Reads its table `s` (present in the file) into `run`; clears `ok` on a problem. The row
  /// keys of `run` (blades, dof) have been read already.
  void (*read)(Reader& r, const Scope& s, RunSpec& run, bool& ok);
  /// Its work units for the progress bar (an estimate).
  double (*units)(const RunSpec& run);
  /// Runs it: writes its tables into ctx.dir and its object into results.json's "analyses".
  /// Returns the solver path it used ("path (reason)"), or "" when `solver_key` is null.
  std::string (*run)(const AnalysisContext& ctx, JsonWriter& j);
  /// results.json "solver": the key under which the returned path is recorded, or nullptr.
  const char* solver_key;
  /// Describes the tables it owns in results.json's "tables" (nullptr: described by another
  /// analysis that writes the same tables).
  void (*describe)(JsonWriter& j);
};

/// "NAME: " of a variant's run, "" for the base case: the start of every progress stage.
inline std::string stage_prefix(const RunSpec& run) {
  return run.name.empty() ? std::string() : run.name + ": ";
}

/// DIR/FILE.
inline std::string table_path(const std::string& dir, const std::string& file) {
  return dir + "/" + file;
}

/// results.json's "tables": [...] of an analysis.
inline void tables_json(JsonWriter& j, const std::vector<std::string>& tables) {
  j.begin_array("tables");
  for (const std::string& t : tables) j.value("", t);
  j.end_array();
}

/// One table of results.json's "tables": its description and the meaning/unit of each column.
void describe_table(JsonWriter& j, const char* name, const char* what,
                    const std::vector<std::pair<const char*, const char*>>& columns);

}  // namespace bladerow::cli
