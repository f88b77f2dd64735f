#include "aerial_lift/exporters/mesh_writers.h"

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/exporters/projected_building.h"
#include "mesh_files.h"
#include "single_line.h"

namespace aerial_lift {

std::uint8_t surfaceCode(SurfaceType surface) {
  switch (surface) {
    case SurfaceType::Ground: return 0;
    case SurfaceType::Wall: return 1;
    case SurfaceType::Roof: return 2;
  }
  throw Error("internal: unknown surface type");
}

const char* surfaceName(SurfaceType surface) {
  switch (surface) {
    case SurfaceType::Ground: return "ground";
    case SurfaceType::Wall: return "wall";
    case SurfaceType::Roof: return "roof";
  }
  throw Error("internal: unknown surface type");
}

std::string surfaceLegend() { return "0 ground, 1 wall, 2 roof"; }

std::vector<std::string> meshHeaderLines(const MeshFile& file) {
  return {"software " + singleLine(file.software),
          "crs " + file.crs->code(),
          "crs_name " + singleLine(file.crs->name),
          "crs_wkt " + singleLine(file.crs->wkt1),
          "building_id " + std::to_string(file.building_id),
          "lod " + file.lod,
          "surface " + surfaceLegend()};
}

std::size_t writeBuildingMeshes(const std::filesystem::path& folder,
                                const BuildingExportContext& context, const MeshFormats& formats) {
  if (!formats.ply && !formats.obj && !formats.draco)
    throw fileError(folder, "no mesh format chosen (ply, obj, drc)");
  const std::vector<ProjectedBuilding> buildings = projectBuildings(context, folder.string());
  std::size_t files = 0;
  writeDirectoryAtomically(folder, [&](const std::filesystem::path& temporary) {
    for (const ProjectedBuilding& building : buildings) {
      MeshFile file;
      file.building_id = building.source->id;
      file.mesh = building.lod22 ? &*building.lod22 : &building.lod12;
      file.lod = building.lod22 ? "2.2" : "1.2";
      file.crs = &context.crs;
      file.software =
          context.software.empty() ? "aerial_lift " AERIAL_LIFT_VERSION : context.software;
      const std::string stem = "building_" + std::to_string(file.building_id);
      if (formats.ply) writePlyMesh(temporary / (stem + ".ply"), file);
      if (formats.obj) writeObjMesh(temporary / (stem + ".obj"), file);
      if (formats.draco) writeDracoMesh(temporary / (stem + ".drc"), file);
      files += formats.ply + formats.obj + formats.draco;
    }
  });
  return files;
}

}  // namespace aerial_lift
