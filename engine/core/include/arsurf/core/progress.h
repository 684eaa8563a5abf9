// Progress and cancellation for long stages: a worker reports, the UI (or command line) asks to stop.
#pragma once

#include <atomic>
#include <functional>
#include <string_view>

namespace arsurf::core {

// Passed by reference into heavy stages. Cancellation is cooperative: a stage checks cancelled() between chunks
// of work and returns early with a "cancelled" error. Thread-safe: cancel() may be called from any thread.
class Progress {
 public:
  using Callback = std::function<void(std::string_view stage, float fraction)>;
  Progress() = default;
  explicit Progress(Callback cb) : cb_(std::move(cb)) {}

  void report(std::string_view stage, float fraction) const {
    if (cb_) cb_(stage, fraction);
  }
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  Callback cb_;
  std::atomic<bool> cancelled_{false};
};

}  // namespace arsurf::core
