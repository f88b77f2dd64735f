#pragma once
// COLMAP's dense array format (depth maps `<image>.geometric.bin` / `.photometric.bin`): an ASCII
// header "width&height&channels&" followed by float32 values, one channel plane after another,
// each plane row-major. Depth is the camera-frame z (not the distance along the ray); 0 = no depth.

#include <filesystem>
#include <opencv2/core.hpp>

namespace aerial_lift {

struct ColmapArrayHeader {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::uint64_t data_offset = 0;
};

// Parses and checks the header against the file size (truncated or oversized files are errors).
ColmapArrayHeader readColmapArrayHeader(const std::filesystem::path& path);
// A single-channel depth map.
cv::Mat1f readColmapDepthMap(const std::filesystem::path& path);
void writeColmapDepthMap(const std::filesystem::path& path, const cv::Mat1f& depth);

}  // namespace aerial_lift
