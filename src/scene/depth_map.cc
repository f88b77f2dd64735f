#include "aerial_lift/scene/depth_map.h"

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/binary_reader.h"

namespace aerial_lift {

ColmapArrayHeader readColmapArrayHeader(const std::filesystem::path& path) {
  BinaryReader reader(path);
  ColmapArrayHeader header;
  int* fields[3] = {&header.width, &header.height, &header.channels};
  for (int* field : fields) {
    std::string digits;
    for (;;) {
      if (reader.remaining() == 0) throw reader.error("truncated depth map header");
      const char c = reader.read<char>("depth map header");
      if (c == '&') break;
      if (c < '0' || c > '9' || digits.size() == 9)  // at most 9 digits: an int
        throw reader.error("not a COLMAP depth map (header must be \"width&height&channels&\")");
      digits.push_back(c);
    }
    if (digits.empty()) throw reader.error("not a COLMAP depth map (empty header field)");
    *field = std::stoi(digits);
  }
  if (header.width <= 0 || header.height <= 0 || header.channels <= 0 || header.channels > 4)
    throw reader.error("corrupt depth map header " + std::to_string(header.width) + "&" +
                       std::to_string(header.height) + "&" + std::to_string(header.channels) + "&");
  header.data_offset = reader.offset();
  const std::uint64_t expected = std::uint64_t(header.width) * header.height * header.channels * 4;
  if (reader.remaining() < expected)
    throw reader.error("truncated: a " + std::to_string(header.width) + "x" +
                       std::to_string(header.height) + " depth map needs " +
                       std::to_string(expected) + " bytes of data, the file has " +
                       std::to_string(reader.remaining()));
  if (reader.remaining() > expected) throw reader.error("corrupt: extra bytes after the depth data");
  return header;
}

cv::Mat1f readColmapDepthMap(const std::filesystem::path& path) {
  const ColmapArrayHeader header = readColmapArrayHeader(path);
  if (header.channels != 1)
    throw fileError(path, "a depth map must have 1 channel, this one has " +
                              std::to_string(header.channels));
  BinaryReader reader(path);
  reader.seek(header.data_offset);
  cv::Mat1f depth(header.height, header.width);
  reader.readBytes(depth.ptr(), depth.total() * sizeof(float), "depth values");
  for (float& d : depth)
    if (!std::isfinite(d) || d < 0) d = 0.0f;  // COLMAP marks missing depth with 0
  return depth;
}

void writeColmapDepthMap(const std::filesystem::path& path, const cv::Mat1f& depth) {
  AtomicFile file(path);
  const std::string header =
      std::to_string(depth.cols) + "&" + std::to_string(depth.rows) + "&1&";
  file.stream().write(header.data(), static_cast<std::streamsize>(header.size()));
  const cv::Mat1f contiguous = depth.isContinuous() ? depth : depth.clone();
  file.stream().write(reinterpret_cast<const char*>(contiguous.ptr()),
                      static_cast<std::streamsize>(contiguous.total() * sizeof(float)));
  file.commit();
}

}  // namespace aerial_lift
