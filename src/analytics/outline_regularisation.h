#pragma once
// Private to the analytics module: near-rectilinear footprints made exactly rectilinear with CGAL
// Shape_regularization's closed-contour regularisation towards the outline's dominant direction
// and its perpendicular.

#include <optional>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

// The length-weighted dominant direction of the polygon's edges modulo 90°, radians in [0, π/2).
double dominantDirection(const Polygon& polygon);

// Share of the boundary length (holes included) whose edges run within `tolerance` radians of
// `direction` or its perpendicular.
double rectilinearShare(const Polygon& polygon, double direction, double tolerance);

// Every ring rotated edge by edge onto `direction` or its perpendicular, near-collinear parallel
// edges (offset up to `maximum_offset` metres) merged. Orientation is kept. nullopt when a ring
// has no edge close enough to the directions to anchor the regularisation or degenerates.
// The result may be invalid; the caller checks.
std::optional<Polygon> regularisePolygon(const Polygon& polygon, double direction, double maximum_offset);

}  // namespace aerial_lift
