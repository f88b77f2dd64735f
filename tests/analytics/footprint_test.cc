#include "aerial_lift/analytics/footprint.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aerial_lift/geometry/polygon_boolean.h"
#include "aerial_lift/geometry/polygon_validity.h"
#include "sampled_buildings.h"

namespace aerial_lift {
namespace {

using testing::rectangle;
using testing::SampledScene;
using testing::SamplingOptions;

std::vector<Eigen::Vector2d> xyOf(const PointChunk& points) {
  std::vector<Eigen::Vector2d> xy;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points.classes[i] == 1) xy.push_back(points.positions[i].head<2>());
  return xy;
}

// The spacing of the roof points: facade points stack up in XY.
double roofSpacing(const PointChunk& points) {
  std::vector<Eigen::Vector2d> xy;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points.classes[i] == 1 && std::abs(points.normals[i].z()) > 0.5) xy.push_back(points.positions[i].head<2>());
  return pointSpacing(xy);
}

// Valid, outer rings counter-clockwise, holes clockwise.
void expectCanonical(const MultiPolygon& footprint) {
  for (const Polygon& part : footprint) {
    std::string why;
    EXPECT_TRUE(isValid(part, &why)) << why;
    EXPECT_GT(signedArea(part.outer), 0);
    for (const Ring& hole : part.holes) EXPECT_LT(signedArea(hole), 0);
  }
}

MultiPolygon footprintOf(const Polygon& shape, const SamplingOptions& sampling = {}) {
  SampledScene scene(sampling);
  scene.addBuilding(1, shape, 0.0, testing::flatRoof(10.0));
  return extractFootprint(xyOf(scene.points()), roofSpacing(scene.points()));
}

TEST(PointSpacing, OfAGrid) {
  std::vector<Eigen::Vector2d> grid;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 30; ++x) grid.emplace_back(0.5 * x, 0.5 * y);
  // Six nearest neighbours on a square grid: four at 0.5, two at 0.5·√2.
  EXPECT_NEAR(pointSpacing(grid), (4 * 0.5 + 2 * 0.5 * std::sqrt(2.0)) / 6, 1e-9);
  EXPECT_EQ(pointSpacing({}), 0.0);
}

TEST(Footprint, RectangleIsRecoveredAndRegularised) {
  const Polygon truth = rectangle(0, 0, 20, 10);
  const MultiPolygon footprint = footprintOf(truth);
  ASSERT_EQ(footprint.size(), 1u);
  expectCanonical(footprint);
  EXPECT_GT(iou(footprint, {truth}), 0.97);
  EXPECT_EQ(footprint[0].outer.points.size(), 4u);  // regularised: exactly a rectangle
  EXPECT_TRUE(footprint[0].holes.empty());
}

TEST(Footprint, RotatedRectangle) {
  const Polygon truth = testing::rotatedRectangle({105.0, -40.0}, 24.0, 11.0, 0.52);
  const MultiPolygon footprint = footprintOf(truth);
  ASSERT_EQ(footprint.size(), 1u);
  expectCanonical(footprint);
  EXPECT_GT(iou(footprint, {truth}), 0.97);
  EXPECT_EQ(footprint[0].outer.points.size(), 4u);
}

TEST(Footprint, LShapeKeepsItsReflexCorner) {
  Polygon truth;
  truth.outer.points = {{0, 0}, {24, 0}, {24, 10}, {10, 10}, {10, 22}, {0, 22}};
  const MultiPolygon footprint = footprintOf(truth);
  ASSERT_EQ(footprint.size(), 1u);
  expectCanonical(footprint);
  EXPECT_GT(iou(footprint, {truth}), 0.96);
  EXPECT_EQ(footprint[0].outer.points.size(), 6u);
}

TEST(Footprint, CourtyardBecomesAHole) {
  Polygon truth = rectangle(0, 0, 30, 30);
  truth.holes.push_back(rectangle(10, 10, 20, 20).outer);
  const MultiPolygon footprint = footprintOf(truth);
  ASSERT_EQ(footprint.size(), 1u);
  expectCanonical(footprint);
  ASSERT_EQ(footprint[0].holes.size(), 1u);
  EXPECT_NEAR(std::abs(signedArea(footprint[0].holes[0])), 100.0, 10.0);
  EXPECT_GT(iou(footprint, {truth}), 0.96);
}

TEST(Footprint, DisjointPartsStaySeparate) {
  SampledScene scene;
  scene.addBuilding(1, rectangle(0, 0, 12, 10), 0.0, testing::flatRoof(8.0));
  scene.addBuilding(1, rectangle(18, 0, 30, 10), 0.0, testing::flatRoof(8.0));
  const MultiPolygon footprint = extractFootprint(xyOf(scene.points()), roofSpacing(scene.points()));
  ASSERT_EQ(footprint.size(), 2u);
  expectCanonical(footprint);
  EXPECT_GT(iou(footprint, {rectangle(0, 0, 12, 10), rectangle(18, 0, 30, 10)}), 0.95);
}

TEST(Footprint, NoiseAndFragments) {
  SamplingOptions noisy;
  noisy.noise_m = 0.1;
  SampledScene scene(noisy);
  const Polygon truth = rectangle(0, 0, 20, 10);
  scene.addBuilding(1, truth, 0.0, testing::flatRoof(12.0));
  auto xy = xyOf(scene.points());
  // A few stray points far away: a fragment, dropped.
  for (int k = 0; k < 5; ++k) xy.emplace_back(60.0 + 0.3 * k, 60.0 + 0.2 * (k % 2));
  const MultiPolygon footprint = extractFootprint(xy, roofSpacing(scene.points()));
  ASSERT_EQ(footprint.size(), 1u);
  expectCanonical(footprint);
  EXPECT_GT(iou(footprint, {truth}), 0.95);
}

TEST(Footprint, TooFewPointsGiveNothing) {
  EXPECT_TRUE(extractFootprint({{0, 0}, {1, 0}}, 1.0).empty());
  EXPECT_TRUE(extractFootprint({{0, 0}, {1, 0}, {0, 1}, {1, 1}}, 1.0).empty());  // below the minimum area
  EXPECT_TRUE(extractFootprint({{0, 0}, {1, 0}, {0, 1}}, 0.0).empty());
}

}  // namespace
}  // namespace aerial_lift
