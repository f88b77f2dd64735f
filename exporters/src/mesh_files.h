#pragma once
// One building's mesh file per format, for writeBuildingMeshes (mesh_writers.h documents the
// layouts), and the header lines the formats share.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/geo/crs.h"

namespace aerial_lift {

struct MeshFile {
  std::uint32_t building_id = 0;
  const BuildingMesh* mesh = nullptr;  // vertices in the output CRS
  std::string lod;                     // "1.2" or "2.2"
  const Crs* crs = nullptr;
  std::string software;
};

// 0 ground, 1 wall, 2 roof.
std::uint8_t surfaceCode(SurfaceType surface);
const char* surfaceName(SurfaceType surface);
// "0 ground, 1 wall, 2 roof".
std::string surfaceLegend();

// "software ...", "crs ...", "crs_name ...", "crs_wkt ...", "building_id N", "lod L",
// "surface 0 ground, 1 wall, 2 roof": each a single line.
std::vector<std::string> meshHeaderLines(const MeshFile& file);

void writePlyMesh(const std::filesystem::path& path, const MeshFile& file);
void writeObjMesh(const std::filesystem::path& path, const MeshFile& file);
void writeDracoMesh(const std::filesystem::path& path, const MeshFile& file);

}  // namespace aerial_lift
