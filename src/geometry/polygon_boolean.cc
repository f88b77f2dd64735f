#include "aerial_lift/geometry/polygon_boolean.h"

#include <limits>
#include <string>
#include <vector>

#include "aerial_lift/core/error.h"
#include "aerial_lift/geometry/polygon_validity.h"
#include "cgal_polygon.h"

namespace aerial_lift {
namespace {

using cgal::Kernel;

// The union of the parts, after checking each (CGAL's operations assume valid input).
cgal::PolygonSet2 polygonSet(const MultiPolygon& parts, const char* operand) {
  std::vector<cgal::PolygonWithHoles2> polygons;
  polygons.reserve(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::string why;
    if (!isValid(parts[i], &why))
      throw Error(std::string(operand) + " footprint, part " + std::to_string(i + 1) + ": " + why);
    polygons.push_back(cgal::toCgal(parts[i]));
  }
  cgal::PolygonSet2 set;
  set.join(polygons.begin(), polygons.end());
  return set;
}

struct Overlap {
  Kernel::FT intersection;
  Kernel::FT union_area;
};

Overlap overlap(const MultiPolygon& a, const MultiPolygon& b) {
  const cgal::PolygonSet2 set_a = polygonSet(a, "first");
  const cgal::PolygonSet2 set_b = polygonSet(b, "second");
  cgal::PolygonSet2 common = set_a;
  common.intersection(set_b);
  const Kernel::FT intersection = cgal::exactArea(common);
  return {intersection, cgal::exactArea(set_a) + cgal::exactArea(set_b) - intersection};
}

Ring ringOf(const cgal::Polygon2& polygon) {
  Ring ring;
  ring.points.reserve(polygon.size());
  for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
    ring.points.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
  return ring;
}

MultiPolygon partsOf(const cgal::PolygonSet2& set) {
  std::vector<cgal::PolygonWithHoles2> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  MultiPolygon result;
  for (const cgal::PolygonWithHoles2& part : parts) {
    if (part.is_unbounded()) continue;
    Polygon polygon;
    polygon.outer = ringOf(part.outer_boundary());
    for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole) polygon.holes.push_back(ringOf(*hole));
    orient(polygon);
    result.push_back(std::move(polygon));
  }
  return result;
}

}  // namespace

MultiPolygon intersection(const MultiPolygon& a, const MultiPolygon& b) {
  cgal::PolygonSet2 common = polygonSet(a, "first");
  common.intersection(polygonSet(b, "second"));
  return partsOf(common);
}

MultiPolygon unionOf(const MultiPolygon& a, const MultiPolygon& b) {
  cgal::PolygonSet2 all = polygonSet(a, "first");
  all.join(polygonSet(b, "second"));
  return partsOf(all);
}

double intersectionArea(const MultiPolygon& a, const MultiPolygon& b) {
  return CGAL::to_double(overlap(a, b).intersection);
}

double unionArea(const MultiPolygon& a, const MultiPolygon& b) {
  return CGAL::to_double(overlap(a, b).union_area);
}

double iou(const MultiPolygon& a, const MultiPolygon& b) {
  const Overlap o = overlap(a, b);
  if (o.union_area == 0) return std::numeric_limits<double>::quiet_NaN();
  return CGAL::to_double(o.intersection / o.union_area);
}

}  // namespace aerial_lift
