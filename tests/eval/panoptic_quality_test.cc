#include "aerial_lift/eval/panoptic_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

template <typename T>
cv::Mat idMap(int type, std::initializer_list<T> values) {
  return cv::Mat(4, 4, type, const_cast<T*>(values.begin())).clone();
}

// Two 4 x 4 views of one scene. True segments: A = 5 (8 pixels in view 1, 4 in view 2) and B = 9
// (4 + 4); true 0 is void. Predicted: 10 covers A in view 1 plus 4 void pixels, 11 covers A in view
// 2 (A is split across the views), 12 covers half of B.
struct TwoViews {
  cv::Mat truth1 = idMap<std::uint16_t>(CV_16UC1, {5, 5, 0, 0,  //
                                                   5, 5, 0, 0,  //
                                                   5, 5, 9, 9,  //
                                                   5, 5, 9, 9});
  cv::Mat predicted1 = idMap<std::int32_t>(CV_32SC1, {10, 10, 10, 10,  //
                                                      10, 10, 10, 10,  //
                                                      10, 10, 12, 12,  //
                                                      10, 10, 12, 12});
  cv::Mat truth2 = idMap<std::uint16_t>(CV_16UC1, {5, 5, 5, 5,  //
                                                   9, 9, 9, 9,  //
                                                   0, 0, 0, 0,  //
                                                   0, 0, 0, 0});
  cv::Mat predicted2 = idMap<std::int32_t>(CV_32SC1, {11, 11, 11, 11,  //
                                                      0, 0, 0, 0,      //
                                                      0, 0, 0, 0,      //
                                                      0, 0, 0, 0});
};

TEST(PanopticQuality, SplitSegmentVoidAndAnIouOfExactlyOneHalf) {
  const TwoViews views;
  SegmentOverlap overlap;
  overlap.add(views.predicted1, views.truth1);
  overlap.add(views.predicted2, views.truth2);
  EXPECT_EQ(overlap.overlap(10, 5), 8u);
  EXPECT_EQ(overlap.overlap(10, 0), 4u);
  EXPECT_EQ(overlap.overlap(11, 5), 4u);
  EXPECT_EQ(overlap.overlap(12, 9), 4u);
  EXPECT_EQ(overlap.overlap(0, 9), 4u);
  // (10, A): 8 / (12 - 4 void + 12 - 8) = 2/3, a match. (11, A): 4 / 12. (12, B): 4 / (4 + 8 - 4)
  // = exactly 0.5, not a match. So TP = 1, FP = 2 (11 and 12, neither in void), FN = 1 (B).
  const auto matches = overlap.matches();
  ASSERT_EQ(matches.size(), 1u);
  EXPECT_EQ(matches[0].predicted_id, 10u);
  EXPECT_EQ(matches[0].true_id, 5u);
  EXPECT_DOUBLE_EQ(matches[0].iou, 2.0 / 3.0);
  const PanopticResult result = overlap.result();
  EXPECT_EQ(result.true_segments, 2);
  EXPECT_EQ(result.predicted_segments, 3);
  EXPECT_EQ(result.true_positives, 1);
  EXPECT_EQ(result.false_positives, 2);
  EXPECT_EQ(result.false_negatives, 1);
  EXPECT_EQ(result.ignored_predictions, 0);
  EXPECT_DOUBLE_EQ(result.sq, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(result.rq, 1.0 / 2.5);
  EXPECT_DOUBLE_EQ(result.pq, (2.0 / 3.0) / 2.5);
  // Fragmentation: A is split over 10 and 11 (8 and 4 of its 12 samples), B lies on 12 (and on
  // no prediction): 1.5 predicted ids per true segment; each prediction holds one true segment.
  EXPECT_DOUBLE_EQ(result.predicted_per_true, 1.5);
  EXPECT_DOUBLE_EQ(result.true_per_predicted, 1.0);
}

TEST(PanopticQuality, FragmentationCountsSharesOfATenthOrMore) {
  // True 1 (100 points): 60 on prediction 7, 31 on 8, 9 on 9 (under a tenth). Prediction 7 also
  // holds all 20 points of true 2: 7 merges two buildings (60 and 20 of its 80, both >= 10 %).
  std::vector<std::uint32_t> predicted, truth;
  auto add = [&](std::uint32_t p, std::uint32_t t, int n) {
    predicted.insert(predicted.end(), n, p);
    truth.insert(truth.end(), n, t);
  };
  add(7, 1, 60), add(8, 1, 31), add(9, 1, 9), add(7, 2, 20);
  SegmentOverlap overlap(TrueZero::background);
  overlap.add(predicted.data(), truth.data(), predicted.size());
  const PanopticResult r = overlap.result();
  EXPECT_DOUBLE_EQ(r.predicted_per_true, (2.0 + 1.0) / 2.0);
  EXPECT_DOUBLE_EQ(r.true_per_predicted, (2.0 + 1.0 + 1.0) / 3.0);
}

TEST(PanopticQuality, BackgroundZeroCountsAgainstPredictions) {
  // With true 0 meaning "no building" rather than void, 10's four extra pixels count: its IoU with
  // A becomes 8 / 16 = 0.5, not a match. Nothing matches: PQ 0 with 3 FP and 2 FN.
  const TwoViews views;
  SegmentOverlap overlap(TrueZero::background);
  overlap.add(views.predicted1, views.truth1);
  overlap.add(views.predicted2, views.truth2);
  const PanopticResult result = overlap.result();
  EXPECT_EQ(result.true_positives, 0);
  EXPECT_EQ(result.false_positives, 3);
  EXPECT_EQ(result.false_negatives, 2);
  EXPECT_DOUBLE_EQ(result.pq, 0.0);
  EXPECT_DOUBLE_EQ(result.sq, 0.0);
  EXPECT_DOUBLE_EQ(result.rq, 0.0);
  // Leaving the unlabelled pixels out with the valid mask restores the void result's match.
  SegmentOverlap masked(TrueZero::background);
  const cv::Mat valid1 = views.truth1 != 0;
  const cv::Mat valid2 = views.truth2 != 0;
  masked.add(views.predicted1, views.truth1, &valid1);
  masked.add(views.predicted2, views.truth2, &valid2);
  EXPECT_DOUBLE_EQ(masked.result().pq, (2.0 / 3.0) / 2.5);
}

TEST(PanopticQuality, PredictionsMostlyInVoidAreNotFalsePositives) {
  // Points: true segment 1 (4 points) predicted exactly by 7; prediction 8 has 3 of 5 points in
  // void (ignored); prediction 9 has exactly 2 of 4 in void (a false positive, as in COCO). True 2
  // and 3 have further points that nothing predicts.
  const std::uint32_t truth[] = {1, 1, 1, 1, 0, 0, 0, 2, 2, 0, 0, 3, 3, 2, 2, 2, 3, 3};
  const std::uint32_t predicted[] = {7, 7, 7, 7, 8, 8, 8, 8, 8, 9, 9, 9, 9, 0, 0, 0, 0, 0};
  SegmentOverlap overlap;
  overlap.add(predicted, truth, 18);
  const PanopticResult result = overlap.result();
  EXPECT_EQ(result.true_positives, 1);
  EXPECT_EQ(result.ignored_predictions, 1);
  EXPECT_EQ(result.false_positives, 1);
  EXPECT_EQ(result.false_negatives, 2);  // true 2 (IoU 2/5 with 8), true 3 (exactly 1/2 with 9)
  EXPECT_DOUBLE_EQ(result.pq, 1.0 / (1 + 0.5 + 1.0));
}

TEST(PanopticQuality, IdsAreSparseAndViewsCanBeMergedLater) {
  // Ids near 2^32 cost no memory; separate accumulators merge into the pooled result.
  const std::uint32_t big = 4000000000u;
  const std::uint32_t truth[] = {big, big, big, 3};
  const std::uint32_t predicted[] = {big - 1, big - 1, 0, 3};
  SegmentOverlap first, second, pooled;
  first.add(predicted, truth, 2);
  second.add(predicted + 2, truth + 2, 2);
  pooled.add(predicted, truth, 4);
  first.merge(second);
  EXPECT_EQ(first.overlap(big - 1, big), 2u);
  const PanopticResult merged = first.result(), direct = pooled.result();
  EXPECT_EQ(merged.true_positives, 2);
  EXPECT_DOUBLE_EQ(merged.pq, direct.pq);
  EXPECT_DOUBLE_EQ(merged.pq, (2.0 / 3.0 + 1.0) / 2.0);
  EXPECT_THROW(first.merge(SegmentOverlap(TrueZero::background)), Error);
}

TEST(PanopticQuality, LongRunsAndManyRowsCountExactly) {
  // 500 x 300 maps, two buildings as left/right halves, prediction shifted by 30 columns.
  cv::Mat truth(300, 500, CV_32SC1), predicted(300, 500, CV_16UC1);
  for (int r = 0; r < truth.rows; ++r)
    for (int c = 0; c < truth.cols; ++c) {
      truth.at<std::int32_t>(r, c) = c < 250 ? 1 : 2;
      predicted.at<std::uint16_t>(r, c) = c < 280 ? 100 : 200;
    }
  SegmentOverlap overlap;
  overlap.add(predicted, truth);
  EXPECT_EQ(overlap.overlap(100, 1), 250u * 300);
  EXPECT_EQ(overlap.overlap(100, 2), 30u * 300);
  const auto matches = overlap.matches();
  ASSERT_EQ(matches.size(), 2u);
  EXPECT_DOUBLE_EQ(matches[0].iou, 250.0 / 280.0);
  EXPECT_DOUBLE_EQ(matches[1].iou, 220.0 / 250.0);
}

TEST(PanopticQuality, NoSegmentsGivesNaN) {
  SegmentOverlap overlap;
  const cv::Mat zeros(3, 3, CV_16UC1, cv::Scalar(0));
  overlap.add(zeros, zeros);
  EXPECT_TRUE(std::isnan(overlap.result().pq));
  EXPECT_TRUE(std::isnan(overlap.result().predicted_per_true));
  EXPECT_TRUE(std::isnan(overlap.result().true_per_predicted));
}

TEST(PanopticQuality, BadInputIsAnErrorAndCountsNothing) {
  const TwoViews views;
  SegmentOverlap overlap;
  cv::Mat negative = views.predicted1.clone();
  negative.at<std::int32_t>(3, 3) = -1;
  EXPECT_THROW(overlap.add(negative, views.truth1), Error);
  EXPECT_EQ(overlap.overlap(10, 5), 0u);
  cv::Mat bytes;
  views.truth1.convertTo(bytes, CV_8U);
  EXPECT_THROW(overlap.add(views.predicted1, bytes), Error);
  EXPECT_THROW(overlap.add(views.predicted1.rowRange(0, 3), views.truth1), Error);
  const cv::Mat wrong_mask(4, 4, CV_16UC1, cv::Scalar(1));
  EXPECT_THROW(overlap.add(views.predicted1, views.truth1, &wrong_mask), Error);
}

}  // namespace
}  // namespace aerial_lift
