// exportPoints: a chunked ENU source exported in UTM (read back with our LasReader and compared
// with CrsTransform point by point and with cs2cs's position of the origin), in local ENU, through
// every format of the registry; impossible CRSs, unwritable paths and wrong counts leave nothing.
#include "aerial_lift/exporters/point_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/exporters/las_writer.h"
#include "aerial_lift/exporters/ply_point_writer.h"
#include "aerial_lift/exporters/point_writer_registry.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/pointcloud/memory_point_source.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/class_table.h"
#include "building_test_inventory.h"
#include "draco_checks.h"
#include "export_test_points.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::errorOf;
using testing::folderEntries;

constexpr double kHalfMillimetre = 0.0005 + 1e-9;
// cs2cs EPSG:4326 EPSG:32649 of the scene origin 22.5431 N 113.9366 E, height 0.
const Eigen::Vector2d kOriginUtm49(802044.6119, 2495911.7981);

Eigen::AlignedBox3d boundsOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::AlignedBox3d bounds;
  for (const auto& p : points) bounds.extend(p);
  return bounds;
}

TEST(ExportPoints, LasInUtmHoldsEveryPointAsCrsTransformConvertsIt) {
  testing::TempDir dir;
  const auto path = dir / "points.las";
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = testing::shenzhenGeoreference();
  const Crs utm = georeference.defaultCrs();
  const PointChunk enu = testing::labelledEnuPoints(2500);
  MemoryPointSource source(enu);
  PointExportOptions options;
  options.enu_bounds = boundsOf(enu.positions);
  options.chunk_points = 600;
  LasWriter writer;
  const PointExportSummary summary =
      exportPoints(source, georeference, utm, writer, path, classes, options);

  std::vector<Eigen::Vector3d> expected = enu.positions;
  const CrsTransform transform(georeference, utm);
  transform.fromEnu(expected);
  EXPECT_EQ(summary.points, 2500u);
  EXPECT_TRUE(summary.bounds.isApprox(boundsOf(expected)));
  EXPECT_GT(summary.seconds, 0.0);

  LasReader reader(path);
  EXPECT_EQ(reader.count(), 2500u);
  EXPECT_EQ(reader.crs().epsg, 32649);
  const LasHeader& h = reader.header();
  // Offsets from the announced bounds: the box's corners and the point of its floor nearest to
  // the origin (lowest ellipsoidal height), converted, 1 m wider, rounded down.
  const Eigen::AlignedBox3d& box = options.enu_bounds;
  std::vector<Eigen::Vector3d> samples;
  for (int corner = 0; corner < 8; ++corner)
    samples.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  samples.emplace_back(std::clamp(0.0, box.min().x(), box.max().x()),
                       std::clamp(0.0, box.min().y(), box.max().y()), box.min().z());
  transform.fromEnu(samples);
  const Eigen::Vector3d announced_min = boundsOf(samples).min() - Eigen::Vector3d::Constant(1.0);
  EXPECT_EQ(h.offset, Eigen::Vector3d(announced_min.array().floor()));
  for (int a = 0; a < 3; ++a) EXPECT_LT(h.offset[a], h.min[a]);
  std::vector<LasPointRecord> records, all;
  while (reader.readRecords(1000, records)) all.insert(all.end(), records.begin(), records.end());
  ASSERT_EQ(all.size(), 2500u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(all[i].position[a], expected[i][a], kHalfMillimetre);
    // In zone 49 around the scene origin (cs2cs): the ±600 m ENU block, turned by the meridian
    // convergence (about 1.1 degrees there) and scaled by 1.0003.
    ASSERT_LT((all[i].position.head<2>() - kOriginUtm49).cwiseAbs().maxCoeff(), 620.0);
    ASSERT_EQ(all[i].classification, classes.info(enu.classes[i]).las_code);
    ASSERT_EQ(reader.extraBytesValue(all[i], "building_id"), enu.building_ids[i]);
  }
  EXPECT_LT(
      (transform.fromEnu(Eigen::Vector3d::Zero()).head<2>() - kOriginUtm49).cwiseAbs().maxCoeff(),
      1e-4);
}

TEST(ExportPoints, LocalEnuKeepsTheCoordinates) {
  testing::TempDir dir;
  const auto path = dir / "points.ply";
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = testing::shenzhenGeoreference();
  const PointChunk enu = testing::labelledEnuPoints(900);
  MemoryPointSource source(enu);
  PointExportOptions options;
  options.chunk_points = 256;
  PlyWriter writer;
  exportPoints(source, georeference, georeference.resolveCrs("enu"), writer, path, classes,
               options);
  PlyReader reader(path);
  EXPECT_EQ(reader.comments()[1], "crs ENU");
  PointChunk back;
  ASSERT_TRUE(reader.read(1000, back));
  EXPECT_EQ(back.positions, enu.positions);
  EXPECT_EQ(back.building_ids, enu.building_ids);
}

TEST(ExportPoints, WithoutAnEnuBoxTheFirstChunkGivesTheOffsets) {
  testing::TempDir dir;
  const auto path = dir / "points.las";
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = testing::shenzhenGeoreference();
  const PointChunk enu = testing::labelledEnuPoints(3000);
  MemoryPointSource source(enu);
  PointExportOptions options;
  options.chunk_points = 100;
  LasWriter writer;
  exportPoints(source, georeference, georeference.defaultCrs(), writer, path, classes, options);

  std::vector<Eigen::Vector3d> expected = enu.positions;
  CrsTransform(georeference, georeference.defaultCrs()).fromEnu(expected);
  const std::vector<Eigen::Vector3d> first(expected.begin(), expected.begin() + 100);
  LasReader reader(path);
  EXPECT_EQ(reader.header().offset, Eigen::Vector3d(boundsOf(first).min().array().floor()));
  std::vector<LasPointRecord> records, all;
  while (reader.readRecords(1000, records)) all.insert(all.end(), records.begin(), records.end());
  ASSERT_EQ(all.size(), 3000u);
  for (std::size_t i = 0; i < all.size(); ++i)
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(all[i].position[a], expected[i][a], kHalfMillimetre);
  // The header holds the exact bounds of the written points, beyond the first chunk's.
  EXPECT_LT(reader.header().min.z(), boundsOf(first).min().z());
}

TEST(ExportPoints, EveryFormatOfTheRegistry) {
  testing::TempDir dir;
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = testing::shenzhenGeoreference();
  const PointChunk enu = testing::labelledEnuPoints(700);
  EXPECT_EQ(pointWriterFormats(), (std::vector<std::string>{"las", "laz", "copc", "ply", "draco"}));
  for (const std::string& format : pointWriterFormats()) {
    SCOPED_TRACE(format);
    MemoryPointSource source(enu);
    const auto path = dir / ("points." + format);
    PointExportOptions options;
    options.chunk_points = 300;
    const auto writer = makePointWriter(format);
    exportPoints(source, georeference, georeference.defaultCrs(), *writer, path, classes, options);
    ASSERT_TRUE(std::filesystem::is_regular_file(path));
  }
  EXPECT_EQ(LasReader(dir / "points.las").count(), 700u);
  EXPECT_EQ(LasReader(dir / "points.laz").count(), 700u);
  EXPECT_EQ(LasReader(dir / "points.copc").count(), 700u);
  EXPECT_EQ(PlyReader(dir / "points.ply").count(), 700u);
  const nlohmann::json draco = testing::dracoJsCheck(dir / "points.draco");
  EXPECT_EQ(draco["numPoints"], 700);
  EXPECT_EQ(draco["metadata"]["crs"]["string"], "EPSG:32649");
  EXPECT_NE(dynamic_cast<LasWriter*>(makePointWriter("LAS").get()), nullptr);
  EXPECT_EQ(errorOf([] { makePointWriter("e57"); }),
            "unsupported point format \"e57\": supported are las, laz, copc, ply, draco");
}

// Streaming is invisible in the files: a cloud exported in chunks of 37 points (every chunk
// converted and written before the next is read) gives the same bytes as the same cloud handed
// to the writer whole, in every format.
TEST(ExportPoints, ChunksGiveTheSameBytesAsTheWholeCloudInOnePiece) {
  testing::TempDir dir;
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = testing::shenzhenGeoreference();
  const PointChunk enu = testing::labelledEnuPoints(2000);
  Eigen::AlignedBox3d enu_box;
  for (const Eigen::Vector3d& p : enu.positions) enu_box.extend(p);
  for (const std::string& format : pointWriterFormats()) {
    SCOPED_TRACE(format);
    const auto exportWith = [&](std::size_t chunk_points, const std::string& name) {
      MemoryPointSource source(enu);
      PointExportOptions options;
      options.enu_bounds = enu_box;
      options.chunk_points = chunk_points;
      const auto writer = makePointWriter(format);
      exportPoints(source, georeference, georeference.defaultCrs(), *writer, dir / name, classes, options);
      return testing::readFile(dir / name);
    };
    const std::string whole = exportWith(enu.size(), "whole." + format);
    const std::string streamed = exportWith(37, "streamed." + format);
    ASSERT_GT(whole.size(), 2000u);
    EXPECT_TRUE(whole == streamed) << "the files differ";
  }
}

TEST(ExportPoints, AnEmptySourceGivesEmptyFiles) {
  testing::TempDir dir;
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = testing::shenzhenGeoreference();
  for (const std::string& format : pointWriterFormats()) {
    SCOPED_TRACE(format);
    MemoryPointSource source{PointChunk()};
    const auto path = dir / ("empty." + format);
    const auto writer = makePointWriter(format);
    const PointExportSummary summary =
        exportPoints(source, georeference, georeference.defaultCrs(), *writer, path, classes);
    EXPECT_EQ(summary.points, 0u);
    EXPECT_TRUE(summary.bounds.isEmpty());
  }
  EXPECT_EQ(LasReader(dir / "empty.las").count(), 0u);
  EXPECT_EQ(LasReader(dir / "empty.laz").count(), 0u);
  EXPECT_EQ(LasReader(dir / "empty.copc").count(), 0u);
  EXPECT_EQ(PlyReader(dir / "empty.ply").count(), 0u);
  const nlohmann::json draco = testing::dracoJsCheck(dir / "empty.draco");
  EXPECT_EQ(draco["numPoints"], 0);
  EXPECT_TRUE(draco["attributes"].empty());
  EXPECT_EQ(draco["metadata"]["crs"]["string"], "EPSG:32649");
}

TEST(ExportPoints, AForcedZoneFarFromTheSceneIsAOneLineErrorAndLeavesNothing) {
  testing::TempDir dir;
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = testing::shenzhenGeoreference();
  const Crs far_zone = georeference.resolveCrs("EPSG:32633");  // 15 E, 99 degrees west
  for (bool with_box : {true, false}) {
    for (const std::string& format : pointWriterFormats()) {
      SCOPED_TRACE(format + (with_box ? " with the ENU box" : " without"));
      const PointChunk enu = testing::labelledEnuPoints(500);
      MemoryPointSource source(enu);
      PointExportOptions options;
      if (with_box) options.enu_bounds = boundsOf(enu.positions);
      const auto path = dir / ("points." + format);
      const auto writer = makePointWriter(format);
      const std::string message = errorOf(
          [&] { exportPoints(source, georeference, far_zone, *writer, path, classes, options); });
      EXPECT_EQ(message.rfind(path.string() + ": cannot express the point at latitude ", 0), 0u)
          << message;
      EXPECT_NE(message.find(" in EPSG:32633: "), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  EXPECT_EQ(folderEntries(dir.path()), std::vector<std::string>());
}

TEST(ExportPoints, AnUnwritablePathOrAShortSourceLeavesNothing) {
  testing::TempDir dir;
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = testing::shenzhenGeoreference();
  writeTextFileAtomically(dir / "file", "not a folder");
  for (const std::string& format : pointWriterFormats()) {
    SCOPED_TRACE(format);
    MemoryPointSource source(testing::labelledEnuPoints(50));
    const auto path = dir / "file" / ("points." + format);
    const auto writer = makePointWriter(format);
    EXPECT_EQ(errorOf([&] {
                exportPoints(source, georeference, georeference.defaultCrs(), *writer, path,
                             classes);
              }),
              path.string() + ": cannot be written: folder " + (dir / "file").string() +
                  " does not exist");
  }
  for (const std::string& format : {std::string("ply"), std::string("draco")}) {
    SCOPED_TRACE(format);
    MemoryPointSource source(testing::labelledEnuPoints(50), 60);
    const auto path = dir / ("short." + format);
    const auto writer = makePointWriter(format);
    EXPECT_EQ(errorOf([&] {
                exportPoints(source, georeference, georeference.defaultCrs(), *writer, path,
                             classes);
              }),
              path.string() + ": 50 points written, but the point set description announced 60");
  }
  MemoryPointSource source(testing::labelledEnuPoints(5));
  PointExportOptions no_chunk;
  no_chunk.chunk_points = 0;
  LasWriter writer;
  EXPECT_EQ(errorOf([&] {
              exportPoints(source, georeference, georeference.defaultCrs(), writer, dir / "x.las",
                           classes, no_chunk);
            }),
            (dir / "x.las").string() + ": the export chunk size must be at least 1 point");
  EXPECT_EQ(folderEntries(dir.path()), std::vector<std::string>{"file"});
}

}  // namespace
}  // namespace aerial_lift
