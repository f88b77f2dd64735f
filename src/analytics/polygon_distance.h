#pragma once
// Private to the analytics module: distances from points to footprint boundaries.

#include <Eigen/Core>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

double distanceToSegment(const Eigen::Vector2d& point, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
double distanceToRing(const Eigen::Vector2d& point, const Ring& ring);
// Distance to the nearest ring (outer or hole) of any part.
double distanceToBoundary(const Eigen::Vector2d& point, const MultiPolygon& polygons);
// The least distance between the boundaries of two footprints (every vertex of each against the
// other's edges): 0 where they touch.
double boundaryGap(const MultiPolygon& a, const MultiPolygon& b);

// Axis-aligned bounds of every outer ring.
struct Bounds2d {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(0.0);
  Eigen::Vector2d max = Eigen::Vector2d::Constant(0.0);
};
Bounds2d boundsOf(const MultiPolygon& polygons);

}  // namespace aerial_lift
