#include "aerial_lift/analytics/inventory_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "aerial_lift/analytics/building_analysis.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "sampled_buildings.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

void expectSameMesh(const BuildingMesh& a, const BuildingMesh& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.surfaces, b.surfaces);
}

void expectSame(const Building& a, const Building& b) {
  EXPECT_EQ(a.id, b.id);
  ASSERT_EQ(a.footprint.size(), b.footprint.size());
  for (std::size_t p = 0; p < a.footprint.size(); ++p) {
    EXPECT_EQ(a.footprint[p].outer.points, b.footprint[p].outer.points);
    ASSERT_EQ(a.footprint[p].holes.size(), b.footprint[p].holes.size());
    for (std::size_t h = 0; h < a.footprint[p].holes.size(); ++h)
      EXPECT_EQ(a.footprint[p].holes[h].points, b.footprint[p].holes[h].points);
  }
  EXPECT_EQ(a.ground_z, b.ground_z);
  EXPECT_EQ(a.roof_z_min, b.roof_z_min);
  EXPECT_EQ(a.roof_z_50p, b.roof_z_50p);
  EXPECT_EQ(a.roof_z_70p, b.roof_z_70p);
  EXPECT_EQ(a.roof_z_max, b.roof_z_max);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.height_70p, b.height_70p);
  EXPECT_EQ(a.footprint_area_m2, b.footprint_area_m2);
  EXPECT_EQ(a.roof_area_m2, b.roof_area_m2);
  EXPECT_EQ(a.volume_m3, b.volume_m3);
  EXPECT_EQ(a.n_points, b.n_points);
  EXPECT_EQ(a.point_density_per_m2, b.point_density_per_m2);
  EXPECT_EQ(a.centroid.lat, b.centroid.lat);
  EXPECT_EQ(a.centroid.lon, b.centroid.lon);
  EXPECT_EQ(a.centroid.height, b.centroid.height);
  EXPECT_EQ(a.roof_type, b.roof_type);
  ASSERT_EQ(a.roof_planes.size(), b.roof_planes.size());
  for (std::size_t k = 0; k < a.roof_planes.size(); ++k) {
    EXPECT_EQ(a.roof_planes[k].plane, b.roof_planes[k].plane);
    EXPECT_EQ(a.roof_planes[k].slope_deg, b.roof_planes[k].slope_deg);
    EXPECT_EQ(a.roof_planes[k].area_m2, b.roof_planes[k].area_m2);
    EXPECT_EQ(a.roof_planes[k].points, b.roof_planes[k].points);
  }
  ASSERT_EQ(a.roof_parts.size(), b.roof_parts.size());
  for (std::size_t k = 0; k < a.roof_parts.size(); ++k) {
    EXPECT_EQ(a.roof_parts[k].centroid, b.roof_parts[k].centroid);
    EXPECT_EQ(a.roof_parts[k].area_m2, b.roof_parts[k].area_m2);
    EXPECT_EQ(a.roof_parts[k].roof_z_50p, b.roof_parts[k].roof_z_50p);
  }
  expectSameMesh(a.lod12, b.lod12);
  ASSERT_EQ(a.lod22.has_value(), b.lod22.has_value());
  if (a.lod22) expectSameMesh(*a.lod22, *b.lod22);
  const BuildingQuality &qa = a.quality, &qb = b.quality;
  const auto same_figure = [](double x, double y) { return std::isnan(x) ? std::isnan(y) : x == y; };
  EXPECT_TRUE(same_figure(qa.rmse_lod12_m, qb.rmse_lod12_m));
  EXPECT_TRUE(same_figure(qa.rmse_lod22_m, qb.rmse_lod22_m));
  EXPECT_TRUE(same_figure(qa.roof_nodata_fraction, qb.roof_nodata_fraction));
  EXPECT_TRUE(same_figure(qa.mean_confidence, qb.mean_confidence));
  EXPECT_EQ(qa.lod12_validity, qb.lod12_validity);
  EXPECT_EQ(qa.lod22_validity, qb.lod22_validity);
  EXPECT_EQ(qa.photos, qb.photos);
  EXPECT_EQ(qa.walls_seen_fraction, qb.walls_seen_fraction);
  EXPECT_EQ(qa.in_survey_area, qb.in_survey_area);
  EXPECT_EQ(qa.in_survey_area_by_a_roof_part, qb.in_survey_area_by_a_roof_part);
  EXPECT_EQ(qa.grade, qb.grade);
  EXPECT_EQ(qa.notes, qb.notes);
}

BuildingInventory sampleInventory() {
  testing::SampledScene scene;
  Polygon yard = testing::rectangle(40, 0, 70, 30);
  yard.holes.push_back(testing::rectangle(50, 10, 60, 20).outer);
  scene.addBuilding(4, testing::rectangle(0, 0, 20, 10), 0.0, testing::gableRoof(5.0, 5.0, 8.0, 12.0));
  scene.addBuilding(9, yard, 0.0, testing::flatRoof(15.0));
  scene.addGround({-10, -10}, {80, 40}, 0.0);
  Progress::setQuiet(true);
  return analyseBuildings(scene.points(), ClassTable::defaults(), Georeference::atOrigin(22.5431, 113.9366, 0.0));
}

TEST(InventoryIo, JsonRoundTripIsExact) {
  BuildingInventory inventory = sampleInventory();
  ASSERT_EQ(inventory.buildings.size(), 2u);
  // Survey figures on one building, none on the other; a survey area that keeps both.
  inventory.buildings[0].quality.photos = 12;
  inventory.buildings[0].quality.walls_seen_fraction = 0.625;
  inventory.buildings[0].quality.in_survey_area = false;
  inventory.buildings[1].quality.in_survey_area = inventory.buildings[1].quality.in_survey_area_by_a_roof_part = true;
  ASSERT_FALSE(inventory.buildings[1].roof_parts.empty());
  inventory.survey = {{testing::rectangle(-100, -100, 100, 100)}, "photos", "all", 7};
  ASSERT_TRUE(inventory.buildings[0].lod22.has_value());
  const nlohmann::json json = inventoryToJson(inventory);
  EXPECT_EQ(json["type"], "aerial_lift building inventory");
  EXPECT_EQ(json["buildings"][1]["footprint"][0].size(), 2u);  // outer ring and the courtyard
  // Through text, as in the file.
  const BuildingInventory back = inventoryFromJson(nlohmann::json::parse(json.dump()), "test");
  ASSERT_EQ(back.buildings.size(), inventory.buildings.size());
  for (std::size_t i = 0; i < back.buildings.size(); ++i) expectSame(inventory.buildings[i], back.buildings[i]);
  ASSERT_EQ(back.survey.area.size(), 1u);
  EXPECT_EQ(back.survey.area[0].outer.points, inventory.survey.area[0].outer.points);
  EXPECT_EQ(back.survey.source, "photos");
  EXPECT_EQ(back.survey.within, "all");
  EXPECT_EQ(back.survey.left_out, 7u);
}

TEST(InventoryIo, FileRoundTrip) {
  const testing::TempDir dir;
  const BuildingInventory inventory = sampleInventory();
  writeInventory(dir / "buildings.json", inventory);
  const BuildingInventory back = readInventory(dir / "buildings.json");
  ASSERT_EQ(back.buildings.size(), inventory.buildings.size());
  for (std::size_t i = 0; i < back.buildings.size(); ++i) expectSame(inventory.buildings[i], back.buildings[i]);
  // Nothing but the file itself is left in the folder (the temporary was renamed).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1);
}

std::string errorOf(const nlohmann::json& json) {
  try {
    inventoryFromJson(json, "inventory.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(InventoryIo, BadInputNamesTheProblem) {
  const nlohmann::json good = inventoryToJson(sampleInventory());
  EXPECT_EQ(errorOf(good), "");

  nlohmann::json bad = good;
  bad["type"] = "something else";
  EXPECT_NE(errorOf(bad).find("inventory.type"), std::string::npos);
  bad = good;
  bad["version"] = 7;
  EXPECT_NE(errorOf(bad).find("version 4"), std::string::npos);
  bad = good;
  bad["buildings"][0]["quality"]["in_survey_area"] = "maybe";
  EXPECT_EQ(errorOf(bad), "inventory.json: building 0.quality.in_survey_area: is neither true, false nor null");
  bad = good;
  bad["buildings"][0]["roof_parts"][0]["centroid"] = {1.0};
  EXPECT_NE(errorOf(bad).find("building 0.roof_parts[0].centroid"), std::string::npos);
  bad = good;
  bad["buildings"][1].erase("ground_z");
  EXPECT_EQ(errorOf(bad), "inventory.json: building 1: has no \"ground_z\"");
  bad = good;
  bad["buildings"][0]["volume_m3"] = "large";
  EXPECT_EQ(errorOf(bad), "inventory.json: building 0.volume_m3: is not a number");
  bad = good;
  bad["buildings"][0]["lod12"]["triangles"][2][1] = 100000;
  EXPECT_NE(errorOf(bad).find("building 0.lod12.triangles[2][1]: is 100000, more than"), std::string::npos);
  bad = good;
  bad["buildings"][0]["lod12"]["surfaces"].erase(0);
  EXPECT_NE(errorOf(bad).find("types for"), std::string::npos);
  bad = good;
  bad["buildings"][0]["lod12"]["surfaces"][0] = "door";
  EXPECT_NE(errorOf(bad).find("not ground, wall or roof"), std::string::npos);
  bad = good;
  bad["buildings"][0]["footprint"][0][0] = nlohmann::json::array({{0, 0}, {1, 0}});
  EXPECT_NE(errorOf(bad).find("fewer than 3 points"), std::string::npos);
  bad = good;
  bad["buildings"][0]["n_points"] = -4;
  EXPECT_NE(errorOf(bad).find("n_points: is not a non-negative integer"), std::string::npos);
  EXPECT_NE(errorOf(nlohmann::json::array()).find("is not an object"), std::string::npos);
}

TEST(InventoryIo, UnreadableFiles) {
  const testing::TempDir dir;
  EXPECT_THROW(readInventory(dir / "missing.json"), Error);
  std::ofstream(dir / "broken.json") << "{\"type\": ";
  try {
    readInventory(dir / "broken.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace aerial_lift
