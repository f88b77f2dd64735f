#pragma once
// Private to the analytics module: the region a set of 2-D points covers at a given scale — the
// interior of CGAL's 2-D alpha shape (faces whose circumradius is at most the radius), traced into
// rings: outer rings counter-clockwise, holes clockwise, touching rings kept apart as separate rings.

#include <vector>

#include <Eigen/Core>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

// Each polygon carries the holes that lie inside its outer ring; empty when no face qualifies.
MultiPolygon alphaShapeRegions(const std::vector<Eigen::Vector2d>& points, double alpha_radius);

}  // namespace aerial_lift
