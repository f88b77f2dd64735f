#include "aerial_lift/cluster/centroids.h"

#include <gtest/gtest.h>

#include <limits>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

TEST(Centroids, MeansOfTheLabelledPointsSkippingNoise) {
  const PointMatrix points = (PointMatrix(5, 2) << 0, 0, 2, 0, 10, 10, 12, 14, 100, 100).finished();
  const PointMatrix centroids = computeCentroids(points, {0, 0, 1, 1, -1});
  ASSERT_EQ(centroids.rows(), 2);
  EXPECT_EQ(centroids.row(0), (Eigen::RowVector2f(1, 0)));
  EXPECT_EQ(centroids.row(1), (Eigen::RowVector2f(11, 12)));
}

TEST(Centroids, EveryPointTakesTheNearestCentroidsLabel) {
  // The noise point at (4, 1) is nearer cluster 0's centroid (1, 0) than cluster 1's (11, 12);
  // the point labelled 1 at (3, 0) is relabelled 0 as in Contrastive Lift.
  const PointMatrix points =
      (PointMatrix(6, 2) << 0, 0, 2, 0, 10, 10, 12, 14, 4, 1, 3, 0).finished();
  const std::vector<int> labels = {0, 0, 1, 1, -1, 1};
  const PointMatrix centroids = computeCentroids(points, labels);
  EXPECT_TRUE(centroids.row(1).isApprox(Eigen::RowVector2f(25.0f / 3, 8)));
  EXPECT_EQ(assignToNearestCentroid(points, labels), (std::vector<int>{0, 0, 1, 1, 0, 0}));
}

TEST(Centroids, ExplicitCentroidsAndTies) {
  const PointMatrix points = (PointMatrix(3, 1) << -1, 1, 1.2f).finished();
  const PointMatrix centroids = (PointMatrix(2, 1) << 0, 2).finished();
  EXPECT_EQ(nearestCentroid(points, centroids), (std::vector<int>{0, 0, 1}));  // 1 ties: lowest
  EXPECT_EQ(nearestCentroid(points, PointMatrix(0, 1)), (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(assignToNearestCentroid(points, {-1, -1, -1}), (std::vector<int>{-1, -1, -1}));
}

TEST(Centroids, RejectsInconsistentInput) {
  const PointMatrix points = PointMatrix::Random(4, 3);
  EXPECT_THROW(computeCentroids(points, {0, 0, 1}), Error);
  EXPECT_THROW(computeCentroids(points, {0, 0, -2, 1}), Error);
  EXPECT_THROW(computeCentroids(points, {0, 0, 2, 2}), Error);  // cluster 1 is empty
  EXPECT_THROW(nearestCentroid(points, PointMatrix::Zero(2, 2)), Error);
  PointMatrix bad = points;
  bad(1, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(nearestCentroid(bad, PointMatrix::Zero(2, 3)), Error);
  EXPECT_THROW(computeCentroids(bad, {0, 0, 0, 0}), Error);
}

}  // namespace
}  // namespace aerial_lift
