#pragma once
// The sample loop shared by run_study (study.cpp) and run_study_mpi (study_mpi.cpp): a list
// of study items run on a few threads, each item's output in its own slot (so the gathered
// records do not depend on the threads or on which process ran an item).
// Items: item = level_index * samples + sample (study_mpi.hpp).
#include <cstddef>
#include <functional>
#include <vector>

#include "bladerow/statistics/study.hpp"

namespace bladerow::detail {

/// What one item produced: its records (study.hpp's order) and, with keep_blades, its blades.
struct ItemOutput {
  std::vector<SampleRecord> records;
  std::vector<SampleBlade> blades;
};

/// requested > 0: that many; 0: std::thread::hardware_concurrency() / share (at least 1);
/// then at most `items` (and at least 1). Throws std::invalid_argument for requested < 0.
int study_threads(int requested, std::size_t items, int share = 1);

/// Runs run_sample for items[j] into out[j] (out is resized to items.size()) on `threads`
/// std::threads taking the items from a shared counter (threads == 1: on this thread). After
/// each item, on_done(j) runs under a lock (calls serialised; may be empty). An exception from
/// a sample or from on_done stops the loop (the other threads finish their current item) and
/// is rethrown here after every thread joined.
void run_items(const PreparedStudy& study, const std::vector<std::size_t>& items, int threads,
               std::vector<ItemOutput>& out, const std::function<void(std::size_t)>& on_done);

/// The item's level index and sample.
inline int item_level(const StudySpec& spec, std::size_t item) {
  return static_cast<int>(item / static_cast<std::size_t>(spec.samples));
}
inline int item_sample(const StudySpec& spec, std::size_t item) {
  return static_cast<int>(item % static_cast<std::size_t>(spec.samples));
}

/// Appends the outputs (in item order) to result's records / blades, sets tuned_peaks,
/// threads, ranks and the message ("<n> samples (<levels> levels x <samples>) on <threads>
/// threads[ x <ranks> ranks], <failed> failed records").
void finish_study(const PreparedStudy& study, std::vector<ItemOutput>& outputs, int threads,
                  int ranks, StudyResult& result);

}  // namespace bladerow::detail
