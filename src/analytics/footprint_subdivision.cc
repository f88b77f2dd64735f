#include "footprint_subdivision.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "aerial_lift/analytics/roof_planes.h"
#include "polygon_distance.h"
#include "snapped_segments.h"

namespace aerial_lift {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  bool inside = false;
  int cell = -1;
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Kernel>;
using FaceBaseWithInfo = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceBaseWithInfo>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using FaceHandle = Cdt::Face_handle;
using VertexHandle = Cdt::Vertex_handle;

// Heights closer than this (metres) at one vertex are one mesh vertex.
constexpr double kHeightTolerance = 1e-3;
// Crossings of the outline and the cuts closer than this (metres) are one vertex.
constexpr double kSnapDistance = 1e-3;

Kernel::Point_2 toCgal(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }
Eigen::Vector2d toEigen(const Kernel::Point_2& p) { return {p.x(), p.y()}; }

// The part of the line inside the box (Liang–Barsky); nullopt when it misses the box.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> clipToBox(const CutLine& line, const Bounds2d& box) {
  const Eigen::Vector2d d = line.direction.normalized();
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-12) {
      if (line.point[axis] < box.min[axis] || line.point[axis] > box.max[axis]) return std::nullopt;
      continue;
    }
    double a = (box.min[axis] - line.point[axis]) / d[axis];
    double b = (box.max[axis] - line.point[axis]) / d[axis];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (!(t1 - t0 > 1e-6)) return std::nullopt;
  return std::make_pair(line.point + t0 * d, line.point + t1 * d);
}

}  // namespace

struct FootprintSubdivision::Impl {
  Cdt cdt;
  std::vector<VertexHandle> vertices;  // by info()
  std::vector<Eigen::Vector2d> samples;
  mutable FaceHandle hint;
};

FootprintSubdivision::FootprintSubdivision(const MultiPolygon& footprint, const std::vector<CutLine>& cuts)
    : impl_(std::make_unique<Impl>()) {
  Cdt& cdt = impl_->cdt;
  std::vector<Segment2d> segments;
  auto add_ring = [&](const Ring& ring) {
    const std::size_t n = ring.points.size();
    for (std::size_t i = 0; i < n; ++i) segments.push_back({ring.points[i], ring.points[(i + 1) % n]});
  };
  for (const Polygon& part : footprint) {
    add_ring(part.outer);
    for (const Ring& hole : part.holes) add_ring(hole);
  }
  const std::size_t outline_segments = segments.size();
  Bounds2d box = boundsOf(footprint);
  box.min -= Eigen::Vector2d::Constant(1.0);
  box.max += Eigen::Vector2d::Constant(1.0);
  for (const CutLine& cut : cuts)
    if (const auto segment = clipToBox(cut, box)) segments.push_back({segment->first, segment->second});
  for (const auto& polyline : snapSegments(segments, outline_segments, kSnapDistance))
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) cdt.insert_constraint(toCgal(polyline[i]), toCgal(polyline[i + 1]));

  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    v->info() = impl_->vertices.size();
    impl_->vertices.push_back(v);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const Eigen::Vector2d centroid =
        (toEigen(f->vertex(0)->point()) + toEigen(f->vertex(1)->point()) + toEigen(f->vertex(2)->point())) / 3.0;
    f->info().inside = contains(footprint, centroid);
  }
  // Cells: inside triangles joined across unconstrained edges; each cell's sample is the centroid
  // of its largest triangle.
  std::vector<double> largest;
  for (auto seed = cdt.finite_faces_begin(); seed != cdt.finite_faces_end(); ++seed) {
    if (!seed->info().inside || seed->info().cell >= 0) continue;
    const int cell = static_cast<int>(impl_->samples.size());
    impl_->samples.emplace_back();
    largest.push_back(-1.0);
    std::vector<FaceHandle> stack{seed};
    seed->info().cell = cell;
    while (!stack.empty()) {
      const FaceHandle f = stack.back();
      stack.pop_back();
      const double triangle_area = std::abs(CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
      if (triangle_area > largest[static_cast<std::size_t>(cell)]) {
        largest[static_cast<std::size_t>(cell)] = triangle_area;
        impl_->samples[static_cast<std::size_t>(cell)] =
            (toEigen(f->vertex(0)->point()) + toEigen(f->vertex(1)->point()) + toEigen(f->vertex(2)->point())) / 3.0;
      }
      for (int i = 0; i < 3; ++i) {
        const FaceHandle g = f->neighbor(i);
        if (cdt.is_infinite(g) || !g->info().inside || g->info().cell >= 0 || cdt.is_constrained({f, i})) continue;
        g->info().cell = cell;
        stack.push_back(g);
      }
    }
  }
}

FootprintSubdivision::~FootprintSubdivision() = default;

std::size_t FootprintSubdivision::cellCount() const { return impl_->samples.size(); }

Eigen::Vector2d FootprintSubdivision::cellSample(std::size_t cell) const { return impl_->samples.at(cell); }

std::size_t FootprintSubdivision::cellAt(const Eigen::Vector2d& point) const {
  const Cdt& cdt = impl_->cdt;
  if (cdt.dimension() < 2) return npos;
  const FaceHandle f = cdt.locate(toCgal(point), impl_->hint);
  if (cdt.is_infinite(f)) return npos;
  impl_->hint = f;
  return f->info().inside ? static_cast<std::size_t>(f->info().cell) : npos;
}

std::optional<BuildingMesh> FootprintSubdivision::extrude(double floor_z, const std::vector<Eigen::Vector4d>& planes,
                                                          const std::vector<int>& cell_plane) const {
  const Cdt& cdt = impl_->cdt;
  const auto roof_z = [&](FaceHandle f, VertexHandle v) {
    const auto plane = static_cast<std::size_t>(cell_plane.at(static_cast<std::size_t>(f->info().cell)));
    return planeZ(planes.at(plane), toEigen(v->point()));
  };

  // The distinct heights at every vertex: the floor and the roofs of the cells around it.
  std::vector<std::vector<double>> heights(impl_->vertices.size());
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->info().inside) continue;
    for (int k = 0; k < 3; ++k) {
      const double z = roof_z(f, f->vertex(k));
      if (!(z > floor_z + kHeightTolerance)) return std::nullopt;
      auto& list = heights[f->vertex(k)->info()];
      if (list.empty()) list.push_back(floor_z);
      list.push_back(z);
    }
  }
  BuildingMesh mesh;
  std::vector<std::vector<std::pair<double, std::uint32_t>>> levels(impl_->vertices.size());
  for (std::size_t v = 0; v < heights.size(); ++v) {
    std::sort(heights[v].begin(), heights[v].end());
    const Eigen::Vector2d xy = toEigen(impl_->vertices[v]->point());
    for (double z : heights[v]) {
      if (!levels[v].empty() && z - levels[v].back().first <= kHeightTolerance) continue;
      levels[v].emplace_back(z, static_cast<std::uint32_t>(mesh.vertices.size()));
      mesh.vertices.emplace_back(xy.x(), xy.y(), z);
    }
  }
  // Index into levels[v] of the level nearest to z.
  const auto level_of = [&](VertexHandle v, double z) {
    const auto& list = levels[v->info()];
    std::size_t best = 0;
    for (std::size_t k = 1; k < list.size(); ++k)
      if (std::abs(list[k].first - z) < std::abs(list[best].first - z)) best = k;
    return best;
  };
  const auto vertex_at = [&](VertexHandle v, double z) { return levels[v->info()][level_of(v, z)].second; };
  const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, SurfaceType surface) {
    mesh.triangles.push_back({a, b, c});
    mesh.surfaces.push_back(surface);
  };
  // A vertical wall under the edge u -> w, facing right, from the heights low to high at each end,
  // through every level in between: triangles laddered up the two vertical chains.
  const auto wall = [&](VertexHandle u, double low_u, double high_u, VertexHandle w, double low_w, double high_w) {
    const auto& lu = levels[u->info()];
    const auto& lw = levels[w->info()];
    std::size_t i = level_of(u, low_u), j = level_of(w, low_w);
    const std::size_t top_i = level_of(u, high_u), top_j = level_of(w, high_w);
    while (i < top_i || j < top_j) {
      const bool climb_u = j == top_j || (i < top_i && lu[i + 1].first <= lw[j + 1].first);
      if (climb_u) {
        add(lu[i].second, lw[j].second, lu[i + 1].second, SurfaceType::Wall);
        ++i;
      } else {
        add(lu[i].second, lw[j].second, lw[j + 1].second, SurfaceType::Wall);
        ++j;
      }
    }
  };

  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->info().inside) continue;
    const VertexHandle a = f->vertex(0), b = f->vertex(1), c = f->vertex(2);
    add(vertex_at(a, floor_z), vertex_at(c, floor_z), vertex_at(b, floor_z), SurfaceType::Ground);
    add(vertex_at(a, roof_z(f, a)), vertex_at(b, roof_z(f, b)), vertex_at(c, roof_z(f, c)), SurfaceType::Roof);
    for (int i = 0; i < 3; ++i) {
      // The edge opposite vertex i, u -> w in the face's counter-clockwise order: f lies on its left.
      const VertexHandle u = f->vertex(Cdt::ccw(i)), w = f->vertex(Cdt::cw(i));
      const FaceHandle g = f->neighbor(i);
      const double fu = roof_z(f, u), fw = roof_z(f, w);
      if (cdt.is_infinite(g) || !g->info().inside) {
        wall(u, floor_z, fu, w, floor_z, fw);
        continue;
      }
      const double gu = roof_z(g, u), gw = roof_z(g, w);
      const double du = fu - gu, dw = fw - gw;
      if (std::abs(du) <= kHeightTolerance && std::abs(dw) <= kHeightTolerance) continue;
      if (du < -kHeightTolerance || dw < -kHeightTolerance) {
        if (du > kHeightTolerance || dw > kHeightTolerance) return std::nullopt;  // the roofs cross
        continue;  // g is the higher side and builds this wall
      }
      wall(u, gu, fu, w, gw, fw);
    }
  }
  return mesh;
}

}  // namespace aerial_lift
