#pragma once
// Bounds-checked little-endian reads from a file, for the binary formats we parse ourselves
// (COLMAP .bin, COLMAP depth maps, PLY, LAS). Every failure names the file and the byte offset.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

class BinaryReader {
 public:
  explicit BinaryReader(std::filesystem::path path);

  const std::filesystem::path& path() const { return path_; }
  std::uint64_t size() const { return size_; }
  std::uint64_t offset() const { return offset_; }
  std::uint64_t remaining() const { return size_ - offset_; }

  void seek(std::uint64_t offset);
  // Reads exactly `count` bytes or throws "<file>: truncated at byte N (<what>)".
  void readBytes(void* data, std::uint64_t count, const char* what);

  template <typename T>
  T read(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>, "plain values only");
    T value;
    readBytes(&value, sizeof(T), what);
    return value;  // the formats are little-endian, as is every platform we build for
  }

  // A NUL-terminated string (COLMAP image names).
  std::string readCString(const char* what, std::size_t max_length = 4096);

  Error error(const std::string& problem) const;

 private:
  std::filesystem::path path_;
  std::ifstream stream_;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
};

}  // namespace aerial_lift
