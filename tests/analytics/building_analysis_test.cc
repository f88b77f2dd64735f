#include "aerial_lift/analytics/building_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aerial_lift/analytics/mesh_validation.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/geometry/polygon_boolean.h"
#include "sampled_buildings.h"

namespace aerial_lift {
namespace {

using testing::rectangle;
using testing::SampledScene;
using testing::SamplingOptions;

const Georeference& georeference() {
  static const Georeference g = Georeference::atOrigin(52.0, 4.37, 0.0);
  return g;
}

BuildingInventory analyse(const SampledScene& scene) {
  Progress::setQuiet(true);
  return analyseBuildings(scene.points(), ClassTable::defaults(), georeference());
}

void expectValidMeshes(const Building& b) {
  const MeshCheck lod12 = checkMesh(b.lod12);
  EXPECT_TRUE(lod12.valid) << "building " << b.id << " LoD1.2: " << lod12.problem;
  EXPECT_NEAR(lod12.signed_volume, area(b.footprint) * (b.roof_z_70p - b.ground_z), 1e-6 * lod12.signed_volume);
  if (b.lod22) {
    const MeshCheck lod22 = checkMesh(*b.lod22);
    EXPECT_TRUE(lod22.valid) << "building " << b.id << " LoD2.2: " << lod22.problem;
  }
}

TEST(BuildingAnalysis, BoxBuilding) {
  SampledScene scene;
  const Polygon truth = rectangle(0, 0, 20, 10);
  scene.addBuilding(7, truth, 0.0, testing::flatRoof(12.0));
  scene.addGround({-15, -15}, {35, 25}, 0.0);
  const BuildingInventory inventory = analyse(scene);
  ASSERT_EQ(inventory.buildings.size(), 1u);
  const Building& b = inventory.buildings[0];
  EXPECT_EQ(b.id, 7u);
  EXPECT_GT(iou(b.footprint, {truth}), 0.97);
  EXPECT_NEAR(b.footprint_area_m2, 200.0, 6.0);
  EXPECT_NEAR(b.ground_z, 0.0, 1e-9);
  EXPECT_NEAR(b.roof_z_min, 12.0, 1e-9);
  EXPECT_NEAR(b.roof_z_max, 12.0, 1e-9);
  EXPECT_NEAR(b.roof_z_70p, 12.0, 1e-9);
  EXPECT_NEAR(b.height, 12.0, 1e-9);
  EXPECT_NEAR(b.height_70p, 12.0, 1e-9);
  EXPECT_NEAR(b.volume_m3, 2400.0, 2400.0 * 0.03);
  EXPECT_NEAR(b.roof_area_m2, b.footprint_area_m2, 1e-6);
  EXPECT_EQ(b.roof_type, "flat");
  ASSERT_EQ(b.roof_planes.size(), 1u);
  EXPECT_NEAR(b.roof_planes[0].slope_deg, 0.0, 0.5);
  EXPECT_GT(b.point_density_per_m2, 2.0);  // 0.6 m spacing: 2.8 points per m²
  // The centroid (10, 5) in WGS 84: about 10 m east and 5 m north of the origin.
  EXPECT_NEAR((b.centroid.lon - 4.37) * 111320.0 * std::cos(52.0 * M_PI / 180.0), 10.0, 0.2);
  EXPECT_NEAR((b.centroid.lat - 52.0) * 111250.0, 5.0, 0.2);
  expectValidMeshes(b);
  ASSERT_TRUE(b.lod22.has_value());
  EXPECT_NEAR(checkMesh(*b.lod22).signed_volume, 2400.0, 2400.0 * 0.03);
}

TEST(BuildingAnalysis, GableRoof) {
  SampledScene scene;
  const Polygon truth = rectangle(0, 0, 20, 10);
  scene.addBuilding(3, truth, 0.0, testing::gableRoof(5.0, 5.0, 8.0, 12.0));
  scene.addGround({-15, -15}, {35, 25}, 0.0);
  const BuildingInventory inventory = analyse(scene);
  ASSERT_EQ(inventory.buildings.size(), 1u);
  const Building& b = inventory.buildings[0];
  EXPECT_GT(iou(b.footprint, {truth}), 0.97);
  EXPECT_EQ(b.roof_type, "slanted");
  ASSERT_EQ(b.roof_planes.size(), 2u);
  for (const RoofPlane& plane : b.roof_planes) EXPECT_NEAR(plane.slope_deg, std::atan(0.8) * 180 / M_PI, 1.0);
  EXPECT_NEAR(b.roof_z_max, 12.0, 0.1);
  EXPECT_NEAR(b.roof_z_min, 8.0, 0.1);
  const double volume = 20 * 10 * 8 + 20 * 10 * 4 / 2.0;  // 2000 m³
  EXPECT_NEAR(b.volume_m3, volume, volume * 0.03);
  EXPECT_NEAR(b.roof_area_m2, 2 * 20 * std::hypot(5.0, 4.0), 256.0 * 0.03);
  expectValidMeshes(b);
  ASSERT_TRUE(b.lod22.has_value());
  const MeshCheck check = checkMesh(*b.lod22);
  EXPECT_EQ(check.euler_characteristic, 2);
  EXPECT_NEAR(check.signed_volume, volume, volume * 0.03);
}

TEST(BuildingAnalysis, LShapeCourtyardAndTwoParts) {
  SampledScene scene;
  Polygon l_shape;
  l_shape.outer.points = {{0, 0}, {24, 0}, {24, 10}, {10, 10}, {10, 22}, {0, 22}};
  Polygon courtyard = rectangle(40, 0, 70, 30);
  courtyard.holes.push_back(rectangle(50, 10, 60, 20).outer);
  scene.addBuilding(1, l_shape, 0.0, testing::flatRoof(9.0));
  scene.addBuilding(2, courtyard, 0.0, testing::flatRoof(15.0));
  scene.addBuilding(5, rectangle(0, 40, 12, 50), 0.0, testing::flatRoof(6.0));
  scene.addBuilding(5, rectangle(18, 40, 30, 50), 0.0, testing::flatRoof(6.0));
  scene.addGround({-10, -10}, {80, 60}, 0.0);
  const BuildingInventory inventory = analyse(scene);
  ASSERT_EQ(inventory.buildings.size(), 3u);
  const Building& l = inventory.buildings[0];
  const Building& yard = inventory.buildings[1];
  const Building& pair = inventory.buildings[2];
  EXPECT_EQ(l.id, 1u);
  EXPECT_GT(iou(l.footprint, {l_shape}), 0.96);
  EXPECT_NEAR(l.volume_m3, area(l_shape) * 9.0, area(l_shape) * 9.0 * 0.04);
  EXPECT_EQ(yard.id, 2u);
  ASSERT_EQ(yard.footprint.size(), 1u);
  ASSERT_EQ(yard.footprint[0].holes.size(), 1u);
  EXPECT_GT(iou(yard.footprint, {courtyard}), 0.96);
  // Ground points in the courtyard lie outside the footprint: they count for the ground height.
  EXPECT_NEAR(yard.ground_z, 0.0, 1e-9);
  EXPECT_EQ(checkMesh(yard.lod12).euler_characteristic, 0);
  EXPECT_EQ(pair.id, 5u);
  EXPECT_EQ(pair.footprint.size(), 2u);
  EXPECT_EQ(checkMesh(pair.lod12).components, 2u);
  for (const Building& b : inventory.buildings) {
    EXPECT_EQ(b.roof_type, "flat");
    expectValidMeshes(b);
  }
}

TEST(BuildingAnalysis, SteppedRoofIsMultiple) {
  SampledScene scene;
  const Polygon truth = rectangle(0, 0, 30, 14);
  scene.addBuilding(1, truth, 0.0, [](const Eigen::Vector2d& p) { return p.x() < 15 ? 10.0 : 16.0; });
  scene.addGround({-10, -10}, {40, 24}, 0.0);
  const BuildingInventory inventory = analyse(scene);
  ASSERT_EQ(inventory.buildings.size(), 1u);
  const Building& b = inventory.buildings[0];
  EXPECT_EQ(b.roof_type, "multiple");
  EXPECT_NEAR(b.roof_z_max, 16.0, 1e-9);
  const double volume = 15 * 14 * 10 + 15 * 14 * 16;
  EXPECT_NEAR(b.volume_m3, volume, volume * 0.03);
  expectValidMeshes(b);
  ASSERT_TRUE(b.lod22.has_value());
  EXPECT_NEAR(checkMesh(*b.lod22).signed_volume, volume, volume * 0.03);
}

TEST(BuildingAnalysis, MvsNoiseAndOutliers) {
  SamplingOptions noisy;
  noisy.spacing = 0.8;
  noisy.noise_m = 0.1;
  noisy.normal_noise = 0.08;
  noisy.outlier_fraction = 0.01;
  noisy.seed = 11;
  SampledScene scene(noisy);
  const Polygon truth = rectangle(0, 0, 20, 10);
  scene.addBuilding(1, truth, 2.0, testing::flatRoof(14.0));
  scene.addGround({-15, -15}, {35, 25}, 2.0);
  const BuildingInventory inventory = analyse(scene);
  ASSERT_EQ(inventory.buildings.size(), 1u);
  const Building& b = inventory.buildings[0];
  EXPECT_GT(iou(b.footprint, {truth}), 0.95);
  // 5th percentile of N(2, 0.1²): 2 − 1.645 σ.
  EXPECT_NEAR(b.ground_z, 2.0 - 0.1645, 0.05);
  EXPECT_NEAR(b.roof_z_max, 14.0, 0.4);
  EXPECT_NEAR(b.roof_z_70p, 14.05, 0.05);
  EXPECT_NEAR(b.height, 12.0, 0.5);
  EXPECT_EQ(b.roof_type, "flat");
  // Noise widens the footprint by about 1.3 sigma per side and lowers the ground by 1.6 sigma.
  EXPECT_NEAR(b.volume_m3, 2400.0, 2400.0 * 0.06);
  expectValidMeshes(b);
  EXPECT_TRUE(b.lod22.has_value());
}

TEST(BuildingAnalysis, SmallFragmentsAndUnlabelledPointsAreIgnored) {
  SampledScene scene;
  scene.addBuilding(1, rectangle(0, 0, 2, 2), 0.0, testing::flatRoof(3.0));  // 4 m²: a fragment
  scene.addGround({-10, -10}, {10, 10}, 0.0);
  EXPECT_TRUE(analyse(scene).buildings.empty());
}

TEST(BuildingAnalysis, PointsWithoutNormalsGetEstimatedOnes) {
  SampledScene scene;
  scene.addBuilding(1, rectangle(0, 0, 20, 10), 0.0, testing::gableRoof(5.0, 5.0, 8.0, 12.0));
  scene.addGround({-15, -15}, {35, 25}, 0.0);
  PointChunk points = scene.points();
  points.normals.clear();
  Progress::setQuiet(true);
  const BuildingInventory inventory = analyseBuildings(points, ClassTable::defaults(), georeference());
  ASSERT_EQ(inventory.buildings.size(), 1u);
  EXPECT_EQ(inventory.buildings[0].roof_type, "slanted");
  EXPECT_NEAR(inventory.buildings[0].height, 12.0, 0.1);
}

TEST(BuildingAnalysis, LabelsAreRequired) {
  PointChunk points;
  points.positions.emplace_back(0, 0, 0);
  EXPECT_THROW(analyseBuildings(points, ClassTable::defaults(), georeference()), Error);
  points.classes.push_back(1);
  EXPECT_THROW(analyseBuildings(points, ClassTable::defaults(), georeference()), Error);
  points.building_ids.push_back(1);
  EXPECT_TRUE(analyseBuildings(points, ClassTable::defaults(), georeference()).buildings.empty());
}

}  // namespace
}  // namespace aerial_lift
