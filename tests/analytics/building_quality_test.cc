// The quality figures of a building and its grade: fit errors of each LoD against the roof points,
// a flipped face caught by the mesh validity, a hole in the roof points caught by the no-data
// fraction, and the grade's thresholds.
#include "aerial_lift/analytics/building_quality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aerial_lift/analytics/building_analysis.h"
#include "aerial_lift/core/progress.h"
#include "sampled_buildings.h"

namespace aerial_lift {
namespace {

const Georeference kGeoreference = Georeference::atOrigin(22.5431, 113.9366, 0.0);

Building analysedBuilding(const testing::SampledScene& scene, const GivenFootprints& given = {}) {
  Progress::setQuiet(true);
  const BuildingInventory inventory =
      analyseBuildings(scene.points(), ClassTable::defaults(), kGeoreference, {}, given);
  EXPECT_EQ(inventory.buildings.size(), 1u);
  return inventory.buildings.empty() ? Building{} : inventory.buildings.front();
}

testing::SampledScene gableHouse() {
  testing::SampledScene scene;
  scene.addBuilding(1, testing::rectangle(0, 0, 24, 12), 0.0, testing::gableRoof(6.0, 6.0, 6.0, 10.0));
  scene.addGround({-15, -15}, {40, 30}, 0.0);
  return scene;
}

TEST(BuildingQuality, TheGableRoofFitsItsLod22AndNotItsFlatLod12) {
  const Building house = analysedBuilding(gableHouse());
  ASSERT_TRUE(house.lod22.has_value());
  const BuildingQuality& q = house.quality;
  EXPECT_EQ(q.lod12_validity, "valid");
  EXPECT_EQ(q.lod22_validity, "valid");
  // Roof points lie between 6 and 10 m, the LoD1.2 top at their 70th percentile: metres off; the
  // LoD2.2 planes pass through them.
  EXPECT_GT(q.rmse_lod12_m, 0.6);
  EXPECT_LT(q.rmse_lod22_m, 0.15);
  EXPECT_LT(q.roof_nodata_fraction, 0.05);
  // The sampled points carry no confidences: no figure.
  EXPECT_TRUE(std::isnan(q.mean_confidence));
  EXPECT_EQ(q.grade, "complete") << q.notes;
  EXPECT_EQ(q.notes, "");
}

TEST(BuildingQuality, AFlippedFaceMakesTheMeshInvalidAndTheBuildingPartial) {
  Building house = analysedBuilding(gableHouse());
  ASSERT_TRUE(house.lod22.has_value());
  std::swap(house.lod22->triangles[0][1], house.lod22->triangles[0][2]);
  house.quality.lod22_validity = meshValidity(*house.lod22);
  EXPECT_NE(house.quality.lod22_validity, "valid");
  gradeQuality(house);
  EXPECT_EQ(house.quality.grade, "partial");
  EXPECT_EQ(house.quality.notes.rfind("LoD2.2 invalid: ", 0), 0u) << house.quality.notes;
}

TEST(BuildingQuality, AHoleInTheRoofPointsIsTheNodataFraction) {
  // A flat roof under its official outline, its points missing over the western 40 % of the roof.
  const Polygon outline = testing::rectangle(0, 0, 30, 20);
  testing::SampledScene full;
  full.addBuilding(1, outline, 0.0, testing::flatRoof(9.0));
  full.addGround({-15, -15}, {45, 35}, 0.0);
  PointChunk holed;
  const PointChunk& all = full.points();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Eigen::Vector3d& p = all.positions[i];
    if (all.building_ids[i] == 1 && p.z() > 8.5 && p.x() < 12.0) continue;
    holed.positions.push_back(p);
    holed.normals.push_back(all.normals[i]);
    holed.classes.push_back(all.classes[i]);
    holed.building_ids.push_back(all.building_ids[i]);
  }
  Progress::setQuiet(true);
  const GivenFootprints given = {{1, {{outline}, "bag-1"}}};
  const BuildingInventory inventory = analyseBuildings(holed, ClassTable::defaults(), kGeoreference, {}, given);
  ASSERT_EQ(inventory.buildings.size(), 1u);
  const BuildingQuality& q = inventory.buildings[0].quality;
  EXPECT_NEAR(q.roof_nodata_fraction, 0.4, 0.06);
  EXPECT_EQ(q.grade, "partial");
  EXPECT_NE(q.notes.find("of the roof without points"), std::string::npos) << q.notes;

  // The same roof whole has (almost) no cell without points.
  const BuildingInventory whole = analyseBuildings(full.points(), ClassTable::defaults(), kGeoreference, {}, given);
  ASSERT_EQ(whole.buildings.size(), 1u);
  EXPECT_LT(whole.buildings[0].quality.roof_nodata_fraction, 0.03);
}

TEST(BuildingQuality, TheGradeFollowsTheThresholds) {
  Building b;
  b.quality.lod12_validity = b.quality.lod22_validity = "valid";
  b.quality.roof_nodata_fraction = 0.05;
  b.quality.mean_confidence = 0.9;
  gradeQuality(b);
  EXPECT_EQ(b.quality.grade, "complete");

  b.quality.walls_seen_fraction = 0.1;
  gradeQuality(b);
  EXPECT_EQ(b.quality.grade, "partial");
  EXPECT_EQ(b.quality.notes, "10 % of the walls seen");

  b.quality.photos = 1;
  b.quality.mean_confidence = 0.4;
  gradeQuality(b);
  EXPECT_EQ(b.quality.grade, "unreliable");
  EXPECT_EQ(b.quality.notes, "mean label confidence 40 %; roof seen by 1 photo; 10 % of the walls seen");

  // Outside the survey area: partial, unless seen by as many photos as the surveyed buildings.
  b.quality = {};
  b.quality.lod12_validity = b.quality.lod22_validity = "valid";
  b.quality.in_survey_area = false;
  b.quality.photos = 9;
  gradeQuality(b);
  EXPECT_EQ(b.quality.grade, "partial");
  EXPECT_EQ(b.quality.notes, "outside the survey area");
  QualityThresholds surveyed;
  surveyed.min_photos_outside = 9;
  gradeQuality(b, surveyed);
  EXPECT_EQ(b.quality.grade, "complete");
  surveyed.min_photos_outside = 10;
  gradeQuality(b, surveyed);
  EXPECT_EQ(b.quality.grade, "partial");
}

}  // namespace
}  // namespace aerial_lift
