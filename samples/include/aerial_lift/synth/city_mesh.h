#pragma once
// Triangle meshes of a synthetic city, with what every triangle is: its semantic class (the ids
// of the default class table, DESIGN.md §3), surface kind, building id and part (rooftop structure
// index, tree id or car id), so that ray hits yield the per-pixel ground truth.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/synth/city.h"

namespace aerial_lift {

// Class ids of the synthetic scenes (the default table of DESIGN.md §3).
namespace synth_class {
constexpr std::uint8_t kUnlabelled = 0;
constexpr std::uint8_t kBuilding = 1;
constexpr std::uint8_t kGround = 2;
constexpr std::uint8_t kCar = 3;
constexpr std::uint8_t kTree = 4;
}  // namespace synth_class

struct TriangleTag {
  std::uint8_t semantic_class = synth_class::kUnlabelled;
  SurfaceKind surface = SurfaceKind::None;
  std::uint16_t building_id = 0;  // 0 = not a building
  std::uint32_t part = 0;         // rooftop structure index (1-based), tree id or car id; else 0
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<TriangleTag> tags;  // one per triangle

  void addTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   const TriangleTag& tag);
  // A planar quad a-b-c-d (in order around it) as two triangles.
  void addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
               const Eigen::Vector3d& d, const TriangleTag& tag);
  std::size_t size() const { return triangles.size(); }
};

// Terrain plane, buildings (walls from below the terrain, roofs, rooftop structures), tree crowns
// (jittered ellipsoids) and trunks, and cars (body and cabin boxes).
TriangleMesh buildCityMesh(const City& city);

}  // namespace aerial_lift
