#pragma once
// Hand-made footprints with areas and overlaps that are easy to work out on paper, shared by the
// geometry and building-error tests.

#include <initializer_list>

#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift::testing {

inline Ring ring(std::initializer_list<Eigen::Vector2d> points) { return Ring{points}; }

// Axis-aligned rectangle [x0, x1] x [y0, y1], counter-clockwise.
inline Ring rectangleRing(double x0, double y0, double x1, double y1) {
  return ring({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

inline Polygon rectangle(double x0, double y0, double x1, double y1) {
  return Polygon{rectangleRing(x0, y0, x1, y1), {}};
}

// The 2 x 2 square [0, 2]^2 without its top-right unit square: area 3, perimeter 8.
inline Polygon lShape() {
  return Polygon{ring({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}), {}};
}

// [0, 10]^2 with a clockwise courtyard [hx0, hx1] x [hy0, hy1].
inline Polygon courtyard(double hx0, double hy0, double hx1, double hy1) {
  return Polygon{rectangleRing(0, 0, 10, 10),
                 {ring({{hx0, hy0}, {hx0, hy1}, {hx1, hy1}, {hx1, hy0}})}};
}

}  // namespace aerial_lift::testing
