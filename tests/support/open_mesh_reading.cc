// GCC 12 warns inside libstdc++ when OpenMesh appends its (deliberately uninitialised) default
// VectorT to a property vector; the warning is about OpenMesh's headers, not this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "open_mesh_reading.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <algorithm>

namespace aerial_lift::testing {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

}  // namespace

OpenMeshReading readWithOpenMesh(const std::filesystem::path& path) {
  OpenMeshReading reading;
  Mesh mesh;
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Custom;
  reading.read = OpenMesh::IO::read_mesh(mesh, path.string(), options);
  if (!reading.read) return reading;
  reading.vertices = mesh.n_vertices();
  reading.closed = true;
  for (const auto halfedge : mesh.halfedges())
    reading.closed = reading.closed && !mesh.is_boundary(halfedge);
  OpenMesh::FPropHandleT<unsigned char> surface;
  const bool has_surface = mesh.get_property_handle(surface, "surface");
  for (const auto face : mesh.faces()) {
    std::array<std::uint32_t, 3> corners{};
    int k = 0;
    for (const auto vertex : mesh.fv_range(face))
      corners[k++ % 3] = static_cast<std::uint32_t>(vertex.idx());
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    reading.faces.push_back(corners);
    if (has_surface) reading.surfaces.push_back(mesh.property(surface, face));
  }
  return reading;
}

}  // namespace aerial_lift::testing
