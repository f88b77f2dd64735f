#include "aerial_lift/analytics/building_heights.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sampled_buildings.h"

namespace aerial_lift {
namespace {

TEST(Percentile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2, 4, 5}, 50), 3.0);
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2, 4, 5}, 0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2, 4, 5}, 100), 5.0);
  EXPECT_DOUBLE_EQ(percentile({0, 10}, 70), 7.0);
  EXPECT_DOUBLE_EQ(percentile({0, 10}, 150), 10.0);  // clamped
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
}

TEST(RoofHeights, RobustEndsIgnoreAFewOutliers) {
  std::vector<double> z(1000);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = 10.0 + 0.001 * static_cast<double>(i);  // 10.000 .. 10.999
  z[0] = -50.0;
  z[1] = 80.0;
  const RoofHeights heights = roofHeights(z, {});
  EXPECT_NEAR(heights.min, 10.005, 0.01);
  EXPECT_NEAR(heights.max, 10.994, 0.01);
  EXPECT_NEAR(heights.p50, 10.5, 0.01);
  EXPECT_NEAR(heights.p70, 10.7, 0.01);
  // With a surface, the ends come from it and the middle percentiles still from the points.
  std::vector<double> surface(1000, 10.5);
  surface[0] = 9.0;  // a single low cell is below the 0.5th percentile
  surface.back() = 12.0;
  const RoofHeights from_surface = roofHeights(z, surface);
  EXPECT_DOUBLE_EQ(from_surface.min, 10.5);
  // The surface lies below the points' p70: max is widened to it, so the heights stay ordered.
  EXPECT_DOUBLE_EQ(from_surface.max, from_surface.p70);
  EXPECT_DOUBLE_EQ(from_surface.p70, heights.p70);
  for (int k = 0; k < 20; ++k) surface[k] = 9.0, surface[999 - k] = 12.0;  // 2 % at each end
  EXPECT_DOUBLE_EQ(roofHeights(z, surface).min, 9.0);
  EXPECT_DOUBLE_EQ(roofHeights(z, surface).max, 12.0);
}

TEST(ConsistentRoofPoints, DropsIsolatedPointsAboveAndBelowButKeepsSteps) {
  std::vector<Eigen::Vector3d> points;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) points.emplace_back(x, y, x < 10 ? 10.0 : 13.0);  // a 3 m step at x = 10
  points.emplace_back(4.5, 4.5, 16.0);  // 6 m above the roof
  points.emplace_back(15.5, 4.5, 9.0);  // 4 m below the upper level
  const auto kept = consistentRoofPoints(points);
  EXPECT_EQ(kept.size(), 400u);
  for (std::size_t k : kept) EXPECT_LT(k, 400u);
}

TEST(GroundPoints, LowPercentileOutsideTheFootprintWithinTheBuffer) {
  std::vector<Eigen::Vector3d> ground;
  for (int y = -20; y <= 30; ++y)
    for (int x = -20; x <= 40; ++x) {
      const double distance_out = std::max({-x, x - 20, -y, y - 10, 0});
      // 1 m inside the ring of 4 m around the footprint, 5 m further out, 9 m inside it.
      const bool inside = x > 0 && x < 20 && y > 0 && y < 10;
      ground.emplace_back(x, y, inside ? 9.0 : distance_out <= 4 ? 1.0 : 5.0);
    }
  const GroundPoints points(ground);
  const MultiPolygon footprint{testing::rectangle(0, 0, 20, 10)};
  EXPECT_DOUBLE_EQ(*points.heightAround(footprint, 4.0, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(*points.heightAround(footprint, 4.0, 100.0), 1.0);
  EXPECT_DOUBLE_EQ(*points.heightAround(footprint, 8.0, 100.0), 5.0);
  EXPECT_FALSE(points.heightAround({testing::rectangle(100, 100, 110, 110)}, 4.0, 5.0).has_value());
  EXPECT_FALSE(GroundPoints({}).heightAround(footprint, 4.0, 5.0).has_value());
}

}  // namespace
}  // namespace aerial_lift
