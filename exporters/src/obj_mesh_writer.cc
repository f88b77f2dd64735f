// The OBJ mesh file of a building, written by hand: OpenMesh's OBJ writer goes through float32
// (which cannot hold UTM coordinates to the millimetre) and writes no groups.
#include <cstdio>
#include <string>

#include "aerial_lift/core/atomic_file.h"
#include "mesh_files.h"

namespace aerial_lift {

void writeObjMesh(const std::filesystem::path& path, const MeshFile& file) {
  const BuildingMesh& mesh = *file.mesh;
  std::string text;
  for (const std::string& line : meshHeaderLines(file)) text += "# " + line + "\n";
  text += "o building_" + std::to_string(file.building_id) + "\n";
  char line[128];
  for (const Eigen::Vector3d& v : mesh.vertices) {
    std::snprintf(line, sizeof line, "v %.3f %.3f %.3f\n", v.x(), v.y(), v.z());
    text += line;
  }
  for (SurfaceType surface : {SurfaceType::Ground, SurfaceType::Wall, SurfaceType::Roof}) {
    bool grouped = false;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (mesh.surfaces[t] != surface) continue;
      if (!grouped) text += std::string("g ") + surfaceName(surface) + "\n";
      grouped = true;
      const auto& triangle = mesh.triangles[t];
      std::snprintf(line, sizeof line, "f %u %u %u\n", triangle[0] + 1, triangle[1] + 1,
                    triangle[2] + 1);
      text += line;
    }
  }
  writeTextFileAtomically(path, text);
}

}  // namespace aerial_lift
