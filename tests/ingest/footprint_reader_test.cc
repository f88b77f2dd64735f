// Official footprints through OGR: the BGT footprints of the Delft tile (GPKG, RD New), the same as
// GeoJSON in WGS 84 (ogr2ogr), and the errors a user meets.

#include "aerial_lift/ingest/footprint_reader.h"

#include <gtest/gtest.h>

#include <set>

#include "aerial_lift/core/error.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/geometry/polygon_boolean.h"
#include "test_support.h"
#include "validator_tools.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

fs::path bgt() { return testing::sharedDir() / "data/real/delft/bgt_pand_east.gpkg"; }
Georeference delft() { return Georeference::atOrigin(52.0121, 4.3684, 0.0, crsFromDefinition("EPSG:7415")); }
const Eigen::AlignedBox2d kEverywhere(Eigen::Vector2d(-1e6, -1e6), Eigen::Vector2d(1e6, 1e6));

std::string errorOf(const std::string& source, const std::string& field) {
  try {
    readFootprints(source, field, delft(), 0.0, kEverywhere);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FootprintReader, ReadsTheBgtFootprintsInEnu) {
  const FootprintRead read = readFootprints(bgt().string(), "identificatiebagpnd", delft(), 0.0, kEverywhere);
  EXPECT_EQ(read.layer, "bgt_pand");
  EXPECT_EQ(read.crs, "EPSG:28992");
  EXPECT_EQ(read.features, 28u);
  ASSERT_EQ(read.footprints.size(), 28u);
  EXPECT_EQ(read.invalid, 0u);
  std::set<std::string> ids;
  for (const OfficialFootprint& f : read.footprints) {
    ids.insert(f.id);
    EXPECT_EQ(f.id.size(), 15u) << f.id;  // BAG ids as the file stores them (Integer64: no leading 0)
    for (const Polygon& part : f.outline) EXPECT_GT(signedArea(part.outer), 0.0);
    EXPECT_GT(area(f.outline), 5.0);
    EXPECT_LT(area(f.outline), 2000.0);
  }
  EXPECT_EQ(ids.size(), 28u);
  // In ENU near the origin, and back in RD New on the file's own vertices.
  const OfficialFootprint& first = read.footprints.front();
  const Eigen::Vector2d vertex = first.outline.front().outer.points.front();
  EXPECT_LT(vertex.norm(), 300.0);
  const Eigen::Vector3d rd = CrsTransform(delft(), crsFromDefinition("EPSG:28992")).fromEnu({vertex.x(), vertex.y(), 0.0});
  EXPECT_GT(rd.x(), 84983.0);
  EXPECT_LT(rd.x(), 85057.0);
  EXPECT_GT(rd.y(), 447456.0);
  EXPECT_LT(rd.y(), 447555.0);
}

TEST(FootprintReader, AWindowKeepsOnlyTheFootprintsThatMeetIt) {
  const FootprintRead all = readFootprints(bgt().string(), "gml_id", delft(), 0.0, kEverywhere);
  const Eigen::Vector2d vertex = all.footprints.front().outline.front().outer.points.front();
  const FootprintRead near = readFootprints(bgt().string(), "gml_id", delft(), 0.0,
                                            Eigen::AlignedBox2d(vertex - Eigen::Vector2d(1, 1), vertex + Eigen::Vector2d(1, 1)));
  EXPECT_GE(near.footprints.size(), 1u);
  EXPECT_LT(near.footprints.size(), all.footprints.size());
}

TEST(FootprintReader, GeoJsonInWgs84GivesTheSameOutlines) {
  testing::TempDir dir;
  const fs::path geojson = dir / "bgt.geojson";
  testing::requireTool("ogr2ogr", "apt-get install gdal-bin");
  const auto converted = testing::runCommand("ogr2ogr -f GeoJSON -t_srs EPSG:4326 -lco COORDINATE_PRECISION=10 " +
                                             testing::shellQuote(geojson.string()) + " " + testing::shellQuote(bgt().string()));
  ASSERT_EQ(converted.exit_code, 0) << converted.err;
  const FootprintRead rd = readFootprints(bgt().string(), "identificatiebagpnd", delft(), 0.0, kEverywhere);
  const FootprintRead wgs84 = readFootprints(geojson.string(), "identificatiebagpnd", delft(), 0.0, kEverywhere);
  ASSERT_EQ(wgs84.footprints.size(), rd.footprints.size());
  for (std::size_t k = 0; k < rd.footprints.size(); ++k) {
    ASSERT_EQ(wgs84.footprints[k].id, rd.footprints[k].id);
    EXPECT_GT(iou(wgs84.footprints[k].outline, rd.footprints[k].outline), 0.999) << rd.footprints[k].id;
  }
}

TEST(FootprintReader, ErrorsNameTheSourceAndTheProblem) {
  testing::TempDir dir;
  EXPECT_NE(errorOf((dir / "none.gpkg").string(), "id").find("none.gpkg: cannot be opened as vector data"), std::string::npos);
  const std::string field = errorOf(bgt().string(), "bag_pand_id");
  EXPECT_NE(field.find("has no field \"bag_pand_id\" (fields: gml_id, identificatiebagpnd, bag_id"), std::string::npos) << field;
  EXPECT_NE(errorOf(bgt().string() + "|gebouw", "gml_id").find("no layer \"gebouw\""), std::string::npos);
  // A password in a PG: string would end up in run.json: refused, and not repeated.
  const std::string password = errorOf("PG:dbname=city user=gis password=s3cret", "id");
  EXPECT_NE(password.find("PGPASSWORD"), std::string::npos) << password;
  EXPECT_EQ(password.find("s3cret"), std::string::npos) << password;
}

}  // namespace
}  // namespace aerial_lift
