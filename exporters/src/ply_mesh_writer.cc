// The PLY mesh file of a building, written by hand: PlyPointWriter writes vertices alone, and
// OpenMesh's PLY writer stores positions as float32, which cannot hold UTM coordinates to the
// millimetre.
#include <array>
#include <cstring>
#include <vector>

#include "aerial_lift/core/atomic_file.h"
#include "mesh_files.h"

namespace aerial_lift {
namespace {

template <class Value>
void append(std::vector<char>& bytes, const Value& value) {
  const std::size_t at = bytes.size();
  bytes.resize(at + sizeof value);
  std::memcpy(bytes.data() + at, &value, sizeof value);  // the hosts we build for are little-endian
}

}  // namespace

void writePlyMesh(const std::filesystem::path& path, const MeshFile& file) {
  const BuildingMesh& mesh = *file.mesh;
  std::string header = "ply\nformat binary_little_endian 1.0\n";
  for (const std::string& line : meshHeaderLines(file)) header += "comment " + line + "\n";
  header += "element vertex " + std::to_string(mesh.vertices.size()) +
            "\nproperty double x\nproperty double y\nproperty double z\n"
            "element face " +
            std::to_string(mesh.triangles.size()) +
            "\nproperty list uchar uint vertex_indices\nproperty uchar surface\nend_header\n";
  std::vector<char> body;
  body.reserve(mesh.vertices.size() * 24 + mesh.triangles.size() * 14);
  for (const Eigen::Vector3d& v : mesh.vertices)
    append(body, v.x()), append(body, v.y()), append(body, v.z());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    append(body, std::uint8_t{3});
    for (std::uint32_t index : mesh.triangles[t]) append(body, index);
    append(body, surfaceCode(mesh.surfaces[t]));
  }
  AtomicFile out(path);
  out.stream().write(header.data(), static_cast<std::streamsize>(header.size()));
  out.stream().write(body.data(), static_cast<std::streamsize>(body.size()));
  out.commit();
}

}  // namespace aerial_lift
