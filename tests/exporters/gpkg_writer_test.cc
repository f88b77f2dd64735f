// writeGeoPackage: GDAL's GeoPackage validator (validate_gpkg) accepts the file; ogrinfo reads
// the layers buildings / lod12 / lod22 with their geometry types, counts, fields and CRS, valid
// footprints of the right area and coordinates where PROJ puts them.
#include "aerial_lift/exporters/gpkg_writer.h"

#include <gtest/gtest.h>

#include <sstream>

#include "building_test_inventory.h"
#include "test_support.h"
#include "validator_tools.h"

namespace aerial_lift {
namespace {

using testing::shellQuote;
using testing::TempDir;

void expectValidGeoPackage(const std::filesystem::path& path) {
  const testing::CommandResult check = testing::validateGeoPackage(path);
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_EQ(check.out + check.err, "");
}

std::string layerSummary(const std::filesystem::path& path, const std::string& layer) {
  const testing::CommandResult info = testing::ogrinfo("-ro -so " + shellQuote(path.string()) + " " + layer);
  EXPECT_EQ(info.exit_code, 0) << info.err;
  return info.out;
}

TEST(GeoPackageWriter, ValidGeoPackageWith3dbagLikeLayers) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run-7", {}, "test"};
  TempDir dir;
  const auto path = dir / "buildings.gpkg";
  writeGeoPackage(path, context);
  expectValidGeoPackage(path);
  EXPECT_EQ(testing::folderListing(dir.path()), "buildings.gpkg");

  const std::string buildings = layerSummary(path, "buildings");
  EXPECT_EQ(testing::valueAfter(buildings, "Geometry"), "3D Multi Polygon");
  EXPECT_EQ(testing::valueAfter(buildings, "Feature Count"), "3");
  EXPECT_NE(buildings.find("WGS 84 / UTM zone 49N"), std::string::npos) << buildings;
  EXPECT_NE(buildings.find("ID[\"EPSG\",32649]"), std::string::npos) << buildings;
  EXPECT_EQ(testing::valueAfter(buildings, "building_id"), "Integer64 (0.0)");
  EXPECT_EQ(testing::valueAfter(buildings, "ground_z"), "Real (0.0)");
  EXPECT_EQ(testing::valueAfter(buildings, "roof_type"), "String (0.0)");
  EXPECT_EQ(testing::valueAfter(buildings, "quality"), "String (0.0)");
  EXPECT_EQ(testing::valueAfter(buildings, "n_photos"), "Integer64 (0.0)");
  EXPECT_EQ(testing::valueAfter(buildings, "roof_nodata_fraction"), "Real (0.0)");
  EXPECT_NE(buildings.find("FID Column = fid"), std::string::npos);
  EXPECT_NE(buildings.find("Geometry Column = geom"), std::string::npos);

  // The quality figures as GDAL reads them back; a house from a cloud without photos has none.
  const testing::CommandResult quality = testing::ogrinfo(
      "-ro " + shellQuote(path.string()) +
      " -sql \"SELECT building_id, quality, n_photos, walls_seen_fraction, in_survey_area, rmse_lod22 FROM buildings "
      "ORDER BY building_id\"");
  ASSERT_EQ(quality.exit_code, 0) << quality.err;
  EXPECT_NE(quality.out.find("quality (String) = partial"), std::string::npos) << quality.out;
  EXPECT_NE(quality.out.find("n_photos (Integer64) = 14"), std::string::npos);
  EXPECT_NE(quality.out.find("walls_seen_fraction (Real) = 0.3"), std::string::npos);
  EXPECT_NE(quality.out.find("in_survey_area (Integer64) = 0"), std::string::npos);
  EXPECT_NE(quality.out.find("n_photos (Integer64) = (null)"), std::string::npos);
  EXPECT_NE(quality.out.find("rmse_lod22 (Real) = 0.08"), std::string::npos);

  const std::string lod12 = layerSummary(path, "lod12");
  EXPECT_EQ(testing::valueAfter(lod12, "Geometry"), "3D Multi Polygon");
  EXPECT_EQ(testing::valueAfter(lod12, "Feature Count"), "3");
  EXPECT_EQ(testing::valueAfter(layerSummary(path, "lod22"), "Feature Count"), "1");

  // Valid footprints; UTM areas are the ground areas times the squared scale factor (about
  // 1.0014 at 2.9 degrees from the central meridian 111 E).
  const testing::CommandResult areas = testing::ogrinfo(
      "-ro " + shellQuote(path.string()) +
      " -sql \"SELECT building_id, ST_Area(geom) AS area, ST_IsValid(geom) AS valid, footprint_area_m2 "
      "FROM buildings ORDER BY building_id\"");
  ASSERT_EQ(areas.exit_code, 0) << areas.err;
  const std::vector<double> ground_areas = {240.0, 950.0, 150.0};
  std::size_t at = 0;
  for (double ground : ground_areas) {
    at = areas.out.find("area (Real) = ", at);
    ASSERT_NE(at, std::string::npos) << areas.out;
    const double utm_area = std::stod(areas.out.substr(at + 14));
    EXPECT_NEAR(utm_area / ground, 1.0014, 0.0003) << ground;
    at = areas.out.find("valid (Integer) = ", at);
    ASSERT_NE(at, std::string::npos);
    EXPECT_EQ(areas.out.substr(at + 18, 1), "1");
  }

  // The box's corner at the ENU origin, height 2: where PROJ puts the origin.
  const testing::CommandResult box = testing::ogrinfo(
      "-ro " + shellQuote(path.string()) + " -sql \"SELECT geom FROM buildings WHERE building_id = 1\"");
  const Eigen::Vector3d origin = testing::cs2csFromWgs84(22.5431, 113.9366, 2.0, 32649);
  const std::size_t first = box.out.find("MULTIPOLYGON Z (((");
  ASSERT_NE(first, std::string::npos) << box.out;
  std::istringstream coordinates(box.out.substr(first + 18));
  Eigen::Vector3d corner;
  coordinates >> corner.x() >> corner.y() >> corner.z();
  EXPECT_LT((corner - origin).norm(), 0.0015) << box.out;
}

TEST(GeoPackageWriter, EmptyInventoryGivesValidEmptyLayers) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory empty;
  const BuildingExportContext context{empty, georeference, utmCrs(49, true), "empty", {}, "test"};
  TempDir dir;
  const auto path = dir / "empty.gpkg";
  writeGeoPackage(path, context);
  expectValidGeoPackage(path);
  for (const char* layer : {"buildings", "lod12", "lod22"})
    EXPECT_EQ(testing::valueAfter(layerSummary(path, layer), "Feature Count"), "0") << layer;
}

}  // namespace
}  // namespace aerial_lift
