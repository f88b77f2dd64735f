#pragma once
// Progress of one long stage on stderr: stage, percent, rate and ETA, redrawn at most a few times a
// second (one line per ~10 % when stderr is not a terminal). Progress::setQuiet(true) (--quiet)
// silences every reporter. advance() is thread-safe and cheap enough to call per work item.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace aerial_lift {

class Progress {
 public:
  Progress(std::string stage, std::uint64_t total, std::string unit = "it");
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::uint64_t count = 1);
  // Replaces the running note shown after the figures (e.g. "loss 0.0123 psnr 27.1").
  void setNote(const std::string& note);
  // Prints the final line (elapsed time and mean rate); called by the destructor if not before.
  void finish();

  std::uint64_t done() const { return done_.load(std::memory_order_relaxed); }
  double elapsedSeconds() const;

  static void setQuiet(bool quiet);
  static bool quiet();
  // A one-off status line ("[stage] message") that respects --quiet.
  static void message(const std::string& stage, const std::string& text);

 private:
  void draw(bool final);

  std::string stage_;
  std::string unit_;
  std::uint64_t total_;
  std::atomic<std::uint64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::atomic<std::int64_t> next_draw_ns_{0};
  std::mutex draw_mutex_;
  std::string note_;
  int last_decile_ = -1;
  bool finished_ = false;
};

// Formats a duration in seconds as "1h02m", "3m07s" or "12.3s".
std::string formatDuration(double seconds);

}  // namespace aerial_lift
