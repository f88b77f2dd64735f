#pragma once
// A scratch file or folder that is removed (with all it holds) when this goes out of scope, however
// the scope ends: the segmenter's exchange folder, the query's first-pass cloud, a benchmark's files.

#include <filesystem>

namespace aerial_lift {

class ScratchPath {
 public:
  explicit ScratchPath(std::filesystem::path path) : path_(std::move(path)) {}
  ~ScratchPath() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchPath(const ScratchPath&) = delete;
  ScratchPath& operator=(const ScratchPath&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace aerial_lift
