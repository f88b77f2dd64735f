#include "aerial_lift/geometry/polygon_validity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "test_shapes.h"

namespace aerial_lift {
namespace {

using testing::courtyard;
using testing::lShape;
using testing::rectangle;
using testing::rectangleRing;
using testing::ring;

std::string problemOf(const Polygon& polygon) {
  std::string why;
  EXPECT_FALSE(isValid(polygon, &why));
  return why;
}

TEST(PolygonValidity, AcceptsWellFormedFootprints) {
  EXPECT_TRUE(isValid(rectangle(0, 0, 2, 2)));
  EXPECT_TRUE(isValid(lShape()));
  EXPECT_TRUE(isValid(courtyard(4, 4, 6, 6)));
  Polygon clockwise = lShape();
  std::reverse(clockwise.outer.points.begin(), clockwise.outer.points.end());
  EXPECT_TRUE(isValid(clockwise));
  Polygon two_yards = courtyard(1, 1, 3, 3);
  two_yards.holes.push_back(rectangleRing(3, 3, 5, 5));  // touches the first courtyard at (3, 3)
  EXPECT_TRUE(isValid(two_yards));
}

TEST(PolygonValidity, DetectsTheBowTie) {
  const Polygon bow_tie{ring({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), {}};
  EXPECT_NE(problemOf(bow_tie).find("outer ring is not simple"), std::string::npos);
}

TEST(PolygonValidity, DetectsDegenerateRings) {
  EXPECT_NE(problemOf(Polygon{ring({{0, 0}, {1, 0}}), {}}).find("fewer than 3 points"),
            std::string::npos);
  EXPECT_NE(problemOf(Polygon{ring({{0, 0}, {1, 0}, {2, 0}}), {}}).find("not simple"),
            std::string::npos);
  EXPECT_NE(problemOf(Polygon{ring({{0, 0}, {1, 0}, {1, 0}, {1, 1}}), {}}).find("not simple"),
            std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(problemOf(Polygon{ring({{0, 0}, {1, nan}, {1, 1}}), {}}).find("not finite"),
            std::string::npos);
}

TEST(PolygonValidity, DetectsHolesOutsideOrAcrossTheOuterRing) {
  EXPECT_EQ(problemOf(courtyard(20, 20, 22, 22)), "hole 1 is not inside the outer ring");
  EXPECT_EQ(problemOf(courtyard(8, 4, 12, 6)), "hole 1 is not inside the outer ring");
  const Polygon bow_tie_hole{rectangleRing(0, 0, 10, 10), {ring({{1, 1}, {3, 3}, {3, 1}, {1, 3}})}};
  EXPECT_NE(problemOf(bow_tie_hole).find("hole 1 is not simple"), std::string::npos);
}

TEST(PolygonValidity, DetectsOverlappingHoles) {
  Polygon yard = courtyard(1, 1, 4, 4);
  yard.holes.push_back(rectangleRing(3, 3, 6, 6));
  EXPECT_EQ(problemOf(yard), "hole 2 overlaps another hole");
}

TEST(PolygonValidity, DetectsAHoleAlongTheOuterWall) {
  // The courtyard [0, 2] x [4, 6] shares part of the outer ring's left edge: no area is outside,
  // but the rings run along each other.
  EXPECT_EQ(problemOf(courtyard(0, 4, 2, 6)), "two rings cross or share an edge");
}

TEST(PolygonValidity, WhyIsOptional) {
  const Polygon bow_tie{ring({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), {}};
  EXPECT_FALSE(isValid(bow_tie));
}

}  // namespace
}  // namespace aerial_lift
