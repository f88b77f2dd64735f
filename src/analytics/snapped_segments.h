#pragma once
// Private to the analytics module: segments whose crossings and near-crossings become shared
// vertices, so that a triangulation of them has no needle triangles where three roof lines meet
// at (nearly) one point or a line passes (nearly) through a footprint corner. Written by hand:
// CGAL's Snap_rounding_2 would move every vertex, footprint corners included, onto a grid.

#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

struct Segment2d {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
};

// One polyline per segment, through every point (endpoint or crossing of any two segments) that
// lies within `epsilon` of it; points closer than `epsilon` are merged into the first of them.
// The endpoints of the first `fixed` segments come first, so they keep their exact positions.
// Segments among the first `fixed` are taken not to cross each other (a valid footprint).
std::vector<std::vector<Eigen::Vector2d>> snapSegments(const std::vector<Segment2d>& segments, std::size_t fixed,
                                                       double epsilon);

}  // namespace aerial_lift
