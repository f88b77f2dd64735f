#include "aerial_lift/core/binary_reader.h"

namespace aerial_lift {

BinaryReader::BinaryReader(std::filesystem::path path) : path_(std::move(path)) {
  requireReadableFile(path_);
  stream_.open(path_, std::ios::binary);
  std::error_code ec;
  size_ = std::filesystem::file_size(path_, ec);
  if (ec || !stream_) throw fileError(path_, "cannot be opened for reading");
}

Error BinaryReader::error(const std::string& problem) const { return fileError(path_, problem); }

void BinaryReader::seek(std::uint64_t offset) {
  if (offset > size_)
    throw error("truncated: offset " + std::to_string(offset) + " is past the end (" +
                std::to_string(size_) + " bytes)");
  stream_.clear();
  stream_.seekg(static_cast<std::streamoff>(offset));
  offset_ = offset;
}

void BinaryReader::readBytes(void* data, std::uint64_t count, const char* what) {
  if (count > remaining())
    throw error("truncated at byte " + std::to_string(offset_) + " (reading " + what + ")");
  stream_.read(static_cast<char*>(data), static_cast<std::streamsize>(count));
  if (static_cast<std::uint64_t>(stream_.gcount()) != count)
    throw error("read failed at byte " + std::to_string(offset_) + " (reading " + what + ")");
  offset_ += count;
}

std::string BinaryReader::readCString(const char* what, std::size_t max_length) {
  std::string text;
  for (;;) {
    const char c = read<char>(what);
    if (c == '\0') return text;
    text.push_back(c);
    if (text.size() > max_length)
      throw error(std::string("corrupt: unterminated string (reading ") + what + ")");
  }
}

}  // namespace aerial_lift
