#pragma once
// The samples of a [statistics] study on threads (the app's side of statistics/study.hpp):
// the samples not yet known (a resumed study knows some from its checkpoint) are computed by
// the library's run_sample — exactly what run_study records for them, whatever the thread or
// order — on `threads` std::threads taking items from a shared counter. Each finished sample is
// handed to `on_done` (serialised, e.g. the checkpoint's append) and counted in the progress
// bar (samples done, rate, time left) from the calling thread. SIGINT/SIGTERM stop the workers
// after their current sample; the call then throws Interrupted with every finished sample
// already handed to on_done.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bladerow/statistics/study.hpp"
#include "progress.hpp"

namespace bladerow::cli {

/// One slot per (level index, sample), level-major; an empty slot is computed.
using SampleSlots = std::vector<std::optional<std::vector<SampleRecord>>>;

struct DriverOptions {
  int threads = 1;    ///< >= 1 (at most the number of missing samples run)
  std::string stage;  ///< progress text before "k/n samples"
  /// After each computed sample (slot index), under the driver's lock; may throw (the study
  /// then stops and the exception is rethrown by run_missing_samples).
  std::function<void(std::size_t slot)> on_done;
};

/// Fills every empty slot of `slots` (size levels x samples of st.spec). Returns the threads
/// that ran. Throws Interrupted (progress.hpp) or what on_done threw.
int run_missing_samples(const PreparedStudy& st, SampleSlots& slots, Progress& progress,
                        const DriverOptions& options);

}  // namespace bladerow::cli
