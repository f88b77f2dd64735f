#pragma once
// Building footprints as plain 2-D polygons in metres (local ENU or projected) and the measures
// taken from their coordinates alone: area, perimeter, centroid, orientation and point location.

#include <Eigen/Core>
#include <vector>

namespace aerial_lift {

// A closed ring: the edge from the last point back to the first is implicit (last != first).
struct Ring {
  std::vector<Eigen::Vector2d> points;
};

// An outer ring with holes (courtyards). orient() gives the canonical orientation: outer
// counter-clockwise, holes clockwise; the measures below accept either orientation.
struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

// Parts that do not overlap (polygon_boolean.h measures overlapping parts correctly too).
using MultiPolygon = std::vector<Polygon>;

// Shoelace area, positive for a counter-clockwise ring. Computed relative to the first point so
// that projected coordinates in the millions keep their precision.
double signedArea(const Ring& ring);
// |outer| - sum of |hole|, whatever the orientation of the rings.
double area(const Polygon& polygon);
// Sum of the parts' areas.
double area(const MultiPolygon& polygons);

// Boundary length; for polygons the holes' boundaries count too.
double perimeter(const Ring& ring);
double perimeter(const Polygon& polygon);
double perimeter(const MultiPolygon& polygons);

// Area-weighted centroid of the covered region (holes subtract); Error when the area is zero.
Eigen::Vector2d centroid(const Polygon& polygon);
Eigen::Vector2d centroid(const MultiPolygon& polygons);

// Reverses rings as needed so that the outer ring is counter-clockwise and every hole clockwise.
void orient(Polygon& polygon);
void orient(MultiPolygon& polygons);

enum class PointLocation { outside, on_boundary, inside };

// Where a point lies relative to a polygon with holes: a point inside a hole is outside, a point on
// a hole's ring is on the boundary. Exact: uses CGAL's exact orientation predicate on the doubles.
PointLocation locatePoint(const Polygon& polygon, const Eigen::Vector2d& point);
// The closed region: boundary points count as contained.
bool contains(const Polygon& polygon, const Eigen::Vector2d& point);
bool contains(const MultiPolygon& polygons, const Eigen::Vector2d& point);

// The convex hull of the points (CGAL), one counter-clockwise part; empty when they span no area.
MultiPolygon convexHull(const std::vector<Eigen::Vector2d>& points);

}  // namespace aerial_lift
