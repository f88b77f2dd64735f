// The city description: footprint geometry, derived statistics, the generator's guarantees and
// the gt/city.json round trip.

#include <gtest/gtest.h>

#include <cmath>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/synth/city_generator.h"
#include "aerial_lift/synth/city_json.h"
#include "aerial_lift/synth/city_mesh.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

double ringArea(const std::vector<Eigen::Vector2d>& ring) {
  double area = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto& a = ring[k];
    const auto& b = ring[(k + 1) % ring.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area / 2;
}

// A 30 m × 30 m courtyard building with a 10 m × 10 m hole, turned by 30°.
CityBuilding courtyard() {
  CityBuilding b;
  b.id = 1;
  b.origin = {100, 50};
  b.angle = M_PI / 6;
  b.xs = {-15, -5, 5, 15};
  b.ys = {-15, -5, 5, 15};
  b.inside = {1, 1, 1, 1, 0, 1, 1, 1, 1};
  b.ground_z = 2;
  b.base_z = 1;
  b.roof_z.assign(9, 12);
  return b;
}

TEST(CityBuilding, CourtyardHasACounterClockwiseOuterRingAndAClockwiseHole) {
  const CityBuilding b = courtyard();
  const auto rings = b.footprintRings();
  ASSERT_EQ(rings.size(), 2u);
  EXPECT_EQ(rings[0].size(), 4u);  // collinear grid corners are dropped
  EXPECT_EQ(rings[1].size(), 4u);
  EXPECT_NEAR(ringArea(rings[0]), 900, 1e-9);
  EXPECT_NEAR(ringArea(rings[1]), -100, 1e-9);
  EXPECT_NEAR(b.footprintArea(), 800, 1e-9);
  EXPECT_NEAR(b.volume(), 800 * 10, 1e-9);
  EXPECT_EQ(b.roofType(), "flat");
  EXPECT_TRUE(b.containsLocal({-10, 0}));
  EXPECT_FALSE(b.containsLocal({0, 0}));  // the courtyard
  EXPECT_NEAR(b.distanceToOutline({-10, 0}), 5, 1e-9);
  // World round trip of the local frame.
  EXPECT_TRUE(b.toLocal(b.toWorld({3, -4})).isApprox(Eigen::Vector2d(3, -4), 1e-12));
}

TEST(CityBuilding, PitchedAndSteppedRoofStatistics) {
  CityBuilding gable;
  gable.xs = {0, 20};
  gable.ys = {0, 10};
  gable.inside = {1};
  gable.roof_z = {6};
  gable.ground_z = 0;
  gable.roof_shape = RoofShape::Gable;
  gable.ridge_along_x = true;
  gable.ridge_z = 11;  // 5 m rise over a 5 m half span: 45°
  EXPECT_EQ(gable.roofType(), "slanted");
  EXPECT_NEAR(gable.roofArea(), 200 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(gable.volume(), 200 * 6 + 10 * 5 * 20 / 2.0, 1e-9);
  EXPECT_NEAR(gable.roofZMax(), 11, 1e-12);
  EXPECT_NEAR(gable.eaveZ(), 6, 1e-12);
  CityBuilding hip = gable;
  hip.roof_shape = RoofShape::Hip;  // ridge 10 m long: a prism of 10 m plus a 10 × 10 pyramid
  EXPECT_NEAR(hip.volume(), 200 * 6 + 10 * 5 * 10 / 2.0 + 100 * 5 / 3.0, 1e-9);

  CityBuilding stepped = courtyard();
  stepped.roof_z[0] = 30;
  stepped.structures.push_back({{-10, -10}, {1, 2}, 30, 32.5});
  EXPECT_EQ(stepped.roofType(), "multiple");
  EXPECT_NEAR(stepped.roofZMax(), 32.5, 1e-12);
  EXPECT_NEAR(stepped.eaveZ(), 12, 1e-12);
  EXPECT_NEAR(stepped.volume(), 800 * 10 + 100 * 18 + 8 * 2.5, 1e-9);
}

TEST(CityGenerator, HonoursThePresetLimitsAndPutsALargeGreyBuildingInTheCentre) {
  for (const std::string name : {"tiny", "small", "large"}) {
    const SynthPreset preset = synthPreset(name);
    const City city = generateCity(preset, 7);
    ASSERT_GT(city.buildings.size(), 10u);
    ASSERT_LE(city.buildings.size(), 65535u);
    EXPECT_FALSE(city.trees.empty());
    EXPECT_FALSE(city.cars.empty());
    double tallest = 0;
    for (std::size_t k = 0; k < city.buildings.size(); ++k) {
      const CityBuilding& b = city.buildings[k];
      EXPECT_EQ(b.id, k + 1);
      EXPECT_GE(b.roofZMax() - b.ground_z, 4.0);
      EXPECT_LT(b.base_z, b.ground_z);
      tallest = std::max(tallest, b.roofZMax() - b.ground_z);
    }
    EXPECT_LE(tallest, preset.altitude - 60 + 1e-9) << name;
    // The building under the survey centre is large, flat and asphalt-grey.
    const CityBuilding* central = nullptr;
    for (const CityBuilding& b : city.buildings)
      if (b.origin.norm() < 10) central = &b;
    ASSERT_NE(central, nullptr) << name;
    EXPECT_TRUE(central->grey_roof);
    EXPECT_EQ(central->roof_shape, RoofShape::Flat);
    EXPECT_GT(central->footprintArea(), 0.035 * preset.nadirFootprint().prod()) << name;
    // The terrain slope stays gentle.
    EXPECT_LE(std::hypot(city.terrain.slope_x, city.terrain.slope_y), 0.01);
  }
}

// The survey for city-scale runs: the paper's UrbanBIS scenes are 677-999 photos over up to
// 550 m x 530 m.
TEST(CityGenerator, TheLargePresetIsASurveyOfUrbanBisScale) {
  const SynthPreset large = synthPreset("large"), medium = synthPreset("medium");
  EXPECT_EQ(large.imageCount(), 990);
  const Eigen::Vector2d extent = 2.0 * large.surveyHalfExtent();
  EXPECT_GT(extent.x(), 550.0);
  EXPECT_GT(extent.y(), 530.0);
  EXPECT_GT(extent.prod(), 3.0 * (2.0 * medium.surveyHalfExtent()).prod());
}

TEST(CityGenerator, IsDeterministicForASeed) {
  const SynthPreset preset = synthPreset("tiny");
  EXPECT_EQ(cityToJson(generateCity(preset, 5)), cityToJson(generateCity(preset, 5)));
  EXPECT_NE(cityToJson(generateCity(preset, 5)), cityToJson(generateCity(preset, 6)));
}

TEST(CityJson, RoundTripsExactlyAndRebuildsTheSameMesh) {
  const City city = generateCity(synthPreset("tiny"), 11);
  testing::TempDir dir;
  writeCityJson(dir / "city.json", city);
  const City back = readCityJson(dir / "city.json");
  EXPECT_EQ(cityToJson(back), cityToJson(city));
  const TriangleMesh a = buildCityMesh(city), b = buildCityMesh(back);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.vertices, b.vertices);
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a.tags[k].building_id, b.tags[k].building_id);
}

TEST(CityJson, RejectsMalformedDescriptionsNamingTheField) {
  const nlohmann::json good = cityToJson(generateCity(synthPreset("tiny"), 2));
  auto expectError = [&](nlohmann::json broken, const std::string& needle) {
    try {
      cityFromJson(broken, "city.json");
      ADD_FAILURE() << "no error for " << needle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("city.json"), std::string::npos) << e.what();
    }
  };
  nlohmann::json j = good;
  j["buildings"][0]["xs"] = {3, 1};
  expectError(j, "buildings[0]");
  j = good;
  j["buildings"][1].erase("roof_z");
  expectError(j, "buildings[1].roof_z");
  j = good;
  j["generator"] = "someone else";
  expectError(j, "generator");
  j = good;
  j["cars"][0]["length"] = "long";
  expectError(j, "cars[0].length");
  j = good;
  j["buildings"][0]["inside"] = {1, 1};
  expectError(j, "inside");
  testing::TempDir empty;
  EXPECT_THROW(readCityJson(empty / "city.json"), Error);
}

}  // namespace
}  // namespace aerial_lift
