// writeCsv: RFC 4180 text (header, CRLF, quoted WKT) that GDAL's CSV driver reads back as 3
// typed features with MultiPolygon footprints of the right size (its SQLite dialect).
#include "aerial_lift/exporters/csv_writer.h"

#include <gtest/gtest.h>

#include "building_test_inventory.h"
#include "test_support.h"
#include "validator_tools.h"

namespace aerial_lift {
namespace {

using testing::shellQuote;
using testing::TempDir;

TEST(CsvWriter, Rfc4180RowsReadByGdal) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory inventory = testing::testInventory(georeference);
  const BuildingExportContext context{inventory, georeference, utmCrs(49, true), "run-7", {}, "test"};
  TempDir dir;
  const auto path = dir / "buildings.csv";
  writeCsv(path, context);

  const std::string text = testing::readFile(path);
  EXPECT_EQ(text.rfind(
                "building_id,footprint_id,ground_z,roof_z_min,roof_z_50p,roof_z_70p,roof_z_max,height,height_70p,"
                "footprint_area_m2,roof_area_m2,volume_m3,n_points,point_density_per_m2,n_roof_planes,"
                "centroid_lat,centroid_lon,roof_type,rmse_lod12,rmse_lod22,validity_lod12,validity_lod22,"
                "roof_nodata_fraction,mean_confidence,n_photos,walls_seen_fraction,in_survey_area,quality,"
                "quality_notes,footprint_wkt\r\n",
                0),
            0u);
  EXPECT_EQ(testing::countLines(text), 4);
  std::size_t crlf = 0;
  for (std::size_t at = text.find("\r\n"); at != std::string::npos; at = text.find("\r\n", at + 2)) ++crlf;
  EXPECT_EQ(crlf, 4u);
  EXPECT_NE(text.find(",\"MULTIPOLYGON ((("), std::string::npos);
  EXPECT_NE(text.find("\r\n3,"), std::string::npos);
  EXPECT_NE(text.find(",slanted,1.05,0.08,valid,valid,0.0,1.0,,,,complete,,\"MULTIPOLYGON"), std::string::npos) << text;
  EXPECT_NE(text.find(",3,0.3,0,partial,outside the survey area; 27 % of the roof without points; no LoD2.2 roof,\"MULTIPOLYGON"),
            std::string::npos);

  const std::string open = "-ro -oo GEOM_POSSIBLE_NAMES=footprint_wkt -oo KEEP_GEOM_COLUMNS=NO "
                           "-oo AUTODETECT_TYPE=YES " + shellQuote(path.string());
  const testing::CommandResult info = testing::ogrinfo("-al -so " + open);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(testing::valueAfter(info.out, "Feature Count"), "3");
  EXPECT_NE(info.out.find("Geometry Column = footprint_wkt"), std::string::npos) << info.out;
  EXPECT_EQ(testing::valueAfter(info.out, "building_id"), "Integer (0.0)");
  EXPECT_EQ(testing::valueAfter(info.out, "n_points"), "Integer (0.0)");
  EXPECT_EQ(testing::valueAfter(info.out, "height"), "Real (0.0)");
  EXPECT_EQ(testing::valueAfter(info.out, "roof_type"), "String (0.0)");

  // The L and its courtyard, through GDAL's geometry engine: 950 m2 of ground times k^2.
  const testing::CommandResult area = testing::ogrinfo(
      open + " -dialect SQLite -sql \"SELECT ST_GeometryType(footprint_wkt) AS type, "
             "ST_Area(footprint_wkt) AS area, ST_NumInteriorRing(ST_GeometryN(footprint_wkt, 1)) AS holes, "
             "height FROM buildings WHERE building_id = 2\"");
  ASSERT_EQ(area.exit_code, 0) << area.err;
  const std::size_t at = area.out.find("area (Real) = ");
  ASSERT_NE(at, std::string::npos) << area.out << area.err;
  EXPECT_NEAR(std::stod(area.out.substr(at + 14)) / 950.0, 1.0014, 0.0003);
  EXPECT_NE(area.out.find("type (String) = MULTIPOLYGON"), std::string::npos) << area.out;
  EXPECT_NE(area.out.find("holes (Integer) = 1"), std::string::npos) << area.out;
  EXPECT_NE(area.out.find("height (Real) = 20"), std::string::npos) << area.out;
}

TEST(CsvWriter, EmptyInventoryGivesTheHeaderAlone) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory empty;
  const BuildingExportContext context{empty, georeference, utmCrs(49, true), "", {}, ""};
  TempDir dir;
  writeCsv(dir / "empty.csv", context);
  const std::string text = testing::readFile(dir / "empty.csv");
  EXPECT_EQ(testing::countLines(text), 1);
  EXPECT_EQ(text.substr(text.size() - 15), "footprint_wkt\r\n");
}

}  // namespace
}  // namespace aerial_lift
