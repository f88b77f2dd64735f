#include "aerial_lift/scene/depth_map.h"

#include <gtest/gtest.h>

#include <fstream>

#include "aerial_lift/core/error.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

TEST(ColmapDepthMap, RoundTripKeepsRowMajorLayout) {
  testing::TempDir dir;
  cv::Mat1f depth(3, 4);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) depth(r, c) = static_cast<float>(10 * r + c);
  writeColmapDepthMap(dir / "a.geometric.bin", depth);
  EXPECT_EQ(testing::readFile(dir / "a.geometric.bin").substr(0, 6), "4&3&1&");
  const cv::Mat1f read = readColmapDepthMap(dir / "a.geometric.bin");
  ASSERT_EQ(read.size(), depth.size());
  EXPECT_EQ(cv::norm(read, depth, cv::NORM_INF), 0.0);
}

TEST(ColmapDepthMap, TruncatedOrForeignFilesAreClearErrors) {
  testing::TempDir dir;
  writeColmapDepthMap(dir / "b.bin", cv::Mat1f(10, 10, 1.0f));
  std::filesystem::resize_file(dir / "b.bin", 100);
  try {
    readColmapDepthMap(dir / "b.bin");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("b.bin: truncated: a 10x10 depth map needs 400 bytes"), std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "c.bin") << "PNG not a depth map";
  EXPECT_THROW(readColmapDepthMap(dir / "c.bin"), Error);
  std::ofstream(dir / "d.bin") << "99999999999&1&1&";
  EXPECT_THROW(readColmapDepthMap(dir / "d.bin"), Error);
}

}  // namespace
}  // namespace aerial_lift
