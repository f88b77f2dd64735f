#pragma once
// Private to the geometry module: our footprints as CGAL polygons over the exact-constructions
// kernel, the form that CGAL's Boolean set operations and polygon validation take.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift::cgal {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon2 = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles2 = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet2 = CGAL::Polygon_set_2<Kernel>;

// The ring with the requested orientation (CGAL::COUNTERCLOCKWISE or CGAL::CLOCKWISE).
Polygon2 toCgal(const Ring& ring, CGAL::Orientation orientation);
// Outer ring counter-clockwise, holes clockwise, as CGAL requires. The rings must be simple.
PolygonWithHoles2 toCgal(const Polygon& polygon);

// Exact area of a polygon set.
Kernel::FT exactArea(const PolygonSet2& set);

}  // namespace aerial_lift::cgal
