// writeTileset and writeGltf: the tileset validates against the official 3D Tiles 1.1 schemas
// (ajv), every .glb passes the Khronos glTF validator, the tileset loads with @loaders.gl/3d-tiles,
// and each building lands at its GeoJSON footprint's latitude/longitude with its attributes (read
// back by independent code: tests/js/check_3dtiles.mjs, check_gltf.mjs); the tree holds every
// building once, its errors shrink towards the leaves and the children's regions lie in their parent's.
#include "aerial_lift/exporters/tiles3d_writer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <set>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/exporters/geojson_writer.h"
#include "aerial_lift/exporters/gltf_writer.h"
#include "aerial_lift/geo/crs.h"
#include "building_test_inventory.h"
#include "js_check.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::TempDir;

// The three buildings of testInventory repeated on a `side` x `side` grid 150 m apart (new ids).
BuildingInventory gridInventory(const Georeference& georeference, int side) {
  const BuildingInventory one = testing::testInventory(georeference);
  BuildingInventory grid;
  std::uint32_t id = 1;
  for (int row = 0; row < side; ++row)
    for (int column = 0; column < side; ++column)
      for (Building building : one.buildings) {
        const Eigen::Vector3d shift(150.0 * column, 150.0 * row, 0.0);
        building.id = id++;
        for (Polygon& polygon : building.footprint) {
          for (Eigen::Vector2d& p : polygon.outer.points) p += shift.head<2>();
          for (Ring& hole : polygon.holes)
            for (Eigen::Vector2d& p : hole.points) p += shift.head<2>();
        }
        for (Eigen::Vector3d& v : building.lod12.vertices) v += shift;
        if (building.lod22)
          for (Eigen::Vector3d& v : building.lod22->vertices) v += shift;
        const Eigen::Vector2d c = centroid(building.footprint);
        building.centroid = georeference.enuToGeodetic(Eigen::Vector3d(c.x(), c.y(), building.ground_z));
        grid.buildings.push_back(building);
      }
  return grid;
}

// The JSON chunk of a .glb.
nlohmann::json glbJson(const std::filesystem::path& path) {
  const std::string bytes = testing::readFile(path);
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, length));
}

std::set<std::string> buildingNodes(const nlohmann::json& gltf) {
  std::set<std::string> names;
  for (const auto& node : gltf["nodes"])
    if (node.contains("mesh")) names.insert(node["name"].get<std::string>());
  return names;
}

struct TreeFacts {
  std::map<std::string, int> lod12_buildings;     // building node -> lod12 contents holding it
  std::map<std::string, int> detailed_buildings;  // building node -> detailed contents holding it
  int inner_tiles = 0;
};

void walk(const nlohmann::json& tile, const std::filesystem::path& folder, TreeFacts& facts) {
  const double error = tile["geometricError"].get<double>();
  const auto& region = tile["boundingVolume"]["region"];
  if (tile.contains("content")) {
    const std::string uri = tile["content"]["uri"];
    for (const std::string& name : buildingNodes(glbJson(folder / uri)))
      ++(uri.find("_lod12") != std::string::npos ? facts.lod12_buildings : facts.detailed_buildings)[name];
  } else {
    ++facts.inner_tiles;
  }
  for (const auto& child : tile.value("children", nlohmann::json::array())) {
    EXPECT_LE(child["geometricError"].get<double>(), error);
    const auto& inner = child["boundingVolume"]["region"];
    for (int k : {0, 1, 4}) EXPECT_GE(inner[k].get<double>(), region[k].get<double>() - 1e-12);
    for (int k : {2, 3, 5}) EXPECT_LE(inner[k].get<double>(), region[k].get<double>() + 1e-12);
    walk(child, folder, facts);
  }
}

TEST(Tiles3dWriter, ATreeOfSchemaValidTilesPlacesEveryBuildingOnceAtItsFootprint) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = gridInventory(georeference, 6);  // 108 buildings: more than a cell holds
  const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run", {}, ""};
  const TempDir dir;
  const TilesetSummary summary = writeTileset(dir / "tiles3d", context);
  EXPECT_EQ(summary.buildings, 108u);
  EXPECT_GE(summary.depth, 3);

  const nlohmann::json tileset = readJsonFile(dir / "tiles3d" / "tileset.json");
  EXPECT_EQ(tileset["asset"]["version"], "1.1");
  EXPECT_EQ(tileset["root"]["transform"].size(), 16u);
  TreeFacts facts;
  walk(tileset["root"], dir / "tiles3d", facts);
  EXPECT_GE(facts.inner_tiles, 1);
  EXPECT_EQ(facts.lod12_buildings.size(), 108u);
  EXPECT_EQ(facts.detailed_buildings.size(), 108u);
  for (const auto& [name, count] : facts.lod12_buildings) EXPECT_EQ(count, 1) << name;
  for (const auto& [name, count] : facts.detailed_buildings) EXPECT_EQ(count, 1) << name;

  writeGeoJson(dir / "b.geojson", context);
  const nlohmann::json check = testing::runJsCheck(
      "check_3dtiles.mjs", {(testing::sharedDir() / "schemas" / "3dtiles").string(), (dir / "tiles3d").string(),
                            (dir / "b.geojson").string()});
  EXPECT_TRUE(check["schema_errors"].empty()) << check["schema_errors"].dump();
  EXPECT_EQ(check["gltf"].size(), summary.tiles);
  for (const auto& gltf : check["gltf"]) {
    EXPECT_EQ(gltf["errors"], 0) << gltf.dump();
    EXPECT_EQ(gltf["warnings"], 0) << gltf.dump();
  }
  EXPECT_EQ(check["loaded"]["tileset_type"], "TILES3D");
  EXPECT_EQ(check["loaded"]["contents"].get<std::size_t>(), summary.tiles);
  EXPECT_EQ(check["loaded"]["property_rows"], 216);
  ASSERT_EQ(check["placement"].size(), 108u);
  for (const auto& building : check["placement"]) {
    EXPECT_GT(building["vertices"].get<int>(), 0) << building.dump();
    EXPECT_LT(building["worst_footprint_vertex_m"].get<double>(), 0.01) << building.dump();
    EXPECT_TRUE(building["centroid_in_root_region"].get<bool>()) << building.dump();
    EXPECT_NEAR(building["metadata_height"].get<double>(), building["geojson_height"].get<double>(), 1e-9);
    EXPECT_EQ(building["metadata_roof_type"], building["geojson_roof_type"]);
  }
}

TEST(Tiles3dWriter, AnInventoryWithoutBuildingsIsAnErrorAndWritesNothing) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory empty;
  const BuildingExportContext context{empty, georeference, utmCrs(49, true), "run", {}, ""};
  const TempDir dir;
  EXPECT_THROW(writeTileset(dir / "tiles3d", context), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "tiles3d"));
}

TEST(GltfWriter, AllOrOneBuildingInTheCrsPassTheValidator) {
  const Georeference georeference = testing::sydneyGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, utmCrs(56, false), "run", {}, ""};
  const TempDir dir;
  writeGltf(dir / "all.glb", context);
  const nlohmann::json all = testing::runJsCheck("check_gltf.mjs", {(dir / "all.glb").string()});
  EXPECT_EQ(all["errors"], 0) << all.dump();
  EXPECT_EQ(all["warnings"], 0) << all.dump();
  EXPECT_EQ(all["nodes"], nlohmann::json({"building_1", "building_2", "building_3"}));
  EXPECT_EQ(all["metadata_rows"], 3);
  EXPECT_EQ(all["scene_extras"]["crs"], "EPSG:32756");
  // The origin is the data's minimum rounded down to the metre: UTM south coordinates of Sydney.
  EXPECT_GT(all["scene_extras"]["origin"][0].get<double>(), 3e5);
  EXPECT_GT(all["scene_extras"]["origin"][1].get<double>(), 6e6);

  writeGltf(dir / "one.glb", context, 3);
  const nlohmann::json one = testing::runJsCheck("check_gltf.mjs", {(dir / "one.glb").string()});
  EXPECT_EQ(one["errors"], 0) << one.dump();
  EXPECT_EQ(one["nodes"], nlohmann::json({"building_3"}));

  try {
    writeGltf(dir / "none.glb", context, 99);
    ADD_FAILURE() << "no error for an unknown building";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none.glb"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no building 99"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "none.glb"));
}

}  // namespace
}  // namespace aerial_lift
