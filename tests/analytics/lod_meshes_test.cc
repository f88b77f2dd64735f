#include "aerial_lift/analytics/lod_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "aerial_lift/analytics/mesh_validation.h"
#include "sampled_buildings.h"

namespace aerial_lift {
namespace {

using testing::rectangle;

std::size_t countSurfaces(const BuildingMesh& mesh, SurfaceType surface) {
  return static_cast<std::size_t>(std::count(mesh.surfaces.begin(), mesh.surfaces.end(), surface));
}

double roofArea(const BuildingMesh& mesh) {
  double sum = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.surfaces[t] != SurfaceType::Roof) continue;
    const auto& v = mesh.triangles[t];
    sum += 0.5 * (mesh.vertices[v[1]] - mesh.vertices[v[0]]).cross(mesh.vertices[v[2]] - mesh.vertices[v[0]]).norm();
  }
  return sum;
}

Eigen::Vector4d planeThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  if (n.z() < 0) n = -n;
  return {n.x(), n.y(), n.z(), -n.dot(a)};
}

// Roof points sampled on `roof` over the footprint, each assigned to the plane it lies on.
struct ExactRoof {
  std::vector<Eigen::Vector3d> points;
  std::vector<DetectedPlane> planes;
};

ExactRoof sampleRoof(const MultiPolygon& footprint, const std::vector<Eigen::Vector4d>& planes,
                     const testing::RoofFunction& roof) {
  ExactRoof result;
  for (const Eigen::Vector4d& p : planes) result.planes.push_back({p, {}});
  for (double y = -50.25; y < 50; y += 0.5)
    for (double x = -50.25; x < 50; x += 0.5) {
      const Eigen::Vector2d xy(x, y);
      if (!contains(footprint, xy)) continue;
      const double z = roof(xy);
      for (std::size_t k = 0; k < planes.size(); ++k)
        if (std::abs(planeZ(planes[k], xy) - z) < 1e-6) {
          result.planes[k].inliers.push_back(result.points.size());
          break;
        }
      result.points.emplace_back(x, y, z);
    }
  return result;
}

TEST(Lod12, BoxIsAClosedPrismWithTheExactVolume) {
  const MultiPolygon footprint{rectangle(0, 0, 20, 10)};
  const auto mesh = lod12Mesh(footprint, 1.0, 13.0);
  ASSERT_TRUE(mesh.has_value());
  const MeshCheck check = checkMesh(*mesh);
  EXPECT_TRUE(check.valid) << check.problem;
  EXPECT_EQ(check.euler_characteristic, 2);
  EXPECT_EQ(check.components, 1u);
  EXPECT_NEAR(check.signed_volume, 2400.0, 1e-6);
  EXPECT_EQ(mesh->vertices.size(), 8u);
  EXPECT_EQ(countSurfaces(*mesh, SurfaceType::Ground), 2u);
  EXPECT_EQ(countSurfaces(*mesh, SurfaceType::Roof), 2u);
  EXPECT_EQ(countSurfaces(*mesh, SurfaceType::Wall), 8u);
  for (std::size_t t = 0; t < mesh->triangles.size(); ++t) {
    const auto& v = mesh->triangles[t];
    const Eigen::Vector3d normal = (mesh->vertices[v[1]] - mesh->vertices[v[0]]).cross(mesh->vertices[v[2]] - mesh->vertices[v[0]]);
    if (mesh->surfaces[t] == SurfaceType::Roof) {
      EXPECT_GT(normal.z(), 0);
    } else if (mesh->surfaces[t] == SurfaceType::Ground) {
      EXPECT_LT(normal.z(), 0);
    } else {
      EXPECT_NEAR(normal.z(), 0, 1e-9);
    }
  }
}

TEST(Lod12, CourtyardMakesATorus) {
  Polygon yard = rectangle(0, 0, 30, 30);
  yard.holes.push_back(rectangle(10, 10, 20, 20).outer);
  orient(yard);
  const auto mesh = lod12Mesh({yard}, 0.0, 9.0);
  ASSERT_TRUE(mesh.has_value());
  const MeshCheck check = checkMesh(*mesh);
  EXPECT_TRUE(check.valid) << check.problem;
  EXPECT_EQ(check.euler_characteristic, 0);  // genus 1
  EXPECT_NEAR(check.signed_volume, 800.0 * 9.0, 1e-6);
}

TEST(Lod12, TwoPartsAreTwoComponentsAndLowRoofsAreRaised) {
  const auto mesh = lod12Mesh({rectangle(0, 0, 10, 10), rectangle(20, 0, 25, 10)}, 5.0, 2.0, 0.5);
  ASSERT_TRUE(mesh.has_value());
  const MeshCheck check = checkMesh(*mesh);
  EXPECT_TRUE(check.valid) << check.problem;
  EXPECT_EQ(check.components, 2u);
  EXPECT_EQ(check.euler_characteristic, 4);
  EXPECT_NEAR(check.signed_volume, 150.0 * 0.5, 1e-9);
}

TEST(Lod22, GableIsTheLowerEnvelopeOfTwoPlanes) {
  const MultiPolygon footprint{rectangle(0, 0, 20, 10)};
  const std::vector<Eigen::Vector4d> planes{planeThrough({0, 0, 8}, {20, 0, 8}, {0, 5, 12}),
                                            planeThrough({0, 10, 8}, {20, 10, 8}, {0, 5, 12})};
  const ExactRoof roof = sampleRoof(footprint, planes, testing::gableRoof(5.0, 5.0, 8.0, 12.0));
  const RoofRaster raster = rasteriseRoof(footprint, roof.points, roof.planes);
  const auto mesh = lod22Mesh(footprint, 0.0, 12.0, roof.planes, raster, roof.points, 0.0);
  ASSERT_TRUE(mesh.has_value());
  const MeshCheck check = checkMesh(*mesh);
  EXPECT_TRUE(check.valid) << check.problem;
  EXPECT_EQ(check.euler_characteristic, 2);
  EXPECT_NEAR(check.signed_volume, 20 * 10 * 8 + 20 * 10 * 4 / 2.0, 1e-6);
  EXPECT_NEAR(roofArea(*mesh), 2 * 20 * std::hypot(5.0, 4.0), 1e-6);
  double top = 0.0;
  for (const Eigen::Vector3d& v : mesh->vertices) top = std::max(top, v.z());
  EXPECT_NEAR(top, 12.0, 1e-9);
}

TEST(Lod22, HipRoofFromFourPlanes) {
  const MultiPolygon footprint{rectangle(0, 0, 20, 12)};
  const std::vector<Eigen::Vector4d> planes{
      planeThrough({0, 0, 6}, {20, 0, 6}, {10, 6, 9}), planeThrough({0, 12, 6}, {20, 12, 6}, {10, 6, 9}),
      planeThrough({0, 0, 6}, {0, 12, 6}, {6, 6, 9}), planeThrough({20, 0, 6}, {20, 12, 6}, {14, 6, 9})};
  const ExactRoof roof = sampleRoof(footprint, planes, testing::hipRoof(0, 0, 20, 12, 6.0, 9.0));
  const RoofRaster raster = rasteriseRoof(footprint, roof.points, roof.planes);
  const auto mesh = lod22Mesh(footprint, 0.0, 9.0, roof.planes, raster, roof.points, 0.0);
  ASSERT_TRUE(mesh.has_value());
  const MeshCheck check = checkMesh(*mesh);
  EXPECT_TRUE(check.valid) << check.problem;
  // Base 20·12·6 plus the hip: span·rise·(length − span)/2 + span²·rise/3.
  EXPECT_NEAR(check.signed_volume, 1440.0 + 12 * 3 * 8 / 2.0 + 144 * 3 / 3.0, 1e-6);
}

TEST(Lod22, SteppedFlatRoofIsPartitioned) {
  const MultiPolygon footprint{rectangle(0, 0, 30, 12)};
  const std::vector<Eigen::Vector4d> planes{{0, 0, 1, -10.0}, {0, 0, 1, -16.0}};
  const ExactRoof roof =
      sampleRoof(footprint, planes, [](const Eigen::Vector2d& p) { return p.x() < 15 ? 10.0 : 16.0; });
  const RoofRaster raster = rasteriseRoof(footprint, roof.points, roof.planes);
  const auto mesh = lod22Mesh(footprint, 0.0, 16.0, roof.planes, raster, roof.points, 0.0);
  ASSERT_TRUE(mesh.has_value());
  const MeshCheck check = checkMesh(*mesh);
  EXPECT_TRUE(check.valid) << check.problem;
  EXPECT_EQ(check.euler_characteristic, 2);
  EXPECT_NEAR(check.signed_volume, 15 * 12 * 10 + 15 * 12 * 16, 1e-6);
}

TEST(Lod22, NothingWithoutPlanesOrWhenThePlanesDoNotFit) {
  const MultiPolygon footprint{rectangle(0, 0, 20, 10)};
  const ExactRoof flat = sampleRoof(footprint, {Eigen::Vector4d(0, 0, 1, -10)}, testing::flatRoof(10.0));
  const RoofRaster raster = rasteriseRoof(footprint, flat.points, flat.planes);
  EXPECT_FALSE(lod22Mesh(footprint, 0.0, 10.0, {}, raster, flat.points, 0.0).has_value());
  // A plane 3 m below the points explains none of them.
  const std::vector<DetectedPlane> wrong{{Eigen::Vector4d(0, 0, 1, -7), flat.planes[0].inliers}};
  EXPECT_FALSE(lod22Mesh(footprint, 0.0, 10.0, wrong, raster, flat.points, 0.0).has_value());
}

}  // namespace
}  // namespace aerial_lift
