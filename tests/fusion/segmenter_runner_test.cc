#include "aerial_lift/fusion/segmenter_runner.h"

#include <gtest/gtest.h>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

struct SegmenterCase {
  std::vector<SegmenterCamera> cameras;
  std::vector<cv::Mat3b> images;
  testing::TempDir dir;
  SegmenterCase() {
    SegmenterCamera camera;
    camera.name = "far_1.png";
    camera.width = 8, camera.height = 6, camera.fx = camera.fy = 10, camera.cx = 4, camera.cy = 3;
    cameras.push_back(camera);
    images.emplace_back(6, 8, cv::Vec3b(10, 20, 30));
  }
  // A label file the fake segmenter copies into OUT.
  std::string labels(cv::Size size, int value) {
    const fs::path file = dir / ("labels_" + std::to_string(size.width) + "_" + std::to_string(value) + ".png");
    writeImage(file, cv::Mat1b(size, static_cast<uchar>(value)));
    return testing::shellQuote(file.string());
  }
  std::string errorOf(const std::string& command) {
    try {
      runSegmenter(command, cameras, images, 5, dir.path());
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
};

TEST(SegmenterRunner, RunsTheCommandOnTheWrittenImagesAndReadsItsLabels) {
  SegmenterCase c;
  const std::string command = "test -f {in}/far_1.png && test -f {in}/cameras.json && cp " +
                              c.labels({8, 6}, 2) + " {out}/far_1.png";
  const auto labels = runSegmenter(command, c.cameras, c.images, 5, c.dir.path());
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0](3, 3), 2);
  for (const auto& entry : fs::directory_iterator(c.dir.path()))
    EXPECT_EQ(entry.path().filename().string().rfind(".segmenter", 0), std::string::npos) << "scratch left behind";
}

TEST(SegmenterRunner, BadSegmenterOutputIsAClearError) {
  SegmenterCase c;
  EXPECT_NE(c.errorOf("exit 3").find("must contain {in} and {out}"), std::string::npos);
  EXPECT_NE(c.errorOf("echo {in} {out}; exit 3").find("segmenter command failed (exit code 3)"), std::string::npos);
  EXPECT_NE(c.errorOf("true {in} {out}").find("far_1.png: not written by the segmenter command"), std::string::npos);
  EXPECT_NE(c.errorOf("cp " + c.labels({7, 6}, 1) + " {out}/far_1.png #{in}").find("is 7x6, expected 8x6"),
            std::string::npos);
  EXPECT_NE(c.errorOf("cp " + c.labels({8, 6}, 9) + " {out}/far_1.png #{in}").find("holds class id 9"),
            std::string::npos);
  EXPECT_NE(c.errorOf("echo junk > {out}/far_1.png #{in}").find("far_1.png: cannot be decoded"), std::string::npos);
}

}  // namespace
}  // namespace aerial_lift
