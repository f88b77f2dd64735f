#include "outline_regularisation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Shape_regularization/regularize_contours.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace aerial_lift {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Contour = std::vector<Point2>;
using Directions = CGAL::Shape_regularization::Contours::User_defined_directions_2<Kernel, Contour>;

// CGAL's user-defined directions accept an edge within 5° of a direction (or its perpendicular)
// and hand the others their neighbours' direction; a ring without any such edge makes CGAL warn
// on stderr and fall back, so such rings are not regularised.
constexpr double kAnchorTolerance = 4.9 * M_PI / 180.0;

// Angle in [0, π/4] between an edge direction and the nearest of direction / its perpendicular.
double deviation(const Eigen::Vector2d& edge, double direction) {
  double angle = std::fmod(std::atan2(edge.y(), edge.x()) - direction, M_PI / 2);
  if (angle < 0) angle += M_PI / 2;
  return std::min(angle, M_PI / 2 - angle);
}

template <class Visit>
void forEachEdge(const Polygon& polygon, Visit visit) {
  auto ring_edges = [&](const Ring& ring) {
    const std::size_t n = ring.points.size();
    for (std::size_t i = 0; i < n; ++i) visit(ring.points[(i + 1) % n] - ring.points[i]);
  };
  ring_edges(polygon.outer);
  for (const Ring& hole : polygon.holes) ring_edges(hole);
}

// Drops repeated and collinear vertices; empty when fewer than three remain.
Ring cleaned(const Contour& contour) {
  Ring ring;
  for (const Point2& p : contour) {
    const Eigen::Vector2d point(p.x(), p.y());
    if (ring.points.empty() || (point - ring.points.back()).norm() > 1e-6) ring.points.push_back(point);
  }
  if (ring.points.size() > 1 && (ring.points.front() - ring.points.back()).norm() <= 1e-6) ring.points.pop_back();
  bool changed = true;
  while (changed && ring.points.size() >= 3) {
    changed = false;
    const std::size_t n = ring.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = ring.points[i] - ring.points[(i + n - 1) % n];
      const Eigen::Vector2d b = ring.points[(i + 1) % n] - ring.points[i];
      if (std::abs(a.x() * b.y() - a.y() * b.x()) <= 1e-9 * a.norm() * b.norm()) {
        ring.points.erase(ring.points.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  if (ring.points.size() < 3) ring.points.clear();
  return ring;
}

std::optional<Ring> regulariseRing(const Ring& ring, double direction, double maximum_offset) {
  bool anchored = false;
  const std::size_t n = ring.points.size();
  for (std::size_t i = 0; i < n; ++i)
    anchored |= deviation(ring.points[(i + 1) % n] - ring.points[i], direction) <= kAnchorTolerance;
  if (!anchored) return std::nullopt;

  Contour contour;
  for (const Eigen::Vector2d& p : ring.points) contour.emplace_back(p.x(), p.y());
  const std::vector<Kernel::Direction_2> axes{Kernel::Direction_2(std::cos(direction), std::sin(direction))};
  const Directions directions(contour, true, axes);
  Contour regularised;
  CGAL::Shape_regularization::Contours::regularize_closed_contour(
      contour, directions, std::back_inserter(regularised), CGAL::parameters::maximum_offset(maximum_offset));
  Ring result = cleaned(regularised);
  if (result.points.empty()) return std::nullopt;
  if ((signedArea(result) > 0) != (signedArea(ring) > 0))
    std::reverse(result.points.begin(), result.points.end());
  return result;
}

}  // namespace

double dominantDirection(const Polygon& polygon) {
  // Angles modulo 90° become full turns when multiplied by four.
  double c = 0.0, s = 0.0;
  forEachEdge(polygon, [&](const Eigen::Vector2d& edge) {
    const double angle = 4.0 * std::atan2(edge.y(), edge.x());
    c += edge.norm() * std::cos(angle);
    s += edge.norm() * std::sin(angle);
  });
  double direction = std::atan2(s, c) / 4.0;
  if (direction < 0) direction += M_PI / 2;
  return direction;
}

double rectilinearShare(const Polygon& polygon, double direction, double tolerance) {
  double aligned = 0.0, total = 0.0;
  forEachEdge(polygon, [&](const Eigen::Vector2d& edge) {
    total += edge.norm();
    if (deviation(edge, direction) <= tolerance) aligned += edge.norm();
  });
  return total > 0 ? aligned / total : 0.0;
}

std::optional<Polygon> regularisePolygon(const Polygon& polygon, double direction, double maximum_offset) {
  Polygon result;
  auto outer = regulariseRing(polygon.outer, direction, maximum_offset);
  if (!outer) return std::nullopt;
  result.outer = std::move(*outer);
  for (const Ring& hole : polygon.holes) {
    auto regularised = regulariseRing(hole, direction, maximum_offset);
    if (!regularised) return std::nullopt;
    result.holes.push_back(std::move(*regularised));
  }
  return result;
}

}  // namespace aerial_lift
