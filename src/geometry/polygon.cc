// Point location is written here rather than taken from CGAL::bounded_side_2 because that function
// wants a sequence of CGAL points, which would mean copying every ring on every query; the walk
// below uses CGAL's exact orientation predicates directly on our points instead.
#include "aerial_lift/geometry/polygon.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

using ExactPredicates = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = ExactPredicates::Point_2;

CgalPoint cgalPoint(const Eigen::Vector2d& p) { return CgalPoint(p.x(), p.y()); }

// Shoelace area and first moments of a ring about `origin`, signed by the ring's orientation.
struct RingMoments {
  double area = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();  // integral of (x, y) over the ring, times area
};

RingMoments ringMoments(const Ring& ring, const Eigen::Vector2d& origin) {
  RingMoments result;
  const auto& points = ring.points;
  const std::size_t n = points.size();
  if (n < 3) return result;
  double twice_area = 0.0;
  Eigen::Vector2d six_moment = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = points[i] - origin;
    const Eigen::Vector2d b = points[(i + 1) % n] - origin;
    const double cross = a.x() * b.y() - b.x() * a.y();
    twice_area += cross;
    six_moment += (a + b) * cross;
  }
  result.area = 0.5 * twice_area;
  result.moment = six_moment / 6.0;
  return result;
}

// Winding number of the ring around p; sets on_boundary (and returns 0) when p lies on the ring.
int windingNumber(const Ring& ring, const CgalPoint& p, bool& on_boundary) {
  const auto& points = ring.points;
  const std::size_t n = points.size();
  int winding = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const CgalPoint a = cgalPoint(points[i]);
    const CgalPoint b = cgalPoint(points[(i + 1) % n]);
    const CGAL::Orientation side = CGAL::orientation(a, b, p);
    if (side == CGAL::COLLINEAR && CGAL::collinear_are_ordered_along_line(a, p, b)) {
      on_boundary = true;
      return 0;
    }
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && side == CGAL::LEFT_TURN) ++winding;
    } else if (b.y() <= p.y() && side == CGAL::RIGHT_TURN) {
      --winding;
    }
  }
  return winding;
}

void reverseIf(Ring& ring, bool condition) {
  if (condition) std::reverse(ring.points.begin(), ring.points.end());
}

}  // namespace

double signedArea(const Ring& ring) {
  if (ring.points.empty()) return 0.0;
  return ringMoments(ring, ring.points.front()).area;
}

double area(const Polygon& polygon) {
  double result = std::abs(signedArea(polygon.outer));
  for (const Ring& hole : polygon.holes) result -= std::abs(signedArea(hole));
  return result;
}

double area(const MultiPolygon& polygons) {
  double result = 0.0;
  for (const Polygon& polygon : polygons) result += area(polygon);
  return result;
}

double perimeter(const Ring& ring) {
  const auto& points = ring.points;
  const std::size_t n = points.size();
  if (n < 2) return 0.0;
  double result = 0.0;
  for (std::size_t i = 0; i < n; ++i) result += (points[(i + 1) % n] - points[i]).norm();
  return result;
}

double perimeter(const Polygon& polygon) {
  double result = perimeter(polygon.outer);
  for (const Ring& hole : polygon.holes) result += perimeter(hole);
  return result;
}

double perimeter(const MultiPolygon& polygons) {
  double result = 0.0;
  for (const Polygon& polygon : polygons) result += perimeter(polygon);
  return result;
}

Eigen::Vector2d centroid(const MultiPolygon& polygons) {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  for (const Polygon& polygon : polygons) {
    if (!polygon.outer.points.empty()) {
      origin = polygon.outer.points.front();
      break;
    }
  }
  double total_area = 0.0;
  Eigen::Vector2d total_moment = Eigen::Vector2d::Zero();
  // Each ring contributes with the sign of its role (outer +, hole -), whatever its orientation.
  auto accumulate = [&](const Ring& ring, double role) {
    const RingMoments m = ringMoments(ring, origin);
    const double sign = m.area < 0.0 ? -role : role;
    total_area += sign * m.area;
    total_moment += sign * m.moment;
  };
  for (const Polygon& polygon : polygons) {
    accumulate(polygon.outer, 1.0);
    for (const Ring& hole : polygon.holes) accumulate(hole, -1.0);
  }
  if (!(std::abs(total_area) > 0.0)) throw Error("centroid of a polygon with zero area");
  return origin + total_moment / total_area;
}

Eigen::Vector2d centroid(const Polygon& polygon) { return centroid(MultiPolygon{polygon}); }

void orient(Polygon& polygon) {
  reverseIf(polygon.outer, signedArea(polygon.outer) < 0.0);
  for (Ring& hole : polygon.holes) reverseIf(hole, signedArea(hole) > 0.0);
}

void orient(MultiPolygon& polygons) {
  for (Polygon& polygon : polygons) orient(polygon);
}

PointLocation locatePoint(const Polygon& polygon, const Eigen::Vector2d& point) {
  const CgalPoint p = cgalPoint(point);
  bool on_boundary = false;
  const int outer_winding = windingNumber(polygon.outer, p, on_boundary);
  if (on_boundary) return PointLocation::on_boundary;
  if (outer_winding == 0) return PointLocation::outside;
  for (const Ring& hole : polygon.holes) {
    const int hole_winding = windingNumber(hole, p, on_boundary);
    if (on_boundary) return PointLocation::on_boundary;
    if (hole_winding != 0) return PointLocation::outside;
  }
  return PointLocation::inside;
}

bool contains(const Polygon& polygon, const Eigen::Vector2d& point) {
  return locatePoint(polygon, point) != PointLocation::outside;
}

bool contains(const MultiPolygon& polygons, const Eigen::Vector2d& point) {
  return std::any_of(polygons.begin(), polygons.end(),
                     [&](const Polygon& polygon) { return contains(polygon, point); });
}

MultiPolygon convexHull(const std::vector<Eigen::Vector2d>& points) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_2> input, hull;
  for (const Eigen::Vector2d& p : points) input.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(input.begin(), input.end(), std::back_inserter(hull));
  if (hull.size() < 3) return {};
  Polygon polygon;
  for (const Kernel::Point_2& p : hull) polygon.outer.points.emplace_back(p.x(), p.y());
  return {polygon};
}

}  // namespace aerial_lift
