#include "aerial_lift/core/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace aerial_lift {
namespace {

std::atomic<bool> g_quiet{false};

bool stderrIsTerminal() {
  static const bool terminal = isatty(STDERR_FILENO) != 0;
  return terminal;
}

std::string formatRate(double per_second, const std::string& unit) {
  char buffer[64];
  if (per_second >= 1e6)
    std::snprintf(buffer, sizeof buffer, "%.2fM %s/s", per_second / 1e6, unit.c_str());
  else if (per_second >= 1e3)
    std::snprintf(buffer, sizeof buffer, "%.1fk %s/s", per_second / 1e3, unit.c_str());
  else
    std::snprintf(buffer, sizeof buffer, "%.1f %s/s", per_second, unit.c_str());
  return buffer;
}

}  // namespace

std::string formatDuration(double seconds) {
  char buffer[32];
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  if (seconds >= 3600) {
    const int h = static_cast<int>(seconds / 3600);
    std::snprintf(buffer, sizeof buffer, "%dh%02dm", h, static_cast<int>(seconds / 60) % 60);
  } else if (seconds >= 60) {
    std::snprintf(buffer, sizeof buffer, "%dm%02ds", static_cast<int>(seconds / 60),
                  static_cast<int>(seconds) % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.1fs", seconds);
  }
  return buffer;
}

Progress::Progress(std::string stage, std::uint64_t total, std::string unit)
    : stage_(std::move(stage)),
      unit_(std::move(unit)),
      total_(total),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::setQuiet(bool quiet) { g_quiet = quiet; }
bool Progress::quiet() { return g_quiet; }

void Progress::message(const std::string& stage, const std::string& text) {
  if (g_quiet) return;
  std::fprintf(stderr, "[%s] %s\n", stage.c_str(), text.c_str());
}

double Progress::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::advance(std::uint64_t count) {
  done_.fetch_add(count, std::memory_order_relaxed);
  if (g_quiet) return;
  const auto now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::steady_clock::now() - start_)
                          .count();
  auto next = next_draw_ns_.load(std::memory_order_relaxed);
  if (now_ns < next) return;
  if (!next_draw_ns_.compare_exchange_strong(next, now_ns + 250'000'000)) return;
  std::unique_lock<std::mutex> lock(draw_mutex_, std::try_to_lock);
  if (lock.owns_lock()) draw(false);
}

void Progress::setNote(const std::string& note) {
  std::lock_guard<std::mutex> lock(draw_mutex_);
  note_ = note;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(draw_mutex_);
  if (finished_) return;
  finished_ = true;
  if (!g_quiet) draw(true);
}

void Progress::draw(bool final) {
  const double elapsed = elapsedSeconds();
  const std::uint64_t done = done_.load(std::memory_order_relaxed);
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double fraction = total_ > 0 ? std::min(1.0, static_cast<double>(done) / total_) : 0.0;
  const int decile = static_cast<int>(fraction * 10);
  const bool terminal = stderrIsTerminal();
  if (!final && !terminal) {
    if (decile <= last_decile_) return;  // logs get one line per tenth
  }
  last_decile_ = decile;
  char line[512];
  if (final) {
    std::snprintf(line, sizeof line, "[%s] done: %llu %s in %s (%s)%s%s", stage_.c_str(),
                  static_cast<unsigned long long>(done), unit_.c_str(),
                  formatDuration(elapsed).c_str(), formatRate(rate, unit_).c_str(),
                  note_.empty() ? "" : "  ", note_.c_str());
  } else {
    const double eta = rate > 0 && total_ > done ? (total_ - done) / rate : 0.0;
    std::snprintf(line, sizeof line, "[%s] %5.1f%%  %llu/%llu %s  %s  ETA %s%s%s", stage_.c_str(),
                  100.0 * fraction, static_cast<unsigned long long>(done),
                  static_cast<unsigned long long>(total_), unit_.c_str(),
                  formatRate(rate, unit_).c_str(), formatDuration(eta).c_str(),
                  note_.empty() ? "" : "  ", note_.c_str());
  }
  if (terminal)
    std::fprintf(stderr, "\r\033[K%s%s", line, final ? "\n" : "");
  else
    std::fprintf(stderr, "%s\n", line);
  std::fflush(stderr);
}

}  // namespace aerial_lift
