#include "outline_refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aerial_lift/analytics/building_heights.h"

namespace aerial_lift {
namespace {

// Consecutive edges must meet at more than this angle (radians) for their crossing to be used.
constexpr double kMinimumCornerAngle = 20.0 * M_PI / 180.0;

struct EdgeLine {
  Eigen::Vector2d a, b;  // the edge
  Eigen::Vector2d normal;  // unit, outward (to the right of a -> b for the canonical orientation)
  double offset = 0.0;     // normal · x on the line
  std::vector<double> offsets;  // of the points next to it
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

std::optional<Polygon> fitEdgesToPoints(const Polygon& polygon, const std::vector<Eigen::Vector2d>& points, double band,
                                        double p, std::size_t min_points) {
  Polygon oriented = polygon;
  orient(oriented);
  std::vector<std::vector<EdgeLine>> rings;
  auto edges_of = [&](const Ring& ring) {
    std::vector<EdgeLine> edges;
    const std::size_t n = ring.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      EdgeLine e;
      e.a = ring.points[i];
      e.b = ring.points[(i + 1) % n];
      const Eigen::Vector2d d = (e.b - e.a).normalized();
      e.normal = Eigen::Vector2d(d.y(), -d.x());
      e.offset = e.normal.dot(e.a);
      edges.push_back(std::move(e));
    }
    return edges;
  };
  rings.push_back(edges_of(oriented.outer));
  for (const Ring& hole : oriented.holes) rings.push_back(edges_of(hole));

  // Each point goes to the nearest edge it projects onto, if within the band.
  for (const Eigen::Vector2d& point : points) {
    EdgeLine* nearest = nullptr;
    double nearest_distance = std::numeric_limits<double>::infinity();
    for (auto& ring : rings)
      for (EdgeLine& e : ring) {
        const Eigen::Vector2d along = e.b - e.a;
        const double t = (point - e.a).dot(along) / along.squaredNorm();
        if (t < 0 || t > 1) continue;
        const double distance = std::abs(e.normal.dot(point) - e.offset);
        if (distance < nearest_distance) nearest_distance = distance, nearest = &e;
      }
    if (nearest && nearest_distance <= band) nearest->offsets.push_back(nearest->normal.dot(point));
  }

  Polygon result;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    auto& edges = rings[r];
    for (EdgeLine& e : edges)
      if (e.offsets.size() >= min_points)
        e.offset = std::clamp(percentile(e.offsets, p), e.offset - band, e.offset + band);
    Ring ring;
    const std::size_t n = edges.size();
    for (std::size_t i = 0; i < n; ++i) {
      const EdgeLine& previous = edges[(i + n - 1) % n];
      const EdgeLine& next = edges[i];
      // Crossing of n1·x = o1 and n2·x = o2.
      const double determinant = cross(previous.normal, next.normal);
      if (std::abs(determinant) < std::sin(kMinimumCornerAngle)) return std::nullopt;
      ring.points.emplace_back((previous.offset * next.normal.y() - next.offset * previous.normal.y()) / determinant,
                               (next.offset * previous.normal.x() - previous.offset * next.normal.x()) / determinant);
    }
    (r == 0 ? result.outer : result.holes.emplace_back()) = std::move(ring);
  }
  return result;
}

}  // namespace aerial_lift
