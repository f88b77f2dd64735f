#include "aerial_lift/analytics/footprint.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "aerial_lift/geometry/polygon_boolean.h"
#include "aerial_lift/geometry/polygon_validity.h"
#include "alpha_shape_outline.h"
#include "outline_refinement.h"
#include "outline_regularisation.h"
#include "outline_simplification.h"
#include "aerial_lift/analytics/point_index.h"
#include "polygon_distance.h"

namespace aerial_lift {
namespace {

// One point per square cell of `cell` metres (the first in input order): facade points stack up
// in XY and would only slow the triangulation down.
std::vector<Eigen::Vector2d> thinned(const std::vector<Eigen::Vector2d>& points, double cell) {
  std::unordered_set<std::uint64_t> occupied;
  std::vector<Eigen::Vector2d> kept;
  for (const Eigen::Vector2d& p : points) {
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() / cell));
    const auto iy = static_cast<std::int64_t>(std::floor(p.y() / cell));
    const std::uint64_t key = (static_cast<std::uint64_t>(ix) << 32) ^ (static_cast<std::uint64_t>(iy) & 0xffffffffu);
    if (occupied.insert(key).second) kept.push_back(p);
  }
  return kept;
}

std::vector<Eigen::Vector2d> withoutIsolated(const std::vector<Eigen::Vector2d>& points, double radius,
                                             std::size_t neighbours) {
  const PointIndex2d index(points);
  std::vector<Eigen::Vector2d> kept;
  for (const Eigen::Vector2d& p : points)
    if (index.countWithin(p, radius) > neighbours) kept.push_back(p);  // the point itself counts once
  return kept;
}

bool isValidFootprint(const MultiPolygon& footprint) {
  for (const Polygon& part : footprint)
    if (!isValid(part)) return false;
  for (std::size_t i = 0; i < footprint.size(); ++i)
    for (std::size_t j = i + 1; j < footprint.size(); ++j)
      if (intersectionArea({footprint[i]}, {footprint[j]}) > 0) return false;
  return true;
}

std::size_t pointsInside(const Polygon& part, const std::vector<Eigen::Vector2d>& points) {
  std::size_t count = 0;
  for (const Eigen::Vector2d& p : points) count += contains(part, p) ? 1 : 0;
  return count;
}

// Moves every vertex that lies within `gap` of another ring by `gap` into its own ring (the area
// the ring encloses: the part for an outer ring, the courtyard for a hole).
void separateTouchingRings(MultiPolygon& footprint, double gap) {
  std::vector<Ring*> rings;
  for (Polygon& part : footprint) {
    rings.push_back(&part.outer);
    for (Ring& hole : part.holes) rings.push_back(&hole);
  }
  for (std::size_t r = 0; r < rings.size(); ++r) {
    Ring& ring = *rings[r];
    const double sign = signedArea(ring) > 0 ? 1.0 : -1.0;
    const std::size_t n = ring.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      bool touches = false;
      for (std::size_t s = 0; s < rings.size() && !touches; ++s)
        touches = s != r && distanceToRing(ring.points[i], *rings[s]) < gap;
      if (!touches) continue;
      const Eigen::Vector2d a = (ring.points[i] - ring.points[(i + n - 1) % n]).normalized();
      const Eigen::Vector2d b = (ring.points[(i + 1) % n] - ring.points[i]).normalized();
      const Eigen::Vector2d inward = sign * (Eigen::Vector2d(-a.y(), a.x()) + Eigen::Vector2d(-b.y(), b.x()));
      if (inward.norm() > 1e-9) ring.points[i] += gap * inward.normalized();
    }
  }
}

// The part regularised when its outline is near-rectilinear and the result is acceptable, its
// edges fitted to the outermost points where that keeps it valid.
std::optional<Polygon> regularisedPart(const Polygon& part, const std::vector<Eigen::Vector2d>& points, double spacing,
                                       const FootprintOptions& options) {
  const double tolerance = options.regularisation_angle_deg * M_PI / 180.0;
  const double direction = dominantDirection(part);
  if (rectilinearShare(part, direction, tolerance) < options.rectilinear_share) return std::nullopt;
  if (!isValid(part)) return std::nullopt;
  auto regularised = regularisePolygon(part, direction, options.regularisation_offset_scale * spacing);
  if (!regularised || !isValid(*regularised)) return std::nullopt;
  if (iou({*regularised}, {part}) < options.regularisation_min_iou) return std::nullopt;
  const auto fitted = fitEdgesToPoints(*regularised, points, options.edge_fit_band_scale * spacing,
                                       options.edge_fit_percentile, options.edge_fit_min_points);
  if (fitted && isValid(*fitted) && iou({*fitted}, {*regularised}) >= options.regularisation_min_iou) return fitted;
  return regularised;
}

}  // namespace

double pointSpacing(const std::vector<Eigen::Vector2d>& points, std::size_t k) {
  if (points.size() < 2) return 0.0;
  const PointIndex2d index(points);
  std::vector<double> means;
  means.reserve(points.size());
  std::vector<std::size_t> neighbours;
  std::vector<double> distances;
  for (const Eigen::Vector2d& p : points) {
    index.nearest(p, k + 1, neighbours, distances);
    double sum = 0.0;
    for (std::size_t i = 1; i < distances.size(); ++i) sum += distances[i];
    means.push_back(sum / static_cast<double>(distances.size() - 1));
  }
  auto middle = means.begin() + static_cast<std::ptrdiff_t>(means.size() / 2);
  std::nth_element(means.begin(), middle, means.end());
  return *middle;
}

MultiPolygon extractFootprint(const std::vector<Eigen::Vector2d>& points, double spacing,
                              const FootprintOptions& options) {
  if (points.size() < 3 || !(spacing > 0)) return {};
  const std::vector<Eigen::Vector2d> kept =
      withoutIsolated(thinned(points, spacing / 4), 2 * spacing, options.isolated_neighbours);
  const double radius = std::max(options.min_alpha_radius_m, options.alpha_scale * spacing);

  MultiPolygon raw;
  for (Polygon& part : alphaShapeRegions(kept, radius)) {
    if (area(part) < options.min_part_area_m2) continue;
    part.holes.erase(std::remove_if(part.holes.begin(), part.holes.end(),
                                    [&](const Ring& hole) { return std::abs(signedArea(hole)) < options.min_hole_area_m2; }),
                     part.holes.end());
    raw.push_back(std::move(part));
  }
  if (raw.empty()) return {};

  const double tolerance = std::max(options.min_simplification_m, options.simplification_scale * spacing);
  MultiPolygon simplified = simplifyOutline(raw, tolerance);
  MultiPolygon result;
  MultiPolygon result_simplified;
  for (std::size_t p = 0; p < simplified.size(); ++p) {
    if (area(simplified[p]) < options.min_part_area_m2 || pointsInside(simplified[p], points) < options.min_part_points)
      continue;
    const auto regularised = regularisedPart(simplified[p], kept, spacing, options);
    result.push_back(regularised ? *regularised : simplified[p]);
    result_simplified.push_back(simplified[p]);
  }
  if (result.empty()) return {};

  // Fall back step by step: regularised parts may come to overlap their neighbours.
  for (MultiPolygon* candidate : {&result, &result_simplified}) {
    separateTouchingRings(*candidate, options.ring_gap_m);
    if (isValidFootprint(*candidate)) {
      orient(*candidate);
      return *candidate;
    }
  }
  return convexHull(kept);
}

}  // namespace aerial_lift
