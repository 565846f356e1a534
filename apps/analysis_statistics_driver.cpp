// The app's threaded driver of a study's missing samples (analysis_statistics_driver.hpp).
#include "analysis_statistics_driver.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

namespace bladerow::cli {
namespace {

/// "12/40 samples, 3.1/s, 10 s left" (the rate of this run's `computed` samples).
std::string progress_text(std::size_t done, std::size_t computed, std::size_t total,
                          double seconds) {
  char buf[96];
  const double rate = seconds > 0.0 ? static_cast<double>(computed) / seconds : 0.0;
  if (rate > 0.0)
    std::snprintf(buf, sizeof buf, "%zu/%zu samples, %.3g/s, %.0f s left", done, total, rate,
                  static_cast<double>(total - done) / rate);
  else
    std::snprintf(buf, sizeof buf, "%zu/%zu samples", done, total);
  return buf;
}

}  // namespace

int run_missing_samples(const PreparedStudy& st, SampleSlots& slots, Progress& progress,
                        const DriverOptions& options) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (!slots[i]) todo.push_back(i);
  const std::size_t known = slots.size() - todo.size();
  progress.advance(static_cast<double>(known));
  if (todo.empty()) return 0;
  const int threads = static_cast<int>(std::clamp<std::size_t>(
      static_cast<std::size_t>(std::max(options.threads, 1)), 1, todo.size()));
  const std::size_t per_level = static_cast<std::size_t>(st.spec.samples);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t done = 0;
  int finished = 0;
  std::exception_ptr error;
  const auto work = [&] {
    for (std::size_t n = next++; n < todo.size() && !stop && !interrupt_requested(); n = next++) {
      const std::size_t slot = todo[n];
      std::vector<SampleRecord> records =
          run_sample(st, st.spec.levels[slot / per_level], static_cast<int>(slot % per_level));
      const std::lock_guard<std::mutex> lock(mutex);
      slots[slot] = std::move(records);
      try {
        if (options.on_done) options.on_done(slot);
      } catch (...) {
        if (!error) error = std::current_exception();
        stop = true;
      }
      ++done;
      changed.notify_all();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    ++finished;
    changed.notify_all();
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  const auto start = std::chrono::steady_clock::now();
  std::size_t reported = 0;
  try {
    for (bool all = false; !all;) {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait_for(lock, std::chrono::milliseconds(100),
                       [&] { return done > reported || finished == threads; });
      const std::size_t delta = done - reported;
      reported = done;
      all = finished == threads;
      lock.unlock();
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress.stage(options.stage +
                     progress_text(known + reported, reported, slots.size(), seconds));
      progress.advance(static_cast<double>(delta));  // throws Interrupted
    }
  } catch (...) {
    stop = true;
    for (std::thread& t : pool) t.join();
    throw;
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  for (const auto& s : slots)
    if (!s) throw Interrupted();  // stopped by a signal between two progress steps
  return threads;
}

}  // namespace bladerow::cli
