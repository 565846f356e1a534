// The sample loop of the study drivers (study_runner.hpp).
#include "statistics/study_runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace bladerow::detail {

int study_threads(int requested, std::size_t items, int share) {
  if (requested < 0) {
    throw std::invalid_argument("StudyOptions: threads must be >= 0 (got " +
                                std::to_string(requested) + ")");
  }
  int threads = requested;
  if (threads == 0) {
    threads = static_cast<int>(std::thread::hardware_concurrency()) / std::max(share, 1);
  }
  const std::size_t cap = std::max<std::size_t>(items, 1);
  return static_cast<int>(
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, cap));
}

void run_items(const PreparedStudy& study, const std::vector<std::size_t>& items, int threads,
               std::vector<ItemOutput>& out, const std::function<void(std::size_t)>& on_done) {
  out.assign(items.size(), ItemOutput{});
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // on_done and `error`
  std::exception_ptr error;
  const bool keep = study.spec.keep_blades;
  const auto work = [&] {
    for (std::size_t j = next++; j < items.size() && !stop; j = next++) {
      try {
        const std::size_t item = items[j];
        out[j].records = run_sample(
            study, study.spec.levels[static_cast<std::size_t>(item_level(study.spec, item))],
            item_sample(study.spec, item), keep ? &out[j].blades : nullptr);
        const std::lock_guard<std::mutex> lock(mutex);
        if (on_done) on_done(j);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

void finish_study(const PreparedStudy& study, std::vector<ItemOutput>& outputs, int threads,
                  int ranks, StudyResult& result) {
  for (ItemOutput& o : outputs) {
    result.records.insert(result.records.end(), o.records.begin(), o.records.end());
    result.blades.insert(result.blades.end(), o.blades.begin(), o.blades.end());
  }
  result.tuned_peaks = study.tuned_peaks;
  result.flutter_tables_path = study.flutter_tables_path;
  result.threads = threads;
  result.ranks = ranks;
  std::size_t failed = 0;
  for (const SampleRecord& r : result.records) {
    failed += r.status == Status::Converged || r.status == Status::Uncertified ? 0 : 1;
  }
  const StudySpec& s = study.spec;
  const std::size_t total = s.levels.size() * static_cast<std::size_t>(s.samples);
  result.message = std::to_string(total) + " samples (" + std::to_string(s.levels.size()) +
                   " levels x " + std::to_string(s.samples) + ") on " + std::to_string(threads) +
                   " threads" + (ranks > 1 ? " x " + std::to_string(ranks) + " ranks" : "") + ", " +
                   std::to_string(failed) + " failed records";
}

}  // namespace bladerow::detail
