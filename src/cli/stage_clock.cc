#include "stage_clock.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "aerial_lift/core/progress.h"

namespace aerial_lift::cli {

void StageClock::run(const std::string& name, bool done, const std::function<void()>& work) {
  if (done) {
    rows_.push_back({name, std::nan("")});
    Progress::message(command_, name + ": already done in this folder");
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  work();
  rows_.push_back({name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
}

void StageClock::print() const {
  double total = 0;
  std::printf("\nstage times\n");
  for (const auto& [name, seconds] : rows_) {
    if (std::isfinite(seconds)) total += seconds;
    std::printf("  %-28s %s\n", name.c_str(), std::isfinite(seconds) ? formatDuration(seconds).c_str() : "(earlier run)");
  }
  std::printf("  %-28s %s\n", "total", formatDuration(total).c_str());
}

}  // namespace aerial_lift::cli
