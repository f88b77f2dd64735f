#include "alpha_shape_outline.h"

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <map>
#include <utility>

namespace aerial_lift {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Alpha_shape_vertex_base_2<Kernel>;
using FaceBase = CGAL::Alpha_shape_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using AlphaShape = CGAL::Alpha_shape_2<Delaunay>;
using VertexHandle = AlphaShape::Vertex_handle;

Eigen::Vector2d toEigen(const Kernel::Point_2& p) { return {p.x(), p.y()}; }

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// A closed walk that passes a vertex more than once (a region touching itself at a point) cut
// into loops that pass every vertex once; loops of fewer than three vertices are dropped.
std::vector<std::vector<std::size_t>> simpleLoops(const std::vector<std::size_t>& walk) {
  std::vector<std::vector<std::size_t>> loops;
  std::vector<std::size_t> stack;
  std::map<std::size_t, std::size_t> position_in_stack;
  for (std::size_t v : walk) {
    const auto seen = position_in_stack.find(v);
    if (seen == position_in_stack.end()) {
      position_in_stack.emplace(v, stack.size());
      stack.push_back(v);
      continue;
    }
    // The loop from the earlier visit to here closes; v stays on the stack for the rest.
    std::vector<std::size_t> loop(stack.begin() + static_cast<std::ptrdiff_t>(seen->second), stack.end());
    for (std::size_t k = seen->second + 1; k < stack.size(); ++k) position_in_stack.erase(stack[k]);
    stack.resize(seen->second + 1);
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  if (stack.size() >= 3) loops.push_back(std::move(stack));
  return loops;
}

// Boundary edges of the interior faces, directed so that the interior lies on their left, traced
// into closed rings. Where several rings meet at a vertex, the tracer takes the outgoing edge that
// turns furthest left, and a walk that still passes a vertex twice is cut into simple loops.
// Vertices are numbered in the triangulation's own (deterministic) order so that the result does
// not depend on memory addresses.
std::vector<Ring> traceBoundary(const AlphaShape& shape) {
  std::map<VertexHandle, std::size_t> number;
  std::vector<Eigen::Vector2d> position;
  for (auto v = shape.finite_vertices_begin(); v != shape.finite_vertices_end(); ++v) {
    number.emplace(v, position.size());
    position.push_back(toEigen(v->point()));
  }
  std::vector<std::vector<std::size_t>> outgoing(position.size());
  std::size_t remaining = 0;
  for (auto f = shape.finite_faces_begin(); f != shape.finite_faces_end(); ++f) {
    if (shape.classify(f) != AlphaShape::INTERIOR) continue;
    for (int i = 0; i < 3; ++i) {
      const auto neighbour = f->neighbor(i);
      if (!shape.is_infinite(neighbour) && shape.classify(neighbour) == AlphaShape::INTERIOR) continue;
      outgoing[number.at(f->vertex(AlphaShape::ccw(i)))].push_back(number.at(f->vertex(AlphaShape::cw(i))));
      ++remaining;
    }
  }
  std::vector<Ring> rings;
  std::size_t first = 0;
  while (remaining > 0) {
    while (outgoing[first].empty()) ++first;
    std::size_t from = first;
    std::size_t to = outgoing[first].back();
    outgoing[first].pop_back();
    --remaining;
    std::vector<std::size_t> walk{from};
    // Every vertex of a closed boundary has as many outgoing as incoming edges, so the walk
    // returns to `first`.
    while (to != first && !outgoing[to].empty()) {
      walk.push_back(to);
      auto& candidates = outgoing[to];
      const Eigen::Vector2d incoming = position[to] - position[from];
      std::size_t best = 0;
      double best_turn = -4.0;
      for (std::size_t k = 0; k < candidates.size(); ++k) {
        const Eigen::Vector2d out = position[candidates[k]] - position[to];
        const double turn = std::atan2(cross(incoming, out), incoming.dot(out));
        if (turn > best_turn) best_turn = turn, best = k;
      }
      from = to;
      to = candidates[best];
      candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(best));
      --remaining;
    }
    for (const auto& loop : simpleLoops(walk)) {
      Ring ring;
      for (std::size_t v : loop) ring.points.push_back(position[v]);
      rings.push_back(std::move(ring));
    }
  }
  return rings;
}

}  // namespace

MultiPolygon alphaShapeRegions(const std::vector<Eigen::Vector2d>& points, double alpha_radius) {
  std::vector<Kernel::Point_2> cgal_points;
  cgal_points.reserve(points.size());
  for (const Eigen::Vector2d& p : points) cgal_points.emplace_back(p.x(), p.y());
  const AlphaShape shape(cgal_points.begin(), cgal_points.end(), Kernel::FT(alpha_radius * alpha_radius),
                         AlphaShape::REGULARIZED);

  MultiPolygon parts;
  std::vector<Ring> holes;
  for (Ring& ring : traceBoundary(shape)) {
    if (signedArea(ring) > 0)
      parts.push_back(Polygon{std::move(ring), {}});
    else
      holes.push_back(std::move(ring));
  }
  // A hole belongs to the smallest outer ring around the midpoint of its first edge (a point of
  // no other ring: the rings of an alpha shape share no edge).
  for (Ring& hole : holes) {
    const Eigen::Vector2d probe = 0.5 * (hole.points[0] + hole.points[1]);
    Polygon* owner = nullptr;
    double owner_area = 0.0;
    for (Polygon& part : parts) {
      const double part_area = signedArea(part.outer);
      if ((owner == nullptr || part_area < owner_area) &&
          locatePoint(Polygon{part.outer, {}}, probe) == PointLocation::inside)
        owner = &part, owner_area = part_area;
    }
    if (owner != nullptr) owner->holes.push_back(std::move(hole));
  }
  return parts;
}

}  // namespace aerial_lift
