#include "outline_simplification.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyline_simplification_2/Squared_distance_cost.h>
#include <CGAL/Polyline_simplification_2/Stop_above_cost_threshold.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

#include <algorithm>
#include <cmath>

namespace aerial_lift {
namespace {

namespace simplification = CGAL::Polyline_simplification_2;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = simplification::Vertex_base_2<Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Triangulation = CGAL::Constrained_triangulation_plus_2<Cdt>;
using ConstraintId = Triangulation::Constraint_id;

// The ring's points starting at the vertex where the outline turns most sharply.
std::vector<Kernel::Point_2> fromSharpestCorner(const Ring& ring) {
  const std::size_t n = ring.points.size();
  std::size_t sharpest = 0;
  double sharpest_turn = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = ring.points[i] - ring.points[(i + n - 1) % n];
    const Eigen::Vector2d b = ring.points[(i + 1) % n] - ring.points[i];
    const double turn = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
    if (turn > sharpest_turn) sharpest_turn = turn, sharpest = i;
  }
  std::vector<Kernel::Point_2> points;
  points.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& p = ring.points[(sharpest + k) % n];
    points.emplace_back(p.x(), p.y());
  }
  return points;
}

Ring readRing(const Triangulation& triangulation, ConstraintId id, const Ring& original) {
  Ring ring;
  for (auto v = triangulation.vertices_in_constraint_begin(id); v != triangulation.vertices_in_constraint_end(id);
       ++v)
    ring.points.emplace_back((*v)->point().x(), (*v)->point().y());
  // A closed constraint repeats its first vertex at the end.
  if (ring.points.size() > 1 && ring.points.front() == ring.points.back()) ring.points.pop_back();
  return ring.points.size() >= 3 ? ring : original;
}

}  // namespace

MultiPolygon simplifyOutline(const MultiPolygon& footprint, double tolerance) {
  Triangulation triangulation;
  std::vector<std::vector<ConstraintId>> ids(footprint.size());
  for (std::size_t p = 0; p < footprint.size(); ++p) {
    const auto outer = fromSharpestCorner(footprint[p].outer);
    ids[p].push_back(triangulation.insert_constraint(outer.begin(), outer.end(), true));
    for (const Ring& hole : footprint[p].holes) {
      const auto points = fromSharpestCorner(hole);
      ids[p].push_back(triangulation.insert_constraint(points.begin(), points.end(), true));
    }
  }
  simplification::simplify(triangulation, simplification::Squared_distance_cost(),
                           simplification::Stop_above_cost_threshold(tolerance * tolerance));
  MultiPolygon simplified(footprint.size());
  for (std::size_t p = 0; p < footprint.size(); ++p) {
    simplified[p].outer = readRing(triangulation, ids[p][0], footprint[p].outer);
    for (std::size_t h = 0; h < footprint[p].holes.size(); ++h)
      simplified[p].holes.push_back(readRing(triangulation, ids[p][h + 1], footprint[p].holes[h]));
  }
  return simplified;
}

}  // namespace aerial_lift
