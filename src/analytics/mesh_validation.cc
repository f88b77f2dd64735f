// GCC 12 warns inside libstdc++ when OpenMesh appends its (deliberately uninitialised) default
// VectorT to a property vector; the warning is about OpenMesh's headers, not this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "aerial_lift/analytics/mesh_validation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace aerial_lift {
namespace {

using OpenTriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

MeshCheck failed(MeshCheck check, const std::string& problem) {
  check.valid = false;
  check.problem = problem;
  return check;
}

std::string triangleName(std::size_t t) { return "triangle " + std::to_string(t); }
std::string vertexName(std::size_t v) { return "vertex " + std::to_string(v); }

// Every directed edge once and its reverse once: closed, edge-manifold, consistently oriented.
std::string edgeProblem(const BuildingMesh& mesh, std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t>& edges) {
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::pair<std::uint32_t, std::uint32_t> edge{mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]};
      if (!edges.emplace(edge, t).second)
        return "the edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
               " is used twice in the same direction (inconsistent orientation or a non-manifold edge), " +
               triangleName(t);
    }
  for (const auto& [edge, t] : edges)
    if (!edges.count({edge.second, edge.first}))
      return "the edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " of " + triangleName(t) +
             " has no opposite: the mesh is not closed";
  return "";
}

// The triangles around every vertex form one fan (the vertex is 2-manifold).
std::string vertexProblem(const BuildingMesh& mesh, const std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t>& edges) {
  std::vector<std::vector<std::size_t>> incident(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t v : mesh.triangles[t]) incident[v].push_back(t);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (incident[v].empty()) return vertexName(v) + " belongs to no triangle";
    // Walk around v: from triangle (v, a, b) across its edge (b, v) to the triangle holding the
    // opposite directed edge (v, b).
    std::size_t t = incident[v].front();
    std::size_t visited = 0;
    do {
      const auto& tri = mesh.triangles[t];
      const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
      const std::uint32_t b = tri[(k + 2) % 3];
      t = edges.at({static_cast<std::uint32_t>(v), b});
      ++visited;
    } while (t != incident[v].front() && visited <= incident[v].size());
    if (visited != incident[v].size())
      return vertexName(v) + " is not manifold (its triangles form more than one fan)";
  }
  return "";
}

}  // namespace

MeshCheck checkMesh(const BuildingMesh& mesh) {
  MeshCheck check;
  check.vertices = mesh.vertices.size();
  check.faces = mesh.triangles.size();
  if (mesh.triangles.empty()) return failed(check, "the mesh has no triangles");
  if (mesh.surfaces.size() != mesh.triangles.size())
    return failed(check, "it has " + std::to_string(mesh.surfaces.size()) + " surface types for " +
                             std::to_string(mesh.triangles.size()) + " triangles");
  std::set<std::array<double, 3>> positions;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Eigen::Vector3d& p = mesh.vertices[v];
    if (!p.allFinite()) return failed(check, vertexName(v) + " has a coordinate that is not finite");
    if (!positions.insert({p.x(), p.y(), p.z()}).second)
      return failed(check, vertexName(v) + " repeats the position of another vertex");
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (std::uint32_t v : tri)
      if (v >= mesh.vertices.size())
        return failed(check, triangleName(t) + " refers to " + vertexName(v) + " of " +
                                 std::to_string(mesh.vertices.size()));
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d normal = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
    if (normal.norm() <= 1e-10) return failed(check, triangleName(t) + " is degenerate");
    check.surface_area += 0.5 * normal.norm();
    // Relative to the first vertex: ENU coordinates may be large.
    const Eigen::Vector3d& o = mesh.vertices.front();
    check.signed_volume += (a - o).dot((mesh.vertices[tri[1]] - o).cross(mesh.vertices[tri[2]] - o)) / 6.0;
  }

  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> edges;
  if (std::string problem = edgeProblem(mesh, edges); !problem.empty()) return failed(check, problem);
  if (std::string problem = vertexProblem(mesh, edges); !problem.empty()) return failed(check, problem);

  // OpenMesh accepts every face of a closed, consistently oriented 2-manifold; it measures the
  // topology.
  OpenTriMesh open_mesh;
  std::vector<OpenTriMesh::VertexHandle> handles;
  for (const Eigen::Vector3d& p : mesh.vertices) handles.push_back(open_mesh.add_vertex({p.x(), p.y(), p.z()}));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (!open_mesh.add_face(handles[tri[0]], handles[tri[1]], handles[tri[2]]).is_valid())
      return failed(check, "OpenMesh rejects " + triangleName(t) + " (complex edge or vertex)");
  }
  for (const auto& halfedge : open_mesh.halfedges())
    if (halfedge.is_boundary()) return failed(check, "the mesh has a boundary edge");
  check.edges = open_mesh.n_edges();
  check.euler_characteristic = static_cast<long>(open_mesh.n_vertices()) - static_cast<long>(open_mesh.n_edges()) +
                               static_cast<long>(open_mesh.n_faces());
  std::vector<int> component(open_mesh.n_faces(), -1);
  for (const auto& seed : open_mesh.faces()) {
    if (component[static_cast<std::size_t>(seed.idx())] >= 0) continue;
    const int id = static_cast<int>(check.components++);
    std::vector<OpenMesh::FaceHandle> stack{seed};
    component[static_cast<std::size_t>(seed.idx())] = id;
    while (!stack.empty()) {
      const OpenMesh::FaceHandle face = stack.back();
      stack.pop_back();
      for (const auto& neighbour : open_mesh.ff_range(face))
        if (component[static_cast<std::size_t>(neighbour.idx())] < 0)
          component[static_cast<std::size_t>(neighbour.idx())] = id, stack.push_back(neighbour);
    }
  }

  SurfaceMesh surface;
  std::vector<SurfaceMesh::Vertex_index> indices;
  for (const Eigen::Vector3d& p : mesh.vertices) indices.push_back(surface.add_vertex({p.x(), p.y(), p.z()}));
  for (const auto& tri : mesh.triangles) surface.add_face(indices[tri[0]], indices[tri[1]], indices[tri[2]]);
  if (CGAL::Polygon_mesh_processing::does_self_intersect(surface))
    return failed(check, "the mesh intersects itself");
  if (!(check.signed_volume > 0)) return failed(check, "the signed volume is not positive (faces point inward)");
  check.valid = true;
  return check;
}

}  // namespace aerial_lift
