#include "aerial_lift/analytics/mesh_validation.h"

#include <gtest/gtest.h>

namespace aerial_lift {
namespace {

// The unit cube [0, 1]³ with outward triangles.
BuildingMesh cube() {
  BuildingMesh mesh;
  for (int k = 0; k < 8; ++k) mesh.vertices.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  const std::array<std::array<std::uint32_t, 4>, 6> quads{{
      {0, 2, 3, 1},  // z = 0, facing down
      {4, 5, 7, 6},  // z = 1, up
      {0, 1, 5, 4},  // y = 0
      {2, 6, 7, 3},  // y = 1
      {0, 4, 6, 2},  // x = 0
      {1, 3, 7, 5},  // x = 1
  }};
  for (std::size_t q = 0; q < quads.size(); ++q) {
    const auto& v = quads[q];
    const SurfaceType surface = q == 0 ? SurfaceType::Ground : q == 1 ? SurfaceType::Roof : SurfaceType::Wall;
    mesh.triangles.push_back({v[0], v[1], v[2]});
    mesh.triangles.push_back({v[0], v[2], v[3]});
    mesh.surfaces.push_back(surface);
    mesh.surfaces.push_back(surface);
  }
  return mesh;
}

TEST(MeshValidation, CubeIsAValidSolid) {
  const MeshCheck check = checkMesh(cube());
  EXPECT_TRUE(check.valid) << check.problem;
  EXPECT_EQ(check.vertices, 8u);
  EXPECT_EQ(check.edges, 18u);
  EXPECT_EQ(check.faces, 12u);
  EXPECT_EQ(check.components, 1u);
  EXPECT_EQ(check.euler_characteristic, 2);
  EXPECT_NEAR(check.signed_volume, 1.0, 1e-12);
  EXPECT_NEAR(check.surface_area, 6.0, 1e-12);
}

TEST(MeshValidation, InwardOrientationIsRejected) {
  BuildingMesh mesh = cube();
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  const MeshCheck check = checkMesh(mesh);
  EXPECT_FALSE(check.valid);
  EXPECT_NEAR(check.signed_volume, -1.0, 1e-12);
  EXPECT_NE(check.problem.find("signed volume"), std::string::npos) << check.problem;
}

TEST(MeshValidation, OneFlippedTriangleIsInconsistent) {
  BuildingMesh mesh = cube();
  std::swap(mesh.triangles[5][1], mesh.triangles[5][2]);
  EXPECT_FALSE(checkMesh(mesh).valid);
}

TEST(MeshValidation, MissingTriangleLeavesAHole) {
  BuildingMesh mesh = cube();
  mesh.triangles.pop_back();
  mesh.surfaces.pop_back();
  const MeshCheck check = checkMesh(mesh);
  EXPECT_FALSE(check.valid);
  EXPECT_NE(check.problem.find("not closed"), std::string::npos) << check.problem;
}

TEST(MeshValidation, MalformedMeshes) {
  BuildingMesh bad_index = cube();
  bad_index.triangles[0][0] = 99;
  EXPECT_NE(checkMesh(bad_index).problem.find("refers to vertex 99"), std::string::npos);
  BuildingMesh missing_surface = cube();
  missing_surface.surfaces.pop_back();
  EXPECT_FALSE(checkMesh(missing_surface).valid);
  BuildingMesh duplicate_vertex = cube();
  duplicate_vertex.vertices.push_back(duplicate_vertex.vertices[3]);
  EXPECT_NE(checkMesh(duplicate_vertex).problem.find("repeats the position"), std::string::npos);
  BuildingMesh degenerate = cube();
  degenerate.vertices[7] = degenerate.vertices[6] + 1e-12 * Eigen::Vector3d::UnitX();
  EXPECT_FALSE(checkMesh(degenerate).valid);
  EXPECT_FALSE(checkMesh(BuildingMesh{}).valid);
}

TEST(MeshValidation, TwoCubesSharingOnlyAVertexAreNotManifold) {
  BuildingMesh mesh = cube();
  const BuildingMesh other = cube();
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size()) - 1;  // other's vertex 0 is our vertex 7
  for (std::size_t v = 1; v < other.vertices.size(); ++v) mesh.vertices.push_back(other.vertices[v] + Eigen::Vector3d::Ones());
  for (std::size_t t = 0; t < other.triangles.size(); ++t) {
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) tri[k] = other.triangles[t][k] == 0 ? 7 : other.triangles[t][k] + offset;
    mesh.triangles.push_back(tri);
    mesh.surfaces.push_back(other.surfaces[t]);
  }
  const MeshCheck check = checkMesh(mesh);
  EXPECT_FALSE(check.valid);
  EXPECT_NE(check.problem.find("not manifold"), std::string::npos) << check.problem;
}

TEST(MeshValidation, SelfIntersectionIsFound) {
  // Two unit cubes, one pushed half into the other, as one mesh.
  BuildingMesh mesh = cube();
  const BuildingMesh other = cube();
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Eigen::Vector3d& v : other.vertices) mesh.vertices.push_back(v + Eigen::Vector3d(0.5, 0.25, 0.25));
  for (std::size_t t = 0; t < other.triangles.size(); ++t) {
    mesh.triangles.push_back({other.triangles[t][0] + offset, other.triangles[t][1] + offset, other.triangles[t][2] + offset});
    mesh.surfaces.push_back(other.surfaces[t]);
  }
  const MeshCheck check = checkMesh(mesh);
  EXPECT_FALSE(check.valid);
  EXPECT_NE(check.problem.find("intersects itself"), std::string::npos) << check.problem;
}

}  // namespace
}  // namespace aerial_lift
