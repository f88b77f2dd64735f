#pragma once
// Private to the analytics module: the edges of a regularised footprint moved onto the building's
// outermost points. An alpha shape runs through the outermost samples, which lie up to a point
// spacing inside the wall (and further at corners, where the MVS cloud thins out); each edge is
// shifted along its normal to a high percentile of the points next to it. Written by hand: no
// library fits a polygon's edges to points while keeping their directions.

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

// Every edge with at least `min_points` points within `band` metres of it (measured across the
// edge, projecting onto it) moves to the `percentile` of their outward offsets, by at most `band`;
// the vertices become the crossings of consecutive edge lines. nullopt when two consecutive edges
// are too close to parallel for a stable crossing. The result may be invalid; the caller checks.
std::optional<Polygon> fitEdgesToPoints(const Polygon& polygon, const std::vector<Eigen::Vector2d>& points, double band,
                                        double percentile, std::size_t min_points);

}  // namespace aerial_lift
