// writeCityJson: the file validates against the official CityJSON 2.0 schema (npm ajv), and its
// content is right: transform, CRS URL, objects, attributes, closed oriented solids with
// semantics, vertices converted to UTM as PROJ's cs2cs converts them (both hemispheres).
#include "aerial_lift/exporters/cityjson_writer.h"

#include <gtest/gtest.h>

#include <map>

#include "aerial_lift/core/json_file.h"
#include "aerial_lift/geo/crs.h"
#include "building_test_inventory.h"
#include "test_support.h"
#include "validator_tools.h"

namespace aerial_lift {
namespace {

using testing::TempDir;

struct Written {
  nlohmann::json document;
  std::vector<Eigen::Vector3d> vertices;  // decoded with the transform
};

Written writeAndValidate(const BuildingExportContext& context, const std::filesystem::path& path) {
  writeCityJson(path, context);
  const testing::CommandResult check = testing::validateCityJson(path);
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE(check.out.find("\"valid\":true"), std::string::npos) << check.out;
  Written written{readJsonFile(path), {}};
  const auto& transform = written.document["transform"];
  for (const auto& v : written.document["vertices"]) {
    Eigen::Vector3d point;
    for (int k = 0; k < 3; ++k)
      point[k] = v[k].get<double>() * transform["scale"][k].get<double>() + transform["translate"][k].get<double>();
    written.vertices.push_back(point);
  }
  return written;
}

double distanceToNearest(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& target) {
  double best = 1e300;
  for (const auto& p : points) best = std::min(best, (p - target).norm());
  return best;
}

// Every undirected edge of the shell is used twice, once in each direction: closed and
// consistently oriented.
void expectClosedOrientedShell(const nlohmann::json& shell) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& surface : shell) {
    const auto& ring = surface[0];
    for (std::size_t i = 0; i < ring.size(); ++i)
      ++directed[{ring[i].get<int>(), ring[(i + 1) % ring.size()].get<int>()}];
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " repeated";
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u)
        << "edge " << edge.first << "-" << edge.second << " has no opposite";
  }
}

TEST(CityJsonWriter, ValidCityJson2WithSolidsSemanticsAndAttributes) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run-7", {}, "aerial_lift test"};
  TempDir dir;
  const Written written = writeAndValidate(context, dir / "buildings.city.json");
  const nlohmann::json& doc = written.document;

  EXPECT_EQ(doc["type"], "CityJSON");
  EXPECT_EQ(doc["version"], "2.0");
  EXPECT_EQ(doc["transform"]["scale"], nlohmann::json({0.001, 0.001, 0.001}));
  EXPECT_EQ(doc["metadata"]["referenceSystem"], "https://www.opengis.net/def/crs/EPSG/0/32649");
  EXPECT_EQ(doc["metadata"]["identifier"], "run-7");
  for (const auto& v : doc["vertices"])
    for (const auto& c : v) EXPECT_TRUE(c.is_number_integer());

  // translate: the minimum rounded down to the metre.
  const auto& extent = doc["metadata"]["geographicalExtent"];
  for (int k = 0; k < 3; ++k) {
    const double translate = doc["transform"]["translate"][k].get<double>();
    EXPECT_EQ(translate, std::floor(extent[k].get<double>()));
  }

  ASSERT_EQ(doc["CityObjects"].size(), 3u);
  const std::map<std::string, int> expected_geometries = {{"building_1", 1}, {"building_2", 1}, {"building_3", 2}};
  for (const auto& [id, count] : expected_geometries) {
    SCOPED_TRACE(id);
    const auto& object = doc["CityObjects"][id];
    EXPECT_EQ(object["type"], "Building");
    ASSERT_EQ(object["geometry"].size(), static_cast<std::size_t>(count));
    EXPECT_EQ(object["geometry"][0]["lod"], "1.2");
    if (count == 2) {
      EXPECT_EQ(object["geometry"][1]["lod"], "2.2");
    }
    for (const auto& geometry : object["geometry"]) {
      EXPECT_EQ(geometry["type"], "Solid");
      ASSERT_EQ(geometry["boundaries"].size(), 1u);
      const auto& shell = geometry["boundaries"][0];
      expectClosedOrientedShell(shell);
      const auto& values = geometry["semantics"]["values"];
      ASSERT_EQ(values.size(), 1u);
      EXPECT_EQ(values[0].size(), shell.size());
      std::map<std::string, int> types;
      for (const auto& value : values[0]) ++types[geometry["semantics"]["surfaces"][value.get<int>()]["type"]];
      EXPECT_EQ(types.size(), 3u);
      EXPECT_GE(types["GroundSurface"], 2);
      EXPECT_GE(types["RoofSurface"], 2);
      EXPECT_GE(types["WallSurface"], 8);
    }
  }
  // The box's LoD 1.2: 2 ground, 2 roof, 4 walls of 2 triangles.
  EXPECT_EQ(doc["CityObjects"]["building_1"]["geometry"][0]["boundaries"][0].size(), 12u);
  // The gable house's LoD 2.2 has 16 triangles, 4 of them roof.
  EXPECT_EQ(doc["CityObjects"]["building_3"]["geometry"][1]["boundaries"][0].size(), 16u);

  const auto& box = doc["CityObjects"]["building_1"]["attributes"];
  for (const char* name : {"building_id", "ground_z", "roof_z_min", "roof_z_50p", "roof_z_70p", "roof_z_max",
                           "height", "height_70p", "footprint_area_m2", "roof_area_m2", "volume_m3",
                           "n_points", "point_density_per_m2", "centroid_lat", "centroid_lon", "roof_type",
                           "rmse_lod12", "validity_lod12", "roof_nodata_fraction", "mean_confidence", "n_photos",
                           "walls_seen_fraction", "in_survey_area", "quality"})
    EXPECT_TRUE(box.contains(name)) << name;
  EXPECT_EQ(box["quality"], "partial");
  EXPECT_EQ(box["n_photos"], 14);
  EXPECT_DOUBLE_EQ(box["walls_seen_fraction"].get<double>(), 0.62);
  EXPECT_EQ(doc["CityObjects"]["building_3"]["attributes"]["quality"], "complete");
  EXPECT_DOUBLE_EQ(doc["CityObjects"]["building_3"]["attributes"]["rmse_lod22"].get<double>(), 0.08);
  EXPECT_EQ(box["building_id"], 1);
  EXPECT_NEAR(box["ground_z"].get<double>(), 2.0, 0.001);  // 12 m from the origin: no curvature yet
  EXPECT_DOUBLE_EQ(box["height"].get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(box["footprint_area_m2"].get<double>(), 240.0);
  EXPECT_DOUBLE_EQ(box["volume_m3"].get<double>(), 2880.0);
  EXPECT_EQ(box["roof_type"], "flat");
  EXPECT_EQ(doc["CityObjects"]["building_3"]["attributes"]["roof_type"], "slanted");
  EXPECT_EQ(doc["CityObjects"]["building_3"]["attributes"]["n_roof_planes"], 2);

  // The box's first corner is the ENU origin at height 2: PROJ must agree on its UTM position.
  const Eigen::Vector3d origin = testing::cs2csFromWgs84(22.5431, 113.9366, 2.0, 32649);
  EXPECT_LT(distanceToNearest(written.vertices, origin), 0.0015);
  // A far corner of the L, converted through PROJ from the geodetic position of the ENU point.
  const GeodeticPoint far = georeference.enuToGeodetic(Eigen::Vector3d(80, -50, 1.5));
  EXPECT_LT(distanceToNearest(written.vertices, testing::cs2csFromWgs84(far.lat, far.lon, far.height, 32649)),
            0.0015);
}

TEST(CityJsonWriter, SouthernHemisphereUsesUtmSouth) {
  const Georeference georeference = testing::sydneyGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const Crs crs = georeference.defaultCrs();
  ASSERT_EQ(crs.epsg, 32756);
  const BuildingExportContext context{inventory, georeference, crs, "sydney", {}, "aerial_lift test"};
  TempDir dir;
  const Written written = writeAndValidate(context, dir / "sydney.city.json");
  EXPECT_EQ(written.document["metadata"]["referenceSystem"], "https://www.opengis.net/def/crs/EPSG/0/32756");
  const Eigen::Vector3d origin = testing::cs2csFromWgs84(-33.8688, 151.2093, 32.0, 32756);
  EXPECT_GT(origin.y(), 6.0e6);  // false northing 10 000 km
  EXPECT_LT(distanceToNearest(written.vertices, origin), 0.0015);
  EXPECT_NEAR(written.document["CityObjects"]["building_1"]["attributes"]["ground_z"].get<double>(), 32.0, 0.001);
}

TEST(CityJsonWriter, LocalEnuHasNoReferenceSystemAndKeepsCoordinates) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, georeference.resolveCrs("enu"), "", {}, ""};
  TempDir dir;
  const Written written = writeAndValidate(context, dir / "enu.city.json");
  EXPECT_FALSE(written.document["metadata"].contains("referenceSystem"));
  EXPECT_LT(distanceToNearest(written.vertices, Eigen::Vector3d(80, -50, 1.5)), 1e-9);
}

}  // namespace
}  // namespace aerial_lift
