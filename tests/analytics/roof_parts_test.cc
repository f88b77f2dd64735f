// Roof parts: the regions of a roof at clearly different heights — two touching houses of
// different heights in one id have two, a gable roof (its slopes continuous) one, a region
// smaller than a part (a chimney) none, and a roof smaller than a part (a row-house plot) one.
#include "aerial_lift/analytics/roof_parts.h"

#include <gtest/gtest.h>

#include "aerial_lift/analytics/building_analysis.h"
#include "aerial_lift/core/progress.h"
#include "sampled_buildings.h"

namespace aerial_lift {
namespace {

TEST(RoofParts, TouchingHousesOfDifferentHeightsAreTwoPartsAGableRoofOne) {
  testing::SampledScene scene;
  // Id 1: a row of two houses, 9 m and 15 m tall, sharing the wall at x = 20.
  scene.addBuilding(1, testing::rectangle(0, 0, 20, 12), 0.0, testing::flatRoof(9.0));
  scene.addBuilding(1, testing::rectangle(20, 0, 32, 12), 0.0, testing::flatRoof(15.0));
  // Id 2: a gable roof rising 4 m over 6 m on either side of its ridge.
  scene.addBuilding(2, testing::rectangle(50, 0, 70, 12), 0.0, testing::gableRoof(6.0, 6.0, 8.0, 12.0));
  // Id 3: a flat roof with a 1.5 m x 1.5 m chimney 3 m above it.
  scene.addBuilding(3, testing::rectangle(0, 30, 20, 42), 0.0, [](const Eigen::Vector2d& p) {
    return p.x() > 9.0 && p.x() < 10.5 && p.y() > 35.0 && p.y() < 36.5 ? 13.0 : 10.0;
  });
  // Id 4: a 4 m x 4 m shed, its whole roof below the smallest area of a part.
  scene.addBuilding(4, testing::rectangle(50, 30, 54, 34), 0.0, testing::flatRoof(4.0));
  scene.addGround({-10, -10}, {80, 50}, 0.0);
  Progress::setQuiet(true);
  const BuildingInventory inventory =
      analyseBuildings(scene.points(), ClassTable::defaults(), Georeference::atOrigin(22.5431, 113.9366, 0.0));
  ASSERT_EQ(inventory.buildings.size(), 4u);

  const std::vector<RoofPart>& row = inventory.buildings[0].roof_parts;
  ASSERT_EQ(row.size(), 2u);
  EXPECT_NEAR(row[0].area_m2, 240.0, 15.0);  // the larger part first: the lower house
  EXPECT_NEAR(row[0].roof_z_50p, 9.0, 0.2);
  EXPECT_NEAR(row[0].centroid.x(), 10.0, 0.5);
  EXPECT_NEAR(row[1].area_m2, 144.0, 15.0);
  EXPECT_NEAR(row[1].roof_z_50p, 15.0, 0.2);
  EXPECT_NEAR(row[1].centroid.x(), 26.0, 0.5);
  EXPECT_NEAR(row[1].centroid.y(), 6.0, 0.5);

  ASSERT_EQ(inventory.buildings[1].roof_parts.size(), 1u);
  EXPECT_NEAR(inventory.buildings[1].roof_parts[0].area_m2, 240.0, 15.0);
  ASSERT_EQ(inventory.buildings[2].roof_parts.size(), 1u);
  ASSERT_EQ(inventory.buildings[3].roof_parts.size(), 1u);
  EXPECT_NEAR(inventory.buildings[3].roof_parts[0].area_m2, 16.0, 4.0);
  EXPECT_NEAR(inventory.buildings[3].roof_parts[0].roof_z_50p, 4.0, 0.2);

  // A step below the threshold joins the two houses into one part.
  BuildingAnalysisOptions lenient;
  lenient.roof_parts.max_step_m = 7.0;
  const BuildingInventory one = analyseBuildings(scene.points(), ClassTable::defaults(),
                                                 Georeference::atOrigin(22.5431, 113.9366, 0.0), lenient);
  EXPECT_EQ(one.buildings[0].roof_parts.size(), 1u);
}

}  // namespace
}  // namespace aerial_lift
