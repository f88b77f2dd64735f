#include "aerial_lift/analytics/roof_planes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace aerial_lift {
namespace {

struct RoofSample {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3f> normals;
};

// A gable roof over [0, 20] x [0, 10]: eaves at z = 8 (y = 0 and y = 10), ridge z = 12 at y = 5.
RoofSample gable(double noise) {
  RoofSample sample;
  std::mt19937 random(3);
  std::normal_distribution<double> gauss(0.0, noise);
  for (double y = 0.25; y < 10; y += 0.5)
    for (double x = 0.25; x < 20; x += 0.5) {
      const double z = 8.0 + 0.8 * (5.0 - std::abs(y - 5.0));
      sample.points.emplace_back(x + 1000.0, y - 2000.0, z + gauss(random));  // far from the origin
      const float ny = y < 5 ? -0.8f : 0.8f;
      sample.normals.push_back(Eigen::Vector3f(0.0f, ny, 1.0f).normalized());
    }
  return sample;
}

TEST(RoofPlanes, GableGivesTwoPlanesWithTheRightSlope) {
  const RoofSample sample = gable(0.05);
  const auto planes = detectRoofPlanes(sample.points, sample.normals);
  ASSERT_EQ(planes.size(), 2u);
  const double expected_slope = std::atan(0.8) * 180 / M_PI;  // 38.66°
  std::size_t inliers = 0;
  for (const DetectedPlane& plane : planes) {
    EXPECT_NEAR(plane.plane.head<3>().norm(), 1.0, 1e-9);
    EXPECT_GT(plane.plane[2], 0);
    EXPECT_NEAR(slopeDegrees(plane.plane), expected_slope, 1.0);
    inliers += plane.inliers.size();
  }
  EXPECT_GT(inliers, sample.points.size() * 9 / 10);
  // Both planes pass through the ridge at z = 12 and through the eaves at z = 8.
  for (const DetectedPlane& plane : planes) {
    EXPECT_NEAR(planeZ(plane.plane, {1010.0, -1995.0}), 12.0, 0.1);
    const double eave_y = plane.plane[1] < 0 ? -2000.0 : -1990.0;  // the normal leans away from the ridge
    EXPECT_NEAR(planeZ(plane.plane, {1010.0, eave_y}), 8.0, 0.1);
  }
}

TEST(RoofPlanes, CoplanarRegionsAreMerged) {
  // Two flat patches at the same height, 6 m apart: one plane.
  RoofSample sample;
  for (double y = 0.25; y < 8; y += 0.5)
    for (double x = 0.25; x < 30; x += 0.5) {
      if (x > 12 && x < 18) continue;
      sample.points.emplace_back(x, y, 15.0);
      sample.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  const auto planes = detectRoofPlanes(sample.points, sample.normals);
  ASSERT_EQ(planes.size(), 1u);
  EXPECT_EQ(planes[0].inliers.size(), sample.points.size());
  EXPECT_NEAR(slopeDegrees(planes[0].plane), 0.0, 1e-6);
  EXPECT_NEAR(planeZ(planes[0].plane, {3.0, 3.0}), 15.0, 1e-9);
}

TEST(RoofPlanes, TooFewPoints) {
  EXPECT_TRUE(detectRoofPlanes({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}).empty());
}

}  // namespace
}  // namespace aerial_lift
