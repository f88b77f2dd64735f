#pragma once
// COLMAP, the structure-from-motion engine, driven as a command-line program: each step runs as
// `colmap <command> --option value ...` (headless: QT_QPA_PLATFORM=offscreen), its output goes to a
// log file and its progress lines to our progress on stderr, and a failure is one line with the
// step, its exit status, COLMAP's own last words and where the log is. The executable is `colmap`
// on PATH, or $AERIAL_LIFT_COLMAP (e.g. a CUDA build that also runs patch_match_stereo).

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace aerial_lift {

using ColmapOptions = std::vector<std::pair<std::string, std::string>>;

class ColmapRunner {
 public:
  explicit ColmapRunner(std::filesystem::path log_folder);

  // Runs one step; `progress_pattern` is a regex whose first group, in a line of COLMAP's output,
  // is the count of work done out of `total` (e.g. "Processed file \\[(\\d+)/") — or, where the
  // group is not a number, a line that marks one more unit of work done.
  void run(const std::string& command, const ColmapOptions& options, const std::string& stage, std::uint64_t total,
           const std::string& unit, const std::string& progress_pattern) const;

  const std::filesystem::path& logFolder() const { return log_folder_; }

 private:
  std::filesystem::path log_folder_;
  std::string executable_;
};

}  // namespace aerial_lift
