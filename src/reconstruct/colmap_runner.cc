#include "aerial_lift/reconstruct/colmap_runner.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <regex>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/core/subprocess.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

// COLMAP's last words worth showing: its last failed check or glog error/fatal line ("E0512 ...",
// "F20261217 ..."), else its last line.
bool isFailureLine(const std::string& line) {
  static const std::regex glog_error("^[EF][0-9]{4}");
  return line.find("Check failed") != std::string::npos || std::regex_search(line, glog_error);
}

}  // namespace

ColmapRunner::ColmapRunner(fs::path log_folder) : log_folder_(std::move(log_folder)) {
  const char* chosen = std::getenv("AERIAL_LIFT_COLMAP");
  executable_ = chosen && *chosen ? chosen : "colmap";
  std::error_code error;
  fs::create_directories(log_folder_, error);
  if (error) throw fileError(log_folder_, "cannot be created: " + error.message());
}

void ColmapRunner::run(const std::string& command, const ColmapOptions& options, const std::string& stage,
                       std::uint64_t total, const std::string& unit, const std::string& progress_pattern) const {
  // Line-buffered (coreutils stdbuf): COLMAP's output into a pipe would otherwise come at its end.
  std::string line = "QT_QPA_PLATFORM=offscreen stdbuf -oL -eL " + shellQuote(executable_) + " " + command;
  for (const auto& [name, value] : options) line += " --" + name + " " + shellQuote(value);
  const fs::path log_path = log_folder_ / (command + ".log");
  std::ofstream log(log_path, std::ios::app);
  if (!log) throw fileError(log_path, "cannot be written (COLMAP's log)");
  log << "$ " << line << "\n";
  const std::regex pattern(progress_pattern);
  Progress progress(stage, total, unit);
  std::uint64_t shown = 0;
  std::string last, last_failure;
  const CommandOutcome outcome = runCommandLines(line, [&](const std::string& output) {
    log << output << "\n";
    last = output;
    if (isFailureLine(output)) last_failure = output;
    std::smatch match;
    if (std::regex_search(output, match, pattern) && match.size() > 1) {
      const std::string group = match[1].str();
      const bool count = !group.empty() && std::all_of(group.begin(), group.end(), [](unsigned char c) { return std::isdigit(c); });
      const std::uint64_t done = std::min<std::uint64_t>(total, count ? std::stoull(group) : shown + 1);
      if (done > shown) progress.advance(done - shown), shown = done;
    }
  });
  progress.finish();
  if (!outcome.succeeded) {
    if (outcome.status.find("command not found") != std::string::npos)
      throw Error("COLMAP is not installed (" + executable_ + " or coreutils' stdbuf not found; Debian: apt-get install colmap)");
    const std::string words = last_failure.empty() ? last : last_failure;
    throw Error("COLMAP " + command + " failed (" + outcome.status + ")" + (words.empty() ? "" : ": " + words) +
                " (log: " + log_path.string() + ")");
  }
}

}  // namespace aerial_lift
