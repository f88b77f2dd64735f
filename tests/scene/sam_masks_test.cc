#include "aerial_lift/scene/sam_masks.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

TEST(CocoRle, MatchesPycocotoolsStrings) {
  // [[0,1],[0,1]]: column-major runs 2 background, 2 foreground -> "22".
  cv::Mat1b mask = (cv::Mat1b(2, 2) << 0, 255, 0, 255);
  EXPECT_EQ(encodeCocoRle(mask), "22");
  // Runs 0, 40, 5: 40 needs a continuation character ("X1").
  cv::Mat1b tall(45, 1, static_cast<unsigned char>(255));
  tall.rowRange(40, 45).setTo(0);
  EXPECT_EQ(encodeCocoRle(tall), "0X15");
  EXPECT_EQ(cv::norm(decodeCocoRle("0X15", 45, 1), tall, cv::NORM_INF), 0.0);
}

TEST(CocoRle, RoundTripsRandomMasksIncludingDifferenceEncoding) {
  cv::RNG rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    cv::Mat1b mask(37, 53);
    rng.fill(mask, cv::RNG::UNIFORM, 0, 2);
    mask *= 255;
    const std::string rle = encodeCocoRle(mask);
    EXPECT_EQ(cv::norm(decodeCocoRle(rle, 37, 53), mask, cv::NORM_INF), 0.0);
  }
}

TEST(CocoRle, RejectsCountsThatDoNotCoverTheMask) {
  EXPECT_THROW(decodeCocoRle(std::vector<std::uint32_t>{3, 4}, 3, 3), Error);
  EXPECT_THROW(decodeCocoRle(std::string("\x7f\x7f"), 3, 3), Error);
}

TEST(SamMaskSet, IdMapKeepsNestedMasksVisible) {
  cv::Mat1w ids(10, 10, static_cast<unsigned short>(0));
  ids(cv::Rect(0, 0, 8, 8)).setTo(5);
  ids(cv::Rect(2, 2, 2, 2)).setTo(9);
  const SamMaskSet set = samMasksFromIdMap(ids);
  ASSERT_EQ(set.masks.size(), 2u);
  EXPECT_EQ(set.masks[0].area, 60);
  EXPECT_EQ(set.masks[0].box, cv::Rect(0, 0, 8, 8));
  EXPECT_EQ(set.masks[1].area, 4);
  const cv::Mat1w painted = set.toIdMap();
  EXPECT_EQ(painted(3, 3), 2);  // the small nested mask, painted last
  EXPECT_EQ(painted(0, 0), 1);
  EXPECT_EQ(painted(9, 9), 0);
}

}  // namespace
}  // namespace aerial_lift
