#pragma once
// Whether a footprint polygon is well formed (OGC simple-feature rules that the area and Boolean
// operations rely on), with the reason when it is not.

#include <string>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

// True when every ring has at least 3 points with finite coordinates and is simple (no
// self-intersection, no repeated vertex, hence non-zero area), every hole lies inside the outer
// ring, the holes do not overlap each other, and no two rings cross or share an edge (touching at
// single points is allowed, as in OGC). Either orientation is accepted. When false and `why` is
// given, it receives one line such as "hole 2 is not inside the outer ring".
bool isValid(const Polygon& polygon, std::string* why = nullptr);

}  // namespace aerial_lift
