#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>

namespace bladerow::cli {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void on_signal(int) {
  g_interrupted = 1;
}

constexpr double kShowAfter = 1.0;                           // seconds before anything is shown
constexpr double kTtyPeriod = 0.1;                           // bar redraw period
constexpr double kPlainPeriod = 5.0;                         // plain line period
constexpr auto kHeartbeat = std::chrono::milliseconds(100);  // background redraw check

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() {
  return g_interrupted != 0;
}

Progress::Progress(bool quiet, double total_units)
    : quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0),
      total_(std::max(total_units, 1.0)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {
  if (quiet_) return;
  heartbeat_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
      wake_.wait_for(lock, kHeartbeat);
      if (!stop_) draw(false);
    }
  });
}

void Progress::stop_heartbeat() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (heartbeat_.joinable()) heartbeat_.join();
}

Progress::~Progress() {
  stop_heartbeat();
  if (shown_ && tty_) {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
  }
}

void Progress::stage(const std::string& text) {
  const std::lock_guard<std::mutex> lock(mutex_);
  stage_ = text;
  draw(false);
}

void Progress::advance(double units) {
  if (g_interrupted) throw Interrupted();
  const std::lock_guard<std::mutex> lock(mutex_);
  done_ += units;
  draw(false);
}

void Progress::finish() {
  stop_heartbeat();
  if (shown_ && tty_) {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
  }
  shown_ = false;
}

void Progress::draw(bool force) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (!force && elapsed < kShowAfter) return;
  const double period = tty_ ? kTtyPeriod : kPlainPeriod;
  if (!force && shown_ && since < period) return;
  if (!force && !shown_ && !tty_ && elapsed < kShowAfter) return;
  last_ = now;
  shown_ = true;
  const double fraction = std::min(done_ / total_, 1.0);
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::string text = stage_;
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    std::fprintf(stderr, "\r\033[K[%s] %3.0f%% %5.1fs %s", bar.c_str(), 100.0 * fraction, elapsed,
                 text.c_str());
  } else {
    std::fprintf(stderr, "bladerow: %3.0f%% after %.1f s: %s\n", 100.0 * fraction, elapsed,
                 stage_.c_str());
  }
  std::fflush(stderr);
}

}  // namespace bladerow::cli
