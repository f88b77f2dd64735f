#pragma once
// Private to the analytics module: simplification of a footprint's rings, all at once, with CGAL's
// Polyline_simplification_2 on one constrained triangulation, so that no ring comes to cross
// another or itself (Douglas–Peucker-like, but topology-preserving).

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

// Removes vertices while the simplified ring stays within `tolerance` metres of every removed
// point. Each ring starts at its sharpest corner (the start of a closed constraint is kept).
MultiPolygon simplifyOutline(const MultiPolygon& footprint, double tolerance);

}  // namespace aerial_lift
