// Progress on the terminal (progress.h).
#include "cli/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace arsurf::app::cli {
namespace {

std::atomic<bool> quietFlag{false};

constexpr auto kFirstDraw = std::chrono::seconds(1);       // work shorter than this shows nothing
constexpr auto kRedraw = std::chrono::milliseconds(200);  // five times a second
constexpr int kBarWidth = 24;

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10.0 ? "%.1f s" : "%.0f s", s);
  return buf;
}

}  // namespace

void setQuiet(bool quiet) { quietFlag.store(quiet); }

TerminalProgress::TerminalProgress(std::string what)
    : what_(std::move(what)), enabled_(!quietFlag.load() && ::isatty(STDERR_FILENO) == 1) {
  if (enabled_) thread_ = std::thread([this] { run(); });
}

void TerminalProgress::done() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void TerminalProgress::report(std::string_view stage, float fraction) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stage != stage_) stage_ = std::string(stage), stageStart_ = Clock::now();
  fraction_ = fraction;
}

std::string TerminalProgress::line(Clock::time_point now) const {
  const double total = std::chrono::duration<double>(now - start_).count();
  std::string s = "arsurf: " + what_ + ": " + stage_;
  if (fraction_ >= 0.0f && fraction_ <= 1.0f) {
    const int filled = static_cast<int>(std::lround(fraction_ * kBarWidth));
    s += " [" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(kBarWidth - filled), '.') + "] ";
    s += std::to_string(static_cast<int>(std::lround(100.0f * fraction_))) + " %";
    const double inStage = std::chrono::duration<double>(now - stageStart_).count();
    if (fraction_ > 0.05f && fraction_ < 1.0f)
      s += ", about " + seconds(inStage * (1.0 - double(fraction_)) / double(fraction_)) + " left";
  }
  return s + " (" + seconds(total) + ")";
}

void TerminalProgress::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, kFirstDraw, [this] { return stop_; });
  while (!stop_) {
    // \r and "erase to the end of the line": the bar redraws in place.
    std::fprintf(stderr, "\r\x1b[K%s", line(Clock::now()).c_str());
    std::fflush(stderr);
    drawn_ = true;
    wake_.wait_for(lock, kRedraw, [this] { return stop_; });
  }
  if (drawn_) {
    std::fprintf(stderr, "\r\x1b[K");
    std::fflush(stderr);
  }
}

}  // namespace arsurf::app::cli
