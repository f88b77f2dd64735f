// writeGeoJson: GDAL's GeoJSON driver (ogrinfo) reads the file as 3 polygon features with typed
// fields in WGS 84; the rings follow RFC 7946 (closed, right-hand rule) and sit at the right
// longitude/latitude.
#include "aerial_lift/exporters/geojson_writer.h"

#include <gtest/gtest.h>

#include "aerial_lift/core/json_file.h"
#include "aerial_lift/geometry/polygon.h"
#include "building_test_inventory.h"
#include "test_support.h"
#include "validator_tools.h"

namespace aerial_lift {
namespace {

using testing::TempDir;

double ringSignedArea(const nlohmann::json& ring) {
  Ring plane;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i)
    plane.points.emplace_back(ring[i][0].get<double>(), ring[i][1].get<double>());
  return signedArea(plane);
}

TEST(GeoJsonWriter, Rfc7946FeaturesReadByGdal) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run-7", {}, "test"};
  TempDir dir;
  const auto path = dir / "buildings.geojson";
  writeGeoJson(path, context);

  const testing::CommandResult info = testing::ogrinfo("-ro -al -so " + testing::shellQuote(path.string()));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(testing::valueAfter(info.out, "Feature Count"), "3");
  EXPECT_EQ(testing::valueAfter(info.out, "Geometry"), "Polygon");
  EXPECT_NE(info.out.find("WGS 84"), std::string::npos) << info.out;
  EXPECT_EQ(testing::valueAfter(info.out, "building_id"), "Integer (0.0)");
  EXPECT_EQ(testing::valueAfter(info.out, "height"), "Real (0.0)");
  EXPECT_EQ(testing::valueAfter(info.out, "n_points"), "Integer (0.0)");
  EXPECT_EQ(testing::valueAfter(info.out, "roof_type"), "String (0.0)");
  EXPECT_EQ(testing::valueAfter(info.out, "centroid_lat"), "Real (0.0)");

  const nlohmann::json doc = readJsonFile(path);
  EXPECT_EQ(doc["type"], "FeatureCollection");
  EXPECT_FALSE(doc.contains("crs"));  // RFC 7946 removed it
  ASSERT_EQ(doc["features"].size(), 3u);
  bool origin_found = false;
  for (const auto& feature : doc["features"]) {
    SCOPED_TRACE(feature["id"].dump());
    ASSERT_EQ(feature["geometry"]["type"], "Polygon");
    const auto& rings = feature["geometry"]["coordinates"];
    EXPECT_EQ(rings.size(), feature["id"] == 2 ? 2u : 1u);
    for (std::size_t r = 0; r < rings.size(); ++r) {
      EXPECT_EQ(rings[r].front(), rings[r].back());
      if (r == 0)
        EXPECT_GT(ringSignedArea(rings[r]), 0.0) << "exterior must be counter-clockwise";
      else
        EXPECT_LT(ringSignedArea(rings[r]), 0.0) << "hole must be clockwise";
      for (const auto& position : rings[r]) {
        EXPECT_EQ(position.size(), 2u);
        EXPECT_NEAR(position[0].get<double>(), 113.9366, 0.01);
        EXPECT_NEAR(position[1].get<double>(), 22.5431, 0.01);
        if (std::abs(position[0].get<double>() - 113.9366) < 1e-8 &&
            std::abs(position[1].get<double>() - 22.5431) < 1e-8)
          origin_found = true;
      }
    }
    EXPECT_EQ(feature["properties"]["building_id"], feature["id"]);
  }
  EXPECT_TRUE(origin_found) << "the box's corner at the ENU origin";
  EXPECT_DOUBLE_EQ(doc["features"][1]["properties"]["height"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(doc["features"][1]["properties"]["footprint_area_m2"].get<double>(), 950.0);
  // The L's hole (45,-45)-(50,-40) is 5 m wide: 5 m of longitude at 22.5° N.
  const auto& hole = doc["features"][1]["geometry"]["coordinates"][1];
  double lon_min = 1e9, lon_max = -1e9;
  for (const auto& p : hole) lon_min = std::min(lon_min, p[0].get<double>()), lon_max = std::max(lon_max, p[0].get<double>());
  EXPECT_NEAR((lon_max - lon_min) * 111320.0 * std::cos(22.5431 * M_PI / 180.0), 5.0, 0.02);
}

}  // namespace
}  // namespace aerial_lift
