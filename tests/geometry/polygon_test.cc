#include "aerial_lift/geometry/polygon.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "aerial_lift/core/error.h"
#include "test_shapes.h"

namespace aerial_lift {
namespace {

using testing::courtyard;
using testing::lShape;
using testing::rectangle;
using testing::rectangleRing;

TEST(Polygon, SignedAreaFollowsOrientation) {
  Ring square = rectangleRing(0, 0, 2, 2);
  EXPECT_DOUBLE_EQ(signedArea(square), 4.0);
  std::reverse(square.points.begin(), square.points.end());
  EXPECT_DOUBLE_EQ(signedArea(square), -4.0);
  EXPECT_DOUBLE_EQ(signedArea(Ring{}), 0.0);
}

TEST(Polygon, SquareMeasures) {
  const Polygon square = rectangle(0, 0, 2, 2);
  EXPECT_DOUBLE_EQ(area(square), 4.0);
  EXPECT_DOUBLE_EQ(perimeter(square), 8.0);
  EXPECT_TRUE(centroid(square).isApprox(Eigen::Vector2d(1, 1)));
}

TEST(Polygon, LShapeMeasures) {
  const Polygon l = lShape();
  EXPECT_DOUBLE_EQ(area(l), 3.0);
  EXPECT_DOUBLE_EQ(perimeter(l), 8.0);
  // A 2 x 1 bar centred at (1, 0.5) plus a unit square centred at (0.5, 1.5): (5/6, 5/6).
  EXPECT_NEAR(centroid(l).x(), 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(centroid(l).y(), 5.0 / 6.0, 1e-12);
}

TEST(Polygon, CourtyardSubtractsTheHoleWhateverItsOrientation) {
  Polygon yard = courtyard(1, 1, 3, 3);
  EXPECT_DOUBLE_EQ(area(yard), 96.0);
  EXPECT_DOUBLE_EQ(perimeter(yard), 48.0);
  // (100 * 5 - 4 * 2) / 96 in both coordinates.
  EXPECT_NEAR(centroid(yard).x(), 492.0 / 96.0, 1e-12);
  EXPECT_NEAR(centroid(yard).y(), 492.0 / 96.0, 1e-12);
  std::reverse(yard.holes[0].points.begin(), yard.holes[0].points.end());
  std::reverse(yard.outer.points.begin(), yard.outer.points.end());
  EXPECT_DOUBLE_EQ(area(yard), 96.0);
  EXPECT_NEAR(centroid(yard).x(), 492.0 / 96.0, 1e-12);
}

TEST(Polygon, KeepsPrecisionAtProjectedCoordinates) {
  // A 0.1 m square at UTM-sized coordinates: a naive shoelace would lose most digits here.
  const Polygon tiny = rectangle(500000.0, 2500000.0, 500000.1, 2500000.1);
  EXPECT_NEAR(area(tiny), 0.01, 1e-9);
  EXPECT_NEAR(centroid(tiny).x(), 500000.05, 1e-6);
  EXPECT_NEAR(centroid(tiny).y(), 2500000.05, 1e-6);
}

TEST(Polygon, MultiPolygonMeasuresAddUp) {
  const MultiPolygon parts{rectangle(0, 0, 2, 2), rectangle(10, 0, 12, 4)};
  EXPECT_DOUBLE_EQ(area(parts), 12.0);
  EXPECT_DOUBLE_EQ(perimeter(parts), 8.0 + 12.0);
  // (4 * (1, 1) + 8 * (11, 2)) / 12.
  EXPECT_NEAR(centroid(parts).x(), 92.0 / 12.0, 1e-12);
  EXPECT_NEAR(centroid(parts).y(), 20.0 / 12.0, 1e-12);
}

TEST(Polygon, CentroidOfNothingIsAnError) {
  EXPECT_THROW(centroid(MultiPolygon{}), Error);
  const Polygon flat{Ring{{{0, 0}, {1, 0}, {2, 0}}}, {}};
  EXPECT_THROW(centroid(flat), Error);
}

TEST(Polygon, OrientMakesOuterCounterClockwiseAndHolesClockwise) {
  Polygon yard = courtyard(4, 4, 6, 6);
  std::reverse(yard.outer.points.begin(), yard.outer.points.end());
  std::reverse(yard.holes[0].points.begin(), yard.holes[0].points.end());
  ASSERT_LT(signedArea(yard.outer), 0.0);
  ASSERT_GT(signedArea(yard.holes[0]), 0.0);
  MultiPolygon parts{yard};
  orient(parts);
  EXPECT_DOUBLE_EQ(signedArea(parts[0].outer), 100.0);
  EXPECT_DOUBLE_EQ(signedArea(parts[0].holes[0]), -4.0);
  orient(parts);  // already canonical: unchanged
  EXPECT_DOUBLE_EQ(signedArea(parts[0].outer), 100.0);
  EXPECT_DOUBLE_EQ(signedArea(parts[0].holes[0]), -4.0);
}

TEST(Polygon, LocatesPointsAgainstRingsAndHoles) {
  const Polygon yard = courtyard(4, 4, 6, 6);
  EXPECT_EQ(locatePoint(yard, {1, 1}), PointLocation::inside);
  EXPECT_EQ(locatePoint(yard, {5, 5}), PointLocation::outside);  // in the courtyard
  EXPECT_EQ(locatePoint(yard, {11, 5}), PointLocation::outside);
  EXPECT_EQ(locatePoint(yard, {0, 5}), PointLocation::on_boundary);
  EXPECT_EQ(locatePoint(yard, {10, 10}), PointLocation::on_boundary);  // a vertex
  EXPECT_EQ(locatePoint(yard, {4, 5}), PointLocation::on_boundary);    // the courtyard's wall
  EXPECT_TRUE(contains(yard, {0, 5}));
  EXPECT_FALSE(contains(yard, {5, 5}));
  // Level with a vertex of the L's re-entrant corner: the ray must not count that vertex twice.
  const Polygon l = lShape();
  EXPECT_EQ(locatePoint(l, {0.5, 1.0}), PointLocation::inside);
  EXPECT_EQ(locatePoint(l, {1.5, 1.5}), PointLocation::outside);
  EXPECT_EQ(locatePoint(l, {1.5, 1.0}), PointLocation::on_boundary);
  EXPECT_EQ(locatePoint(l, {-1.0, 1.0}), PointLocation::outside);
  const MultiPolygon parts{rectangle(0, 0, 1, 1), rectangle(5, 5, 6, 6)};
  EXPECT_TRUE(contains(parts, {5.5, 5.5}));
  EXPECT_FALSE(contains(parts, {3, 3}));
}

TEST(Polygon, PointLocationIgnoresRingOrientation) {
  Polygon yard = courtyard(4, 4, 6, 6);
  std::reverse(yard.outer.points.begin(), yard.outer.points.end());
  std::reverse(yard.holes[0].points.begin(), yard.holes[0].points.end());
  EXPECT_EQ(locatePoint(yard, {1, 1}), PointLocation::inside);
  EXPECT_EQ(locatePoint(yard, {5, 5}), PointLocation::outside);
}

}  // namespace
}  // namespace aerial_lift
