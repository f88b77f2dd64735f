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

namespace {

// The least distance from a vertex of `from` to the boundary of `to`.
double vertexGap(const MultiPolygon& from, const MultiPolygon& to) {
  double gap = std::numeric_limits<double>::infinity();
  for (const Polygon& part : from) {
    for (const Eigen::Vector2d& p : part.outer.points) gap = std::min(gap, distanceToBoundary(p, to));
    for (const Ring& hole : part.holes)
      for (const Eigen::Vector2d& p : hole.points) gap = std::min(gap, distanceToBoundary(p, to));
  }
  return gap;
}


}  // namespace

double boundaryGap(const MultiPolygon& a, const MultiPolygon& b) { return std::min(vertexGap(a, b), vertexGap(b, a)); }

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
