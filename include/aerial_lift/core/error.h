#pragma once
// The one exception type users see: a single line that names the file (when there is one) and the
// problem, e.g. "scene/sparse/images.bin: truncated at byte 1024 (image 7 of 12)".

#include <filesystem>
#include <stdexcept>
#include <string>

namespace aerial_lift {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// "path: problem".
Error fileError(const std::filesystem::path& path, const std::string& problem);

// Throws fileError(path, "not found") / "is not a regular file" / "cannot be read" as appropriate.
void requireReadableFile(const std::filesystem::path& path);

// Throws fileError(path, ...) when path is not an existing directory.
void requireDirectory(const std::filesystem::path& path);

}  // namespace aerial_lift
