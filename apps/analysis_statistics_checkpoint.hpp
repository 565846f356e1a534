#pragma once
// The checkpoint of a [statistics] study (`bladerow run --resume`, issue 14): every finished
// sample appended to one text file beside the run's temporary result folder,
//   BASE/.NAME.statistics-checkpoint          (NAME: the result folder's name)
// so that an interrupted run (SIGINT/SIGTERM: exit 130, no result folder) can be continued
// without recomputing what it had finished. The final folder is written only when every
// sample is known and is the same, byte for byte in its tables, as an uninterrupted run's:
// the records read back are the computed ones exactly (numbers as shortest round-trip text).
//
// Format (one line each, fields separated by tabs):
//   bladerow-statistics-checkpoint 1 HASH            HASH: case_hash() in hex
//   RUN LEVEL_INDEX SAMPLE COUNT {QUANTITY R K VALUE BLADE OMEGA_RATIO STATUS MESSAGE}x COUNT CHECK
// RUN is the variant's name ("." for the base case); CHECK is the FNV-1a hash of the line
// before it, so a line torn by a kill -9 or a full disk is recognised and dropped (the file is
// cut back to the last whole line before appending). Each line goes out in one write(2) of an
// O_APPEND descriptor; it is not fsync'ed (an interruption, not a power loss, is the case
// covered). The file is removed by `run` once the result folder is in place.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bladerow/statistics/study.hpp"
#include "case.hpp"

namespace bladerow::cli {

/// FNV-1a (64 bit) of the case file's text and the library version: a checkpoint of another
/// case, seed or bladerow version is not used.
std::uint64_t case_hash(const Case& c);

/// The checkpoint file of the result folder `target` whose temporary folder goes into `base`.
std::string checkpoint_path(const std::string& base, const std::string& target);

enum class CheckpointState { Absent, SameCase, OtherCase };
/// Reads the header only.
CheckpointState checkpoint_state(const std::string& path, std::uint64_t hash);

/// (level index, sample) -> that sample's records.
using FinishedSamples = std::map<std::pair<int, int>, std::vector<SampleRecord>>;

class StudyCheckpoint {
 public:
  StudyCheckpoint(std::string path, std::uint64_t hash);
  ~StudyCheckpoint();
  StudyCheckpoint(const StudyCheckpoint&) = delete;
  StudyCheckpoint& operator=(const StudyCheckpoint&) = delete;

  /// The finished samples of run `run_name` ("" the base case) of `spec` (levels and seeds
  /// filled in from it); cuts a torn last line off the file. Throws std::runtime_error when the
  /// file belongs to another case.
  FinishedSamples load(const std::string& run_name, const StudySpec& spec);

  /// Appends one finished sample (creates the file with its header first). Not thread-safe:
  /// the caller serialises. Throws std::runtime_error on a write error.
  void append(const std::string& run_name, int level_index, int sample,
              const std::vector<SampleRecord>& records);

 private:
  std::string path_;
  std::uint64_t hash_;
  int fd_ = -1;
};

}  // namespace bladerow::cli
