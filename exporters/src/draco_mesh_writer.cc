#include <draco/mesh/triangle_soup_mesh_builder.h>

#include <limits>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "draco_support.h"
#include "mesh_files.h"

namespace aerial_lift {

void writeDracoMesh(const std::filesystem::path& path, const MeshFile& file) {
  const BuildingMesh& mesh = *file.mesh;
  if (file.building_id > static_cast<std::uint32_t>(std::numeric_limits<std::int32_t>::max()))
    throw fileError(path, "building id " + std::to_string(file.building_id) +
                              " does not fit Draco's int32 metadata");
  Eigen::AlignedBox3d bounds;
  for (const Eigen::Vector3d& v : mesh.vertices) bounds.extend(v);
  const Eigen::Vector3d origin = dracoOrigin(bounds);
  std::vector<Eigen::Vector3f> relative;
  Eigen::AlignedBox3d relative_bounds;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    relative.push_back((v - origin).cast<float>());
    relative_bounds.extend(relative.back().cast<double>());
  }

  draco::TriangleSoupMeshBuilder builder;
  builder.Start(static_cast<int>(mesh.triangles.size()));
  const int position =
      builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int surface = builder.AddAttribute(draco::GeometryAttribute::GENERIC, 1, draco::DT_UINT8);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& triangle = mesh.triangles[t];
    const draco::FaceIndex face(static_cast<std::uint32_t>(t));
    builder.SetAttributeValuesForFace(position, face, relative[triangle[0]].data(),
                                      relative[triangle[1]].data(), relative[triangle[2]].data());
    const std::uint8_t code = surfaceCode(mesh.surfaces[t]);
    builder.SetPerFaceAttributeValueForFace(surface, face, &code);
  }
  const DracoPositionQuantization quantization = dracoPositionQuantization(relative_bounds);
  // The geometry metadata first: adding it replaces any attribute metadata.
  auto metadata = dracoGeoreferenceMetadata(origin, *file.crs, file.software, quantization);
  metadata->AddEntryInt("building_id", static_cast<std::int32_t>(file.building_id));
  metadata->AddEntryString("lod", file.lod);
  builder.AddMetadata(std::move(metadata));
  auto surface_metadata = dracoAttributeMetadata("surface", "surface type of the face");
  surface_metadata->AddEntryString("values", surfaceLegend());
  builder.AddAttributeMetadata(surface, std::move(surface_metadata));
  const std::unique_ptr<draco::Mesh> encoded = builder.Finalize();
  if (!encoded) throw fileError(path, "Draco cannot build the mesh");
  AtomicFile out(path);
  commitDracoFile(out, encodeDraco(*encoded, quantization.bits, path));
}

}  // namespace aerial_lift
