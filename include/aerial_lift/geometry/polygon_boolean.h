#pragma once
// Exact overlap measures of footprints (CGAL Boolean set operations over exact constructions):
// intersection and union areas and IoU, holes and overlapping parts handled; and the intersection
// and union regions themselves (rounded back to doubles).

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

// Each MultiPolygon stands for the union of its parts (parts may overlap). Every part must be valid
// (isValid); otherwise these throw Error naming the operand, the part and the problem.
double intersectionArea(const MultiPolygon& a, const MultiPolygon& b);
double unionArea(const MultiPolygon& a, const MultiPolygon& b);
// intersection / union; NaN when both are empty.
double iou(const MultiPolygon& a, const MultiPolygon& b);

// The region common to `a` and `b`, and the region covered by either, as parts that do not
// overlap (outer rings counter-clockwise, holes clockwise); empty when there is none.
MultiPolygon intersection(const MultiPolygon& a, const MultiPolygon& b);
MultiPolygon unionOf(const MultiPolygon& a, const MultiPolygon& b = {});

}  // namespace aerial_lift
