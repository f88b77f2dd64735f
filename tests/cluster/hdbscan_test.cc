#include "aerial_lift/cluster/hdbscan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "aerial_lift/cluster/centroids.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/parallel.h"
#include "cluster_test_data.h"

namespace aerial_lift {
namespace {

using testing::adjustedRandIndex;
using testing::gaussianBlobs;
using testing::LabelledPoints;
using testing::withoutNoise;

int noiseLabelled(const HdbscanResult& result, const std::vector<int>& truth, int wanted) {
  int count = 0;
  for (size_t i = 0; i < truth.size(); ++i) count += truth[i] < 0 && result.labels[i] == wanted;
  return count;
}

// Five blobs in [-10, 10]^dim and 100 uniform background points: the blobs are recovered exactly;
// most background points are noise, the rest (near a blob) join it with a low probability.
HdbscanResult expectBlobsRecovered(int dim, unsigned seed, int min_noise) {
  std::mt19937 rng(seed);
  const LabelledPoints data = gaussianBlobs(dim, {200, 250, 300, 200, 150},
                                            std::vector<float>(5, 0.5f), 8.0f, 10.0f, 100, rng);
  HdbscanOptions options;
  options.min_cluster_size = 25;
  const HdbscanResult result = hdbscan(data.points, options);
  EXPECT_EQ(result.cluster_count, 5);
  EXPECT_GE(adjustedRandIndex(withoutNoise(result.labels, data.truth),
                              withoutNoise(data.truth, data.truth)),
            0.95);
  EXPECT_GE(noiseLabelled(result, data.truth, -1), min_noise) << "of 100 background points";
  for (size_t i = 0; i < result.labels.size(); ++i) {
    EXPECT_GE(result.probabilities[i], 0.0f);
    EXPECT_LE(result.probabilities[i], 1.0f);
    if (result.labels[i] < 0) {
      EXPECT_EQ(result.probabilities[i], 0.0f);
    }
  }
  return result;
}

TEST(Hdbscan, GaussianBlobsWithBackgroundIn3D) { expectBlobsRecovered(3, 1, 65); }

TEST(Hdbscan, GaussianBlobsWithBackgroundIn8D) {
  const HdbscanResult result = expectBlobsRecovered(8, 2, 90);
  // In 8-D the background is sparse: a background point that joined a blob is a weaker member
  // than any blob point (the last 100 points are the background).
  const int blob_points = static_cast<int>(result.labels.size()) - 100;
  const float weakest_blob_point = *std::min_element(result.probabilities.begin(),
                                                     result.probabilities.begin() + blob_points);
  const float strongest_background_point = *std::max_element(
      result.probabilities.begin() + blob_points, result.probabilities.end());
  EXPECT_LT(strongest_background_point, weakest_blob_point);
}

TEST(Hdbscan, BlobsOfVaryingDensity) {
  // Spreads 0.1 to 2: no single density threshold (DBSCAN's eps) separates all three.
  std::mt19937 rng(3);
  const LabelledPoints data =
      gaussianBlobs(3, {300, 300, 300}, {0.1f, 0.6f, 2.0f}, 18.0f, 15.0f, 0, rng);
  HdbscanOptions options;
  options.min_cluster_size = 30;
  const HdbscanResult result = hdbscan(data.points, options);
  EXPECT_EQ(result.cluster_count, 3);
  EXPECT_GE(adjustedRandIndex(result.labels, data.truth), 0.95);
}

TEST(Hdbscan, TwoMoonsWhereCentroidsFail) {
  std::mt19937 rng(4);
  const LabelledPoints data = testing::twoMoons(400, 0.05f, rng);
  // The moons are not convex: even the true centroids mislabel a good part of each moon.
  EXPECT_LT(adjustedRandIndex(assignToNearestCentroid(data.points, data.truth), data.truth), 0.7);
  HdbscanOptions options;
  options.min_cluster_size = 20;
  const HdbscanResult result = hdbscan(data.points, options);
  EXPECT_EQ(result.cluster_count, 2);
  EXPECT_GE(adjustedRandIndex(result.labels, data.truth), 0.95);
}

TEST(Hdbscan, GroupsSmallerThanMinClusterSizeAreNoise) {
  std::mt19937 rng(5);
  const LabelledPoints data =
      gaussianBlobs(3, {20, 20, 20}, {0.3f, 0.3f, 0.3f}, 10.0f, 10.0f, 0, rng);
  HdbscanOptions options;
  options.min_cluster_size = 30;
  const HdbscanResult result = hdbscan(data.points, options);
  EXPECT_EQ(result.cluster_count, 0);
  EXPECT_EQ(result.labels, std::vector<int>(60, -1));
  EXPECT_EQ(result.probabilities, std::vector<float>(60, 0.0f));
  options.min_cluster_size = 15;
  EXPECT_EQ(hdbscan(data.points, options).cluster_count, 3);
}

TEST(Hdbscan, FewerPointsThanMinClusterSizeAreNoise) {
  HdbscanOptions options;
  options.min_cluster_size = 10;
  options.allow_single_cluster = true;
  const HdbscanResult result = hdbscan(PointMatrix::Random(9, 3), options);
  EXPECT_EQ(result.cluster_count, 0);
  EXPECT_EQ(result.labels, std::vector<int>(9, -1));
  const HdbscanResult empty = hdbscan(PointMatrix(0, 3), options);
  EXPECT_TRUE(empty.labels.empty());
  EXPECT_TRUE(empty.probabilities.empty());
  EXPECT_EQ(empty.cluster_count, 0);
}

TEST(Hdbscan, DuplicatePoints) {
  PointMatrix points(300, 4);
  points.topRows(200).setConstant(1.0f);
  points.bottomRows(100).setConstant(3.0f);
  HdbscanOptions options;
  options.min_cluster_size = 10;
  const HdbscanResult two = hdbscan(points, options);
  ASSERT_EQ(two.cluster_count, 2);
  for (int i = 0; i < 300; ++i) {
    EXPECT_EQ(two.labels[i], two.labels[i < 200 ? 0 : 299]);
    EXPECT_EQ(two.probabilities[i], 1.0f);
  }
  EXPECT_NE(two.labels[0], two.labels[299]);

  // All points identical: one cluster at most, never an arbitrary split of equal points.
  const PointMatrix same = PointMatrix::Constant(100, 4, 2.0f);
  EXPECT_EQ(hdbscan(same, options).labels, std::vector<int>(100, -1));
  options.allow_single_cluster = true;
  const HdbscanResult single = hdbscan(same, options);
  EXPECT_EQ(single.labels, std::vector<int>(100, 0));
  EXPECT_EQ(single.probabilities, std::vector<float>(100, 1.0f));
}

TEST(Hdbscan, AllowSingleCluster) {
  // One Gaussian blob: no cluster unless the root may be one; then, as in the reference, its
  // members are the points that stay to the last split (fewer than 2 min_cluster_size), around
  // the blob's centre, and assigning to the centroid puts every point in it.
  std::mt19937 rng(6);
  const LabelledPoints data = gaussianBlobs(3, {400}, {1.0f}, 0.0f, 5.0f, 0, rng);
  HdbscanOptions options;
  options.min_cluster_size = 40;
  EXPECT_EQ(hdbscan(data.points, options).cluster_count, 0);
  options.allow_single_cluster = true;
  const HdbscanResult result = hdbscan(data.points, options);
  ASSERT_EQ(result.cluster_count, 1);
  const int members = static_cast<int>(std::count(result.labels.begin(), result.labels.end(), 0));
  EXPECT_GE(members, 40);
  EXPECT_LT(members, 80);
  const Eigen::RowVectorXf centre = data.points.colwise().mean();
  const PointMatrix centroid = computeCentroids(data.points, result.labels);
  EXPECT_LT((centroid.row(0) - centre).norm(), 0.5f);
  EXPECT_EQ(assignToNearestCentroid(data.points, result.labels), std::vector<int>(400, 0));
}

TEST(Hdbscan, EpsilonMergesCloseBlobs) {
  // Two blobs 5 apart and a third far away: with epsilon beyond the close pair's split distance
  // they become one cluster.
  PointMatrix points(900, 3);
  std::mt19937 rng(7);
  std::normal_distribution<float> normal(0.0f, 0.4f);
  const float centres[3] = {0.0f, 5.0f, 40.0f};
  for (int i = 0; i < 900; ++i) {
    points.row(i) << centres[i / 300] + normal(rng), normal(rng), normal(rng);
  }
  HdbscanOptions options;
  options.min_cluster_size = 30;
  const HdbscanResult apart = hdbscan(points, options);
  EXPECT_EQ(apart.cluster_count, 3);
  options.cluster_selection_epsilon = 10.0;
  const HdbscanResult merged = hdbscan(points, options);
  ASSERT_EQ(merged.cluster_count, 2);
  std::vector<int> truth(900, 0);
  for (int i = 600; i < 900; ++i) truth[i] = 1;
  EXPECT_GE(adjustedRandIndex(merged.labels, truth), 0.95);
}

TEST(Hdbscan, Deterministic) {
  std::mt19937 rng(8);
  const LabelledPoints data = gaussianBlobs(5, {300, 300, 300, 300},
                                            std::vector<float>(4, 1.0f), 5.0f, 8.0f, 300, rng);
  HdbscanOptions options;
  options.min_cluster_size = 20;
  options.min_samples = 5;
  setThreadCount(1);
  const HdbscanResult single = hdbscan(data.points, options);
  setThreadCount(2);
  const HdbscanResult first = hdbscan(data.points, options);
  const HdbscanResult second = hdbscan(data.points, options);
  setThreadCount(0);
  EXPECT_EQ(first.labels, second.labels);
  EXPECT_EQ(first.probabilities, second.probabilities);
  EXPECT_EQ(first.labels, single.labels);
  EXPECT_EQ(first.probabilities, single.probabilities);
}

TEST(Hdbscan, RejectsInvalidInput) {
  PointMatrix points = PointMatrix::Random(100, 3);
  HdbscanOptions options;
  options.min_cluster_size = 1;
  EXPECT_THROW(hdbscan(points, options), Error);
  options = {};
  options.min_samples = -1;
  EXPECT_THROW(hdbscan(points, options), Error);
  options = {};
  options.cluster_selection_epsilon = -0.5;
  EXPECT_THROW(hdbscan(points, options), Error);
  options.cluster_selection_epsilon = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(hdbscan(points, options), Error);
  points(17, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(hdbscan(points, HdbscanOptions{}), Error);
  points(17, 2) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(hdbscan(points, HdbscanOptions{}), Error);
}

}  // namespace
}  // namespace aerial_lift
