#include "aerial_lift/eval/confusion_matrix.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

// Classes of DESIGN.md section 3: 0 unlabelled, 1 building, 2 ground, 3 car, 4 tree.
cv::Mat classMap(std::initializer_list<uchar> values) {
  return cv::Mat(4, 4, CV_8UC1, const_cast<uchar*>(values.begin())).clone();
}

const cv::Mat& truthMap() {
  static const cv::Mat map = classMap({1, 1, 2, 2,  //
                                       1, 1, 2, 2,  //
                                       3, 3, 4, 4,  //
                                       0, 0, 4, 4});
  return map;
}

const cv::Mat& predictedMap() {
  static const cv::Mat map = classMap({1, 2, 2, 2,  //
                                       1, 1, 2, 0,  //
                                       3, 1, 4, 4,  //
                                       4, 4, 4, 3});
  return map;
}

TEST(ConfusionMatrix, HandCountedFourByFourMap) {
  ConfusionMatrix matrix(5);
  matrix.add(predictedMap(), truthMap());
  // The two unlabelled truth pixels are skipped; the predicted 0 at (1, 3) is a wrong answer.
  EXPECT_EQ(matrix.total(), 14u);
  EXPECT_EQ(matrix.count(1, 1), 3u);
  EXPECT_EQ(matrix.count(1, 2), 1u);
  EXPECT_EQ(matrix.count(2, 2), 3u);
  EXPECT_EQ(matrix.count(2, 0), 1u);
  EXPECT_EQ(matrix.count(3, 3), 1u);
  EXPECT_EQ(matrix.count(3, 1), 1u);
  EXPECT_EQ(matrix.count(4, 4), 3u);
  EXPECT_EQ(matrix.count(4, 3), 1u);
  EXPECT_EQ(matrix.count(0, 4), 0u);
  EXPECT_EQ(matrix.truthCount(4), 4u);
  EXPECT_EQ(matrix.predictedCount(4), 3u);  // the two 4s over unlabelled truth do not count
  // IoU = TP / (TP + FP + FN).
  EXPECT_DOUBLE_EQ(matrix.iou(1), 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(matrix.iou(2), 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(matrix.iou(3), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(matrix.iou(4), 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(matrix.meanIou(), (0.6 + 0.6 + 1.0 / 3.0 + 0.75) / 4.0);
  EXPECT_DOUBLE_EQ(matrix.accuracy(), 10.0 / 14.0);
}

TEST(ConfusionMatrix, MeanIouSkipsClassesAbsentFromTheTruth) {
  // Six classes; class 5 is only ever predicted: its IoU is 0 but it is not part of the mean.
  ConfusionMatrix matrix(6);
  const std::uint8_t truth[] = {1, 1, 2, 2, 0};
  const std::uint8_t predicted[] = {1, 5, 2, 2, 5};
  matrix.add(predicted, truth, 5);
  EXPECT_DOUBLE_EQ(matrix.iou(5), 0.0);
  EXPECT_TRUE(std::isnan(matrix.iou(3)));
  EXPECT_DOUBLE_EQ(matrix.iou(1), 0.5);
  EXPECT_DOUBLE_EQ(matrix.iou(2), 1.0);
  EXPECT_DOUBLE_EQ(matrix.meanIou(), 0.75);
  EXPECT_DOUBLE_EQ(matrix.accuracy(), 0.75);
}

TEST(ConfusionMatrix, MergeOfHalvesEqualsTheWhole) {
  ConfusionMatrix whole(5), top(5), bottom(5);
  whole.add(predictedMap(), truthMap());
  top.add(predictedMap().rowRange(0, 2), truthMap().rowRange(0, 2));
  // A column range is not continuous in memory: rows must be read one by one.
  bottom.add(predictedMap().rowRange(2, 4).colRange(0, 2),
             truthMap().rowRange(2, 4).colRange(0, 2));
  bottom.add(predictedMap().rowRange(2, 4).colRange(2, 4),
             truthMap().rowRange(2, 4).colRange(2, 4));
  top.merge(bottom);
  for (int t = 0; t < 5; ++t)
    for (int p = 0; p < 5; ++p) EXPECT_EQ(top.count(t, p), whole.count(t, p)) << t << " " << p;
  EXPECT_THROW(top.merge(ConfusionMatrix(6)), Error);
  EXPECT_THROW(top.merge(ConfusionMatrix(5, 255)), Error);
}

TEST(ConfusionMatrix, LargePointCloudsCountEveryPoint) {
  // More points than one parallel task takes: truth cycles 0..4; the points with i % 10 == 1 (half
  // of the truth-1 points) are predicted 2, all others right.
  const std::size_t n = 1000000;
  std::vector<std::uint8_t> truth(n), predicted(n);
  for (std::size_t i = 0; i < n; ++i) {
    truth[i] = static_cast<std::uint8_t>(i % 5);
    predicted[i] = i % 10 == 1 ? 2 : truth[i];
  }
  ConfusionMatrix matrix(5);
  matrix.add(predicted.data(), truth.data(), n);
  EXPECT_EQ(matrix.total(), 800000u);  // truth 0 skipped
  EXPECT_EQ(matrix.count(1, 2), 100000u);
  EXPECT_DOUBLE_EQ(matrix.accuracy(), 700000.0 / 800000.0);
  EXPECT_DOUBLE_EQ(matrix.iou(1), 0.5);
  EXPECT_DOUBLE_EQ(matrix.iou(2), 2.0 / 3.0);
}

TEST(ConfusionMatrix, NothingToCountGivesNaN) {
  ConfusionMatrix matrix(5);
  EXPECT_TRUE(std::isnan(matrix.meanIou()));
  EXPECT_TRUE(std::isnan(matrix.accuracy()));
}

TEST(ConfusionMatrix, IgnoreLabelOutsideTheTableCountsEverything) {
  ConfusionMatrix matrix(5, -1);
  matrix.add(predictedMap(), truthMap());
  EXPECT_EQ(matrix.total(), 16u);
  EXPECT_EQ(matrix.count(0, 4), 2u);
}

TEST(ConfusionMatrix, BadInputIsAnErrorAndCountsNothing) {
  ConfusionMatrix matrix(4);  // class 4 is outside this table
  EXPECT_THROW(matrix.add(predictedMap(), truthMap()), Error);
  EXPECT_EQ(matrix.total(), 0u);
  EXPECT_THROW(matrix.add(predictedMap(), truthMap().rowRange(0, 3)), Error);
  cv::Mat wide;
  truthMap().convertTo(wide, CV_16U);
  EXPECT_THROW(matrix.add(wide, wide), Error);
  EXPECT_THROW(ConfusionMatrix(0), Error);
  EXPECT_THROW(ConfusionMatrix(257), Error);
  EXPECT_THROW(matrix.iou(4), Error);
}

}  // namespace
}  // namespace aerial_lift
