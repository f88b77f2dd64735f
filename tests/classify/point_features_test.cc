#include "aerial_lift/classify/point_features.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "aerial_lift/core/error.h"
#include "toy_city.h"

namespace aerial_lift {
namespace {

int column(const PointFeatureExtractor& extractor, const std::string& name) {
  const auto& names = extractor.names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::runtime_error("no feature " + name);
  return static_cast<int>(it - names.begin());
}

// Median of one feature over the points of one class.
double medianOf(const PointFeatureExtractor& extractor, const PointChunk& city, const cv::Mat1f& features, int c,
                const std::string& name) {
  std::vector<float> values;
  const int j = column(extractor, name);
  for (int i = 0; i < features.rows; ++i)
    if (city.classes[i] == c) values.push_back(features(i, j));
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

TEST(PointFeatures, TellRoofsGroundCrownsAndCarsApart) {
  const PointChunk city = testing::toyCity(2);
  const PointFeatureExtractor extractor(city, {});
  EXPECT_EQ(extractor.featureCount(), 1 + 4 * 11 + 5u);
  const cv::Mat1f features = extractor.features(0, city.size());
  ASSERT_EQ(features.rows, static_cast<int>(city.size()));
  ASSERT_EQ(features.cols, static_cast<int>(extractor.featureCount()));
  const auto median = [&](int c, const std::string& name) { return medianOf(extractor, city, features, c, name); };
  // Roofs stand 6-15 m above ground, cars 1.5 m, the ground on it.
  EXPECT_GT(median(1, "height_above_ground"), 5.0);
  EXPECT_NEAR(median(2, "height_above_ground"), 0.0, 0.3);
  EXPECT_NEAR(median(3, "height_above_ground"), 1.5, 0.5);
  // Ground and roofs are planar and horizontal; crowns scatter.
  EXPECT_GT(median(2, "planarity@1m"), 0.6);
  EXPECT_LT(median(2, "verticality@1m"), 0.1);
  EXPECT_GT(median(4, "scattering@1m"), 3 * median(2, "scattering@1m"));
  EXPECT_GT(median(4, "excess_green"), 0.1);
  EXPECT_LT(median(1, "excess_green"), 0.05);
  for (int i = 0; i < features.rows; ++i)
    for (int j = 0; j < features.cols; ++j) ASSERT_TRUE(std::isfinite(features(i, j))) << i << " " << j;
  // Rows of chosen points are those rows.
  const cv::Mat1f some = extractor.features(std::vector<std::size_t>{7, 3});
  EXPECT_EQ(cv::norm(some.row(0), features.row(7)), 0.0);
  EXPECT_EQ(cv::norm(some.row(1), features.row(3)), 0.0);
}

TEST(PointFeatures, NamesFollowTheOptionsAndBadOptionsAreRefused) {
  PointFeatureOptions options;
  options.voxel_sizes_m = {0.5, 2.0};
  options.colour = false;
  const std::vector<std::string> names = pointFeatureNames(options);
  EXPECT_EQ(names.size(), 1 + 2 * 11u);
  EXPECT_EQ(names[1], "linearity@0.5m");
  EXPECT_EQ(names.back(), "radius@2m");
  const PointChunk grey = testing::toyCity(3, false);
  EXPECT_NO_THROW(PointFeatureExtractor(grey, options));
  options.colour = true;
  EXPECT_THROW(PointFeatureExtractor(grey, options), Error);  // colour asked of a cloud without
  options.colour = false;
  options.voxel_sizes_m = {0.0};
  EXPECT_THROW(PointFeatureExtractor(grey, options), Error);
  options.voxel_sizes_m = {1.0};
  options.neighbours = 2;
  EXPECT_THROW(PointFeatureExtractor(grey, options), Error);
}

}  // namespace
}  // namespace aerial_lift
