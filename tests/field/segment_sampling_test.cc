// Segment-stratified sampling of supervised pixels for the instance clustering.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "aerial_lift/field/segment_sampling.h"

namespace aerial_lift {
namespace {

// View 0: segment 1 of 400 pixels, segment 2 of 10; view 1: segment 1 (another local segment) of
// 100 pixels; everything else unsupervised (0 or negative).
std::vector<cv::Mat1i> threeSegments() {
  cv::Mat1i first(30, 30, 0), second(20, 20, -1);
  first(cv::Rect(0, 0, 20, 20)).setTo(1);
  first(cv::Rect(25, 0, 5, 2)).setTo(2);
  second(cv::Rect(5, 5, 10, 10)).setTo(1);
  return {first, second};
}

std::map<std::pair<std::size_t, int>, int> countPerSegment(const std::vector<cv::Mat1i>& ids,
                                                           const std::vector<ViewPixel>& pixels) {
  std::map<std::pair<std::size_t, int>, int> counts;
  for (const ViewPixel& p : pixels) {
    const int id = ids[p.view](p.pixel / ids[p.view].cols, p.pixel % ids[p.view].cols);
    EXPECT_GT(id, 0);
    ++counts[{p.view, id}];
  }
  return counts;
}

TEST(SegmentSampling, EqualQuotaPerSegmentAndSmallSegmentsWhole) {
  const auto ids = threeSegments();
  std::mt19937_64 random(3);
  const std::vector<ViewPixel> pixels = segmentStratifiedPixels(ids, 130, random);
  // Quota 60: 10 (all of segment 2) + 60 + 60 = 130.
  const auto counts = countPerSegment(ids, pixels);
  EXPECT_EQ(counts.at({0, 2}), 10);
  EXPECT_EQ(counts.at({0, 1}), 60);
  EXPECT_EQ(counts.at({1, 1}), 60);
  std::set<std::pair<std::size_t, int>> distinct;
  for (const ViewPixel& p : pixels) distinct.insert({p.view, p.pixel});
  EXPECT_EQ(distinct.size(), pixels.size());
}

TEST(SegmentSampling, TakesEverythingWhenAllFitsAndNothingForNothing) {
  const auto ids = threeSegments();
  std::mt19937_64 random(3);
  EXPECT_EQ(segmentStratifiedPixels(ids, 100000, random).size(), 510u);
  EXPECT_TRUE(segmentStratifiedPixels(ids, 0, random).empty());
  EXPECT_TRUE(segmentStratifiedPixels({cv::Mat1i(4, 4, 0)}, 10, random).empty());
}

}  // namespace
}  // namespace aerial_lift
