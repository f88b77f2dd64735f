// Reading outside classified clouds: the Delft AHN3 tile (LAS 1.2 format 1, RD New + NAP, no CRS
// record), cut into tiles, and PLY tiles with a classification property.

#include "aerial_lift/ingest/classified_tiles.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "aerial_lift/core/error.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/geometry/polygon.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "las_tiles.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

fs::path delftTile() { return testing::sharedDir() / "data/real/delft/ahn3_delft_east.las"; }
LasClassMap defaultMap() { return LasClassMap::fromTable(ClassTable::defaults()); }

std::string errorOf(const std::vector<fs::path>& files, const std::string& crs) {
  try {
    readClassifiedTiles(files, crs, defaultMap());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ClassifiedTiles, ReadsTheDelftTileInEnuAndBackExactly) {
  const ClassifiedCloud cloud = readClassifiedTiles({delftTile()}, "EPSG:7415", defaultMap());
  ASSERT_EQ(cloud.points.size(), 208432u);
  EXPECT_EQ(cloud.crs.code(), "EPSG:7415");
  EXPECT_EQ(cloud.georeference->defaultCrs().code(), "EPSG:7415");
  // AHN3 codes: 1 unclassified, 2 ground, 6 building, 9 water, 26 bridge.
  std::set<int> codes;
  for (const auto& [code, count] : cloud.las_codes) codes.insert(code);
  EXPECT_EQ(codes, (std::set<int>{1, 2, 6, 9, 26}));
  const ClassTable table = ClassTable::defaults();
  std::size_t buildings = 0;
  for (std::uint8_t c : cloud.points.classes) buildings += c == table.building();
  EXPECT_EQ(buildings, cloud.las_codes.at(6));
  EXPECT_EQ(cloud.points.building_ids, std::vector<std::uint32_t>(cloud.points.size(), 0));
  // The ENU origin is at the cloud's centre (RD New x 85000-85072, y 447413-447641, Delft).
  EXPECT_NEAR(cloud.georeference->origin().lat, 52.012, 0.002);
  EXPECT_NEAR(cloud.georeference->origin().lon, 4.368, 0.002);
  Eigen::AlignedBox3d enu;
  for (const Eigen::Vector3d& p : cloud.points.positions) enu.extend(p);
  EXPECT_LT(enu.min().head<2>().norm(), 130.0);
  // Back in RD New + NAP, every point is the file's own record (1 mm: EPSG's Helmert reverse).
  LasReader file(delftTile());
  std::vector<LasPointRecord> records;
  file.readRecords(1000, records);
  const CrsTransform back(*cloud.georeference, cloud.crs);
  for (std::size_t i = 0; i < records.size(); ++i)
    ASSERT_LT((back.fromEnu(cloud.points.positions[i]) - records[i].position).norm(), 1e-3) << "point " << i;
  // The coverage is the tile's rectangle, 72.298 m x 228.499 m of the grid, in true ground metres:
  // larger by the square of RD New's scale factor there (0.99994).
  const double k = back.scaleFactor({0, 0, 0});
  EXPECT_NEAR(k, 0.99994, 0.00001);
  EXPECT_NEAR(area(cloud.coverage), 72.298 * 228.499 / (k * k), 0.1);
  EXPECT_EQ(cloud.tiles.front().crs, "");
}

TEST(ClassifiedTiles, TilesReadAsOneCloud) {
  testing::TempDir dir;
  testing::splitLasFile(delftTile(), dir / "west.las", dir / "east.las",
                        [](const Eigen::Vector3d& p) { return p.x() < 85030.0; });
  const ClassifiedCloud whole = readClassifiedTiles({delftTile()}, "EPSG:7415", defaultMap());
  const ClassifiedCloud tiles = readClassifiedTiles({dir / "west.las", dir / "east.las"}, "EPSG:7415", defaultMap());
  ASSERT_EQ(tiles.tiles.size(), 2u);
  ASSERT_EQ(tiles.points.size(), whole.points.size());
  EXPECT_LT(tiles.tiles[0].bounds.max().x(), 85030.0);
  EXPECT_GE(tiles.tiles[1].bounds.min().x(), 85030.0);
  // One frame for both (the same origin as the whole tile's: the same bounds).
  EXPECT_NEAR(tiles.georeference->origin().lat, whole.georeference->origin().lat, 1e-12);
  EXPECT_NEAR(area(tiles.coverage), area(whole.coverage), 5.0);
}

TEST(ClassifiedTiles, PlyTilesWithAClassificationProperty) {
  testing::TempDir dir;
  {
    std::ofstream ply(dir / "tile.ply");
    ply << "ply\nformat ascii 1.0\ncomment crs EPSG:28992\nelement vertex 3\nproperty double x\nproperty double y\n"
           "property double z\nproperty uchar classification\nend_header\n"
           "85010 447500 10 6\n85011 447500 0.5 2\n85012 447501 3 5\n";
  }
  const ClassifiedCloud cloud = readClassifiedTiles({dir / "tile.ply"}, "", defaultMap());
  const ClassTable table = ClassTable::defaults();
  EXPECT_EQ(cloud.crs.code(), "EPSG:28992");
  EXPECT_EQ(cloud.points.classes, (std::vector<std::uint8_t>{std::uint8_t(table.building()), std::uint8_t(table.ground()),
                                                              std::uint8_t(table.tree())}));
  EXPECT_EQ(cloud.las_codes.at(6), 1u);
}

TEST(ClassifiedTiles, PlyWithoutClassesReadsUnlabelledWhereClassesAreOptional) {
  testing::TempDir dir;
  std::ofstream(dir / "photogrammetry.ply") << "ply\nformat ascii 1.0\ncomment crs EPSG:28992\nelement vertex 2\nproperty double x\n"
                                               "property double y\nproperty double z\nproperty uchar red\nproperty uchar green\n"
                                               "property uchar blue\nend_header\n85010 447500 10 10 20 30\n85011 447500 0.5 40 50 60\n";
  EXPECT_THROW(readClassifiedTiles({dir / "photogrammetry.ply"}, "", defaultMap()), Error);
  const ClassifiedCloud cloud = readClassifiedTiles({dir / "photogrammetry.ply"}, "", defaultMap(), TileClasses::optional);
  EXPECT_EQ(cloud.points.classes, (std::vector<std::uint8_t>{0, 0}));  // unlabelled: LAS code 0, never classified
  EXPECT_EQ(cloud.las_codes.at(0), 2u);
  ASSERT_EQ(cloud.points.colors.size(), 2u);
  EXPECT_EQ(cloud.points.colors[1], (Rgb8{40, 50, 60}));
}

TEST(ClassifiedTiles, BadInputIsAOneLineErrorNamingTheFile) {
  testing::TempDir dir;
  const fs::path tile = delftTile();
  EXPECT_NE(errorOf({tile}, "").find(tile.string() + ": records no CRS: give it with --crs"), std::string::npos);
  EXPECT_NE(errorOf({tile}, "EPSG:4326").find("is not a projected CRS"), std::string::npos);
  EXPECT_NE(errorOf({dir / "missing.las"}, "EPSG:7415").find("missing.las: not found"), std::string::npos);
  {
    std::ofstream(dir / "points.xyz") << "1 2 3\n";
    std::ofstream(dir / "plain.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                        "property float z\nend_header\n1 2 3\n";
    std::ofstream(dir / "a.ply") << "ply\nformat ascii 1.0\ncomment crs EPSG:28992\nelement vertex 1\nproperty float x\n"
                                    "property float y\nproperty float z\nproperty uchar classification\nend_header\n85000 447500 1 2\n";
    std::ofstream(dir / "b.ply") << "ply\nformat ascii 1.0\ncomment crs EPSG:32631\nelement vertex 1\nproperty float x\n"
                                    "property float y\nproperty float z\nproperty uchar classification\nend_header\n600000 5700000 1 2\n";
  }
  EXPECT_NE(errorOf({dir / "points.xyz"}, "EPSG:7415").find("is neither .las, .laz nor .ply"), std::string::npos);
  EXPECT_NE(errorOf({dir / "plain.ply"}, "EPSG:7415").find("plain.ply: has no classification property"), std::string::npos);
  EXPECT_NE(errorOf({dir / "a.ply", dir / "b.ply"}, "").find("b.ply: is in EPSG:32631, the first tile in EPSG:28992"),
            std::string::npos);
  EXPECT_EQ(errorOf({}, "").find('\n'), std::string::npos);
}

}  // namespace
}  // namespace aerial_lift
