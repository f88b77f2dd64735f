#include "polygon_distance.h"

#include <algorithm>
#include <limits>

namespace aerial_lift {

double distanceToSegment(const Eigen::Vector2d& point, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (point - (a + t * ab)).norm();
}

double distanceToRing(const Eigen::Vector2d& point, const Ring& ring) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = ring.points.size();
  for (std::size_t i = 0; i < n; ++i)
    best = std::min(best, distanceToSegment(point, ring.points[i], ring.points[(i + 1) % n]));
  return best;
}

double distanceToBoundary(const Eigen::Vector2d& point, const MultiPolygon& polygons) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polygon& polygon : polygons) {
    best = std::min(best, distanceToRing(point, polygon.outer));
    for (const Ring& hole : polygon.holes) best = std::min(best, distanceToRing(point, hole));
  }
  return best;
}

Bounds2d boundsOf(const MultiPolygon& polygons) {
  Bounds2d bounds;
  bounds.min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  bounds.max = -bounds.min;
  for (const Polygon& polygon : polygons)
    for (const Eigen::Vector2d& p : polygon.outer.points) {
      bounds.min = bounds.min.cwiseMin(p);
      bounds.max = bounds.max.cwiseMax(p);
    }
  return bounds;
}

}  // namespace aerial_lift
