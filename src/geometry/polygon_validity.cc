#include "aerial_lift/geometry/polygon_validity.h"

#include <CGAL/Boolean_set_operations_2/Gps_polygon_validation.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <cmath>
#include <vector>

#include "cgal_polygon.h"

namespace aerial_lift {
namespace {

bool fail(std::string* why, const std::string& reason) {
  if (why) *why = reason;
  return false;
}

std::string holeName(std::size_t index) { return "hole " + std::to_string(index + 1); }

// The problem with one ring on its own, or "" when it is fine.
std::string ringProblem(const Ring& ring) {
  if (ring.points.size() < 3) return "has fewer than 3 points";
  using ExactPredicates = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<ExactPredicates::Point_2> points;
  points.reserve(ring.points.size());
  for (const Eigen::Vector2d& p : ring.points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      return "has a coordinate that is not finite";
    points.emplace_back(p.x(), p.y());
  }
  // A simple ring always encloses a non-zero area, so degenerate (collinear) rings fail here too.
  const ExactPredicates kernel{};
  if (!CGAL::is_simple_2(points.begin(), points.end(), kernel))
    return "is not simple (it crosses or touches itself, or repeats a vertex)";
  return "";
}

}  // namespace

bool isValid(const Polygon& polygon, std::string* why) {
  if (const std::string problem = ringProblem(polygon.outer); !problem.empty())
    return fail(why, "outer ring " + problem);
  for (std::size_t i = 0; i < polygon.holes.size(); ++i) {
    if (const std::string problem = ringProblem(polygon.holes[i]); !problem.empty())
      return fail(why, holeName(i) + " " + problem);
  }
  if (polygon.holes.empty()) return true;

  const cgal::Polygon2 outer = cgal::toCgal(polygon.outer, CGAL::COUNTERCLOCKWISE);
  cgal::PolygonSet2 holes_so_far;
  for (std::size_t i = 0; i < polygon.holes.size(); ++i) {
    const cgal::Polygon2 hole = cgal::toCgal(polygon.holes[i], CGAL::COUNTERCLOCKWISE);
    cgal::PolygonSet2 outside(hole);
    outside.difference(outer);
    if (!outside.is_empty()) return fail(why, holeName(i) + " is not inside the outer ring");
    if (holes_so_far.do_intersect(hole)) return fail(why, holeName(i) + " overlaps another hole");
    holes_so_far.join(hole);
  }
  // The checks above see overlapping areas; this sweep also catches rings that cross or run along
  // each other without enclosing any common area.
  cgal::PolygonSet2::Traits_2 traits;
  if (!CGAL::are_holes_and_boundary_pairwise_disjoint(cgal::toCgal(polygon), traits))
    return fail(why, "two rings cross or share an edge");
  return true;
}

}  // namespace aerial_lift
