#include "cgal_polygon.h"

#include <vector>

namespace aerial_lift::cgal {

Polygon2 toCgal(const Ring& ring, CGAL::Orientation orientation) {
  std::vector<Kernel::Point_2> points;
  points.reserve(ring.points.size());
  for (const Eigen::Vector2d& p : ring.points) points.emplace_back(p.x(), p.y());
  Polygon2 polygon(points.begin(), points.end());
  if (polygon.orientation() != orientation) polygon.reverse_orientation();
  return polygon;
}

PolygonWithHoles2 toCgal(const Polygon& polygon) {
  PolygonWithHoles2 result(toCgal(polygon.outer, CGAL::COUNTERCLOCKWISE));
  for (const Ring& hole : polygon.holes) result.add_hole(toCgal(hole, CGAL::CLOCKWISE));
  return result;
}

Kernel::FT exactArea(const PolygonSet2& set) {
  std::vector<PolygonWithHoles2> parts;
  parts.reserve(set.number_of_polygons_with_holes());
  set.polygons_with_holes(std::back_inserter(parts));
  Kernel::FT total = 0;
  for (const PolygonWithHoles2& part : parts) {
    total += part.outer_boundary().area();
    for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole) total += hole->area();
  }
  return total;
}

}  // namespace aerial_lift::cgal
