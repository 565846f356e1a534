#pragma once
// Progress of a `bladerow run` on stderr.
//
//  * stderr is a terminal: a one-line bar, redrawn at most 10 times a second, shown only once
//    the run has taken more than a second; erased at the end.
//  * otherwise (a log file, CI): a plain line every 5 seconds, after the first second.
//  * quiet: nothing.
// Work is counted in units the caller chooses (about one eigen-solve or one response point);
// the total is an estimate, so the bar never goes past 100 %. A background thread redraws the
// bar (or prints the plain line) on the same schedule while one library call runs for minutes
// (the aerodynamic table of 2^16 phase angles, a least-stable eigen-solve), so the run never
// goes silent; it only reads what stage() and advance() set, under a mutex.
//
// Interruption: SIGINT/SIGTERM set a flag (install_interrupt_handlers); advance() then throws
// Interrupted, so the run stops at the next unit and its temporary directory is removed.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace bladerow::cli {

class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

/// Routes SIGINT and SIGTERM to a flag checked by Progress::advance().
void install_interrupt_handlers();
bool interrupt_requested();

class Progress {
 public:
  Progress(bool quiet, double total_units);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// What is being computed now ("fig06/damped: sweep 3/11").
  void stage(const std::string& text);
  void advance(double units = 1.0);
  /// Erases the bar (terminal) or prints nothing more.
  void finish();

 private:
  void draw(bool force);  // with mutex_ held
  void stop_heartbeat();
  bool quiet_, tty_;
  double total_, done_ = 0.0;
  std::string stage_;
  std::chrono::steady_clock::time_point start_, last_;
  bool shown_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread heartbeat_;
};

}  // namespace bladerow::cli
