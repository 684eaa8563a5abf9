// Progress on the terminal for work that takes more than about a second: the stage, a bar when the stage reports
// how far it is, the time it has taken and, from the bar's pace, the time left — redrawn in place on stderr five
// times a second. Nothing at all when stderr is not a terminal (a pipe, a file, a test), with --quiet, or for work
// that ends within its first second. The line is cleared when the work ends, so what the command prints after it
// reads as it would without.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

#include "arsurf/core/progress.h"

namespace arsurf::app::cli {

// --quiet, for every command that takes it.
void setQuiet(bool quiet);

class TerminalProgress {
 public:
  // `what`: the input or the job ("office1.pcd"), shown before the stage.
  explicit TerminalProgress(std::string what);
  ~TerminalProgress() { done(); }
  // Stops the redrawing and clears the line (before the command prints its results); idempotent.
  void done();
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  // The stage now, and how far it is in [0, 1] (a negative fraction: unknown). Thread-safe.
  void report(std::string_view stage, float fraction = -1.0f);
  // A core::Progress whose reports come here, for the engine's stages.
  core::Progress::Callback callback() {
    return [this](std::string_view stage, float fraction) { report(stage, fraction); };
  }

 private:
  void run();
  std::string line(std::chrono::steady_clock::time_point now) const;  // under mutex_

  using Clock = std::chrono::steady_clock;
  const std::string what_;
  const bool enabled_;
  const Clock::time_point start_ = Clock::now();
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool drawn_ = false;
  std::string stage_ = "starting";
  float fraction_ = -1.0f;
  Clock::time_point stageStart_ = start_;
  std::thread thread_;
};

}  // namespace arsurf::app::cli
