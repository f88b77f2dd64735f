#include "aerial_lift/core/error.h"

#include <fstream>

namespace aerial_lift {

Error fileError(const std::filesystem::path& path, const std::string& problem) {
  return Error(path.string() + ": " + problem);
}

void requireReadableFile(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw fileError(path, "not found");
  if (!std::filesystem::is_regular_file(status)) throw fileError(path, "is not a regular file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw fileError(path, "cannot be opened for reading");
}

void requireDirectory(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw fileError(path, "directory not found");
  if (!std::filesystem::is_directory(status)) throw fileError(path, "is not a directory");
}

}  // namespace aerial_lift
