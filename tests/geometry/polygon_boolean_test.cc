#include "aerial_lift/geometry/polygon_boolean.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aerial_lift/core/error.h"
#include "test_shapes.h"

namespace aerial_lift {
namespace {

using testing::courtyard;
using testing::lShape;
using testing::rectangle;
using testing::ring;

TEST(PolygonBoolean, OverlappingSquares) {
  const MultiPolygon a{rectangle(0, 0, 2, 2)};
  const MultiPolygon b{rectangle(1, 1, 3, 3)};
  EXPECT_DOUBLE_EQ(intersectionArea(a, b), 1.0);
  EXPECT_DOUBLE_EQ(unionArea(a, b), 7.0);
  EXPECT_DOUBLE_EQ(iou(a, b), 1.0 / 7.0);
}

TEST(PolygonBoolean, IdenticalDisjointTouchingNested) {
  const MultiPolygon square{rectangle(0, 0, 2, 2)};
  EXPECT_DOUBLE_EQ(iou(square, square), 1.0);
  const MultiPolygon far{rectangle(5, 5, 6, 6)};
  EXPECT_DOUBLE_EQ(intersectionArea(square, far), 0.0);
  EXPECT_DOUBLE_EQ(unionArea(square, far), 5.0);
  EXPECT_DOUBLE_EQ(iou(square, far), 0.0);
  const MultiPolygon neighbour{rectangle(2, 0, 3, 2)};  // shares the edge x = 2
  EXPECT_DOUBLE_EQ(intersectionArea(square, neighbour), 0.0);
  EXPECT_DOUBLE_EQ(unionArea(square, neighbour), 6.0);
  const MultiPolygon big{rectangle(0, 0, 4, 4)};
  const MultiPolygon inner{rectangle(1, 1, 3, 3)};
  EXPECT_DOUBLE_EQ(intersectionArea(big, inner), 4.0);
  EXPECT_DOUBLE_EQ(iou(big, inner), 0.25);
}

TEST(PolygonBoolean, LShapeAgainstItsSquare) {
  EXPECT_DOUBLE_EQ(iou({lShape()}, {rectangle(0, 0, 2, 2)}), 0.75);
  // Clockwise input is accepted.
  Polygon clockwise = lShape();
  std::reverse(clockwise.outer.points.begin(), clockwise.outer.points.end());
  EXPECT_DOUBLE_EQ(intersectionArea({clockwise}, {rectangle(1, 0, 2, 2)}), 1.0);
}

TEST(PolygonBoolean, CourtyardsAreHoles) {
  const MultiPolygon yard{courtyard(4, 4, 6, 6)};
  // A building standing exactly in the courtyard does not overlap.
  EXPECT_DOUBLE_EQ(intersectionArea(yard, {rectangle(4, 4, 6, 6)}), 0.0);
  EXPECT_DOUBLE_EQ(unionArea(yard, {rectangle(4, 4, 6, 6)}), 100.0);
  // [3, 7]^2 around the courtyard: 16 - 4 in common, union 96 + 4.
  EXPECT_DOUBLE_EQ(intersectionArea(yard, {rectangle(3, 3, 7, 7)}), 12.0);
  EXPECT_DOUBLE_EQ(iou(yard, {rectangle(3, 3, 7, 7)}), 0.12);
  // Two courtyard buildings with courtyards shifted by one metre: outer overlap 9 x 10 = 90,
  // minus the union of the courtyards (4 + 4 - 2 = 6) inside it.
  const MultiPolygon shifted_outer{
      Polygon{testing::rectangleRing(1, 0, 11, 10), {testing::rectangleRing(5, 4, 7, 6)}}};
  EXPECT_DOUBLE_EQ(intersectionArea(yard, shifted_outer), 84.0);
  EXPECT_DOUBLE_EQ(unionArea(yard, shifted_outer), 96.0 + 96.0 - 84.0);
}

TEST(PolygonBoolean, OverlappingPartsCountOnce) {
  const MultiPolygon parts{rectangle(0, 0, 2, 2), rectangle(1, 0, 3, 2)};  // union 6, not 8
  EXPECT_DOUBLE_EQ(intersectionArea(parts, parts), 6.0);
  EXPECT_DOUBLE_EQ(unionArea(parts, {rectangle(0, 0, 3, 2)}), 6.0);
  EXPECT_DOUBLE_EQ(iou(parts, {rectangle(0, 0, 3, 2)}), 1.0);
}

TEST(PolygonBoolean, EmptyOperands) {
  const MultiPolygon square{rectangle(0, 0, 2, 2)};
  EXPECT_DOUBLE_EQ(iou(square, {}), 0.0);
  EXPECT_DOUBLE_EQ(unionArea({}, square), 4.0);
  EXPECT_TRUE(std::isnan(iou({}, {})));
}

TEST(PolygonBoolean, InvalidPartIsAnErrorNotACrash) {
  const Polygon bow_tie{ring({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), {}};
  try {
    iou({rectangle(0, 0, 2, 2)}, {rectangle(5, 5, 6, 6), bow_tie});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("second footprint, part 2: outer ring is not simple"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aerial_lift
