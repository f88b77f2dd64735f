#pragma once
// Reads a mesh file with OpenMesh (an independent PLY and OBJ reader with a half-edge structure)
// for the mesh writers' tests: counts, faces, closedness and the per-face "surface" property.

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace aerial_lift::testing {

struct OpenMeshReading {
  bool read = false;  // OpenMesh accepted the file
  std::size_t vertices = 0;
  std::vector<std::array<std::uint32_t, 3>> faces;  // each starting at its smallest index
  bool closed = false;                              // no boundary half-edge
  std::vector<int> surfaces;                        // the face property "surface", if present
};

OpenMeshReading readWithOpenMesh(const std::filesystem::path& path);

}  // namespace aerial_lift::testing
