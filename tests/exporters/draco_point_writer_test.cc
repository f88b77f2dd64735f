// DracoWriter: the files decoded by Debian's draco_decoder and by npm draco3d (both independent of
// the libdraco we encode with): count, attributes, metadata, and every point within a millimetre
// once the origin is added back; bad input leaves nothing.
#include "aerial_lift/exporters/draco_point_writer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aerial_lift/core/available_memory.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/class_table.h"
#include "building_test_inventory.h"
#include "draco_checks.h"
#include "export_test_points.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::dracoAttribute;
using testing::errorOf;
using testing::folderEntries;

constexpr double kMillimetre = 0.001;

PointChunk utmPoints(std::size_t count) {
  const Georeference georeference = testing::shenzhenGeoreference();
  PointChunk points = testing::labelledEnuPoints(count);
  CrsTransform(georeference, georeference.defaultCrs()).fromEnu(points.positions);
  return points;
}

Eigen::Vector3d jsOrigin(const nlohmann::json& decoded) {
  const auto& m = decoded["metadata"];
  return {m["origin_x"]["double"].get<double>(), m["origin_y"]["double"].get<double>(),
          m["origin_z"]["double"].get<double>()};
}

TEST(DracoWriter, Draco3dFindsOurAttributesMetadataAndEveryPointWithinAMillimetre) {
  testing::TempDir dir;
  const auto path = dir / "city.drc";
  const ClassTable classes = ClassTable::defaults();
  const Crs crs = testing::shenzhenGeoreference().defaultCrs();
  const PointChunk points = utmPoints(3000);
  const PointSetDescription description = testing::describePoints(points, crs, classes);
  DracoWriter writer;
  testing::writeInChunks(writer, path, description, points, 1100);
  EXPECT_EQ(writer.origin(), Eigen::Vector3d(description.bounds.min().array().floor()));

  const nlohmann::json decoded = testing::dracoJsCheck(path);
  EXPECT_EQ(decoded["geometryType"], "point_cloud");
  ASSERT_EQ(decoded["numPoints"], 3000);
  ASSERT_EQ(decoded["attributes"].size(), 5u);

  const auto& m = decoded["metadata"];
  EXPECT_EQ(jsOrigin(decoded), writer.origin());
  EXPECT_EQ(m["crs"]["string"], "EPSG:32649");
  EXPECT_EQ(m["crs_epsg"]["int"], 32649);
  EXPECT_EQ(m["crs_name"]["string"], "WGS 84 / UTM zone 49N");
  EXPECT_EQ(m["crs_wkt"]["string"], crs.wkt1);
  EXPECT_EQ(m["software"]["string"], "aerial_lift " AERIAL_LIFT_VERSION);
  // The largest side is about 1200 m: 22 bits give steps of 0.29 mm, 21 would give 0.57 mm.
  const double range = description.bounds.sizes().maxCoeff();
  ASSERT_GT(range, 1048.0);
  ASSERT_LT(range, 2097.0);
  EXPECT_EQ(m["position_quantization_bits"]["int"], 22);
  const double max_error = m["position_max_error_m"]["double"];
  EXPECT_GT(max_error, 0.0);
  EXPECT_LT(max_error, kMillimetre);

  const nlohmann::json position = dracoAttribute(decoded, "POSITION");
  EXPECT_EQ(position["dataType"], "DT_FLOAT32");
  EXPECT_EQ(position["numComponents"], 3);
  const nlohmann::json color = dracoAttribute(decoded, "COLOR");
  EXPECT_EQ(color["dataType"], "DT_UINT8");
  EXPECT_TRUE(color["normalized"].get<bool>());
  const nlohmann::json klass = dracoAttribute(decoded, "GENERIC", "class");
  EXPECT_EQ(klass["dataType"], "DT_UINT8");
  EXPECT_EQ(klass["numComponents"], 1);
  EXPECT_EQ(klass["metadata"]["description"]["string"], "class-table id");
  for (const ClassInfo& info : classes.classes()) {
    EXPECT_EQ(klass["metadata"]["class_" + std::to_string(info.id)]["string"], info.name);
    EXPECT_EQ(klass["metadata"]["las_class_" + std::to_string(info.id)]["int"], info.las_code);
  }
  const nlohmann::json building = dracoAttribute(decoded, "GENERIC", "building_id");
  EXPECT_EQ(building["dataType"], "DT_UINT32");
  EXPECT_EQ(building["metadata"]["description"]["string"], "building instance id, 0 = none");
  const nlohmann::json confidence = dracoAttribute(decoded, "GENERIC", "confidence");
  EXPECT_EQ(confidence["dataType"], "DT_UINT8");

  // Building ids are unique in the test points: they find each point again after the kd-tree
  // reordering.
  std::vector<bool> seen(points.size(), false);
  double largest_error = 0.0;
  for (std::size_t k = 0; k < 3000; ++k) {
    SCOPED_TRACE("decoded point " + std::to_string(k));
    const std::size_t i = building["values"][k][0].get<std::size_t>() - 1;
    ASSERT_LT(i, points.size());
    ASSERT_FALSE(seen[i]);
    seen[i] = true;
    for (int a = 0; a < 3; ++a) {
      const double decoded_coordinate = writer.origin()[a] + position["values"][k][a].get<double>();
      largest_error =
          std::max(largest_error, std::abs(decoded_coordinate - points.positions[i][a]));
    }
    for (int c = 0; c < 3; ++c) ASSERT_EQ(color["values"][k][c], points.colors[i][c]);
    ASSERT_EQ(klass["values"][k][0], points.classes[i]);
    ASSERT_EQ(confidence["values"][k][0], points.confidences[i]);
  }
  EXPECT_LE(largest_error, max_error);
  EXPECT_GT(largest_error, 0.0);
}

TEST(DracoWriter, DebianDecoderGivesEveryPositionWithinAMillimetre) {
  testing::TempDir dir;
  const auto path = dir / "city.drc";
  const ClassTable classes = ClassTable::defaults();
  const Crs crs = testing::shenzhenGeoreference().defaultCrs();
  const PointChunk points = utmPoints(2500);
  DracoWriter writer;
  testing::writeInChunks(writer, path, testing::describePoints(points, crs, classes), points, 1000);

  testing::dracoDecodeToPly(path, dir / "decoded.ply");
  PlyReader reader(dir / "decoded.ply");
  ASSERT_EQ(reader.count(), 2500u);
  ASSERT_TRUE(reader.hasColors());
  PointChunk decoded;
  ASSERT_TRUE(reader.read(10000, decoded));
  for (Eigen::Vector3d& p : decoded.positions) p += writer.origin();
  const std::vector<long> matches =
      testing::matchPoints(points.positions, decoded.positions, kMillimetre);
  std::vector<bool> seen(points.size(), false);
  for (std::size_t k = 0; k < matches.size(); ++k) {
    ASSERT_GE(matches[k], 0);
    ASSERT_FALSE(seen[matches[k]]) << "point " << matches[k] << " decoded twice";
    seen[matches[k]] = true;
    ASSERT_EQ(decoded.colors[k], points.colors[matches[k]]);
  }
}

TEST(DracoWriter, LocalEnuUnlabelledWithoutColours) {
  testing::TempDir dir;
  const auto path = dir / "enu.drc";
  const ClassTable classes = ClassTable::defaults();
  const Crs enu = testing::shenzhenGeoreference().resolveCrs("enu");
  PointChunk points = testing::labelledEnuPoints(400);
  points.colors.clear();
  points.classes.clear();
  points.building_ids.clear();
  points.confidences.clear();
  DracoWriter writer;
  testing::writeInChunks(writer, path, testing::describePoints(points, enu, classes), points, 400);

  const nlohmann::json decoded = testing::dracoJsCheck(path);
  ASSERT_EQ(decoded["numPoints"], 400);
  ASSERT_EQ(decoded["attributes"].size(), 1u);
  EXPECT_EQ(decoded["attributes"][0]["type"], "POSITION");
  const auto& m = decoded["metadata"];
  EXPECT_EQ(m["crs"]["string"], "ENU");
  EXPECT_EQ(m["crs_epsg"]["int"], 0);
  EXPECT_EQ(m["crs_wkt"]["string"], enu.wkt1);
  EXPECT_EQ(jsOrigin(decoded), writer.origin());
  EXPECT_LT(writer.origin().x(), -590.0);  // the minimum rounded down: negative in ENU
  std::vector<Eigen::Vector3d> found;
  for (const auto& value : decoded["attributes"][0]["values"])
    found.push_back(writer.origin() + Eigen::Vector3d(value[0], value[1], value[2]));
  for (long match : testing::matchPoints(points.positions, found, kMillimetre)) EXPECT_GE(match, 0);
}

TEST(DracoWriter, ErrorBoundHoldsOverTenKilometres) {
  testing::TempDir dir;
  const auto path = dir / "wide.drc";
  const ClassTable classes = ClassTable::defaults();
  const Crs enu = testing::shenzhenGeoreference().resolveCrs("enu");
  PointChunk points = testing::labelledEnuPoints(600);
  for (Eigen::Vector3d& p : points.positions) p.head<2>() *= 8.0;  // 9.6 km across
  DracoWriter writer;
  testing::writeInChunks(writer, path, testing::describePoints(points, enu, classes), points, 600);
  const nlohmann::json decoded = testing::dracoJsCheck(path);
  const double max_error = decoded["metadata"]["position_max_error_m"]["double"];
  EXPECT_GT(max_error, kMillimetre);  // float32 no longer holds a millimetre at 9.6 km
  EXPECT_LT(max_error, 0.004);
  const nlohmann::json position = dracoAttribute(decoded, "POSITION");
  const nlohmann::json building = dracoAttribute(decoded, "GENERIC", "building_id");
  for (std::size_t k = 0; k < 600; ++k) {
    const std::size_t i = building["values"][k][0].get<std::size_t>() - 1;
    for (int a = 0; a < 3; ++a)
      ASSERT_LE(std::abs(writer.origin()[a] + position["values"][k][a].get<double>() -
                         points.positions[i][a]),
                max_error);
  }
}

TEST(DracoWriter, BadInputIsAClearErrorAndLeavesNothing) {
  testing::TempDir dir;
  const auto path = dir / "bad.drc";
  const ClassTable classes = ClassTable::defaults();
  const Crs crs = testing::shenzhenGeoreference().defaultCrs();
  const PointChunk points = utmPoints(10);
  const PointSetDescription description = testing::describePoints(points, crs, classes);
  {
    DracoWriter writer;
    writer.open(path, description);
    writer.write(points.slice(0, 9));
    EXPECT_EQ(errorOf([&] { writer.commit(); }),
              path.string() + ": 9 points written, but the point set description announced 10");
  }
  {
    DracoWriter writer;
    writer.open(path, description);
    PointChunk not_finite = points;
    not_finite.positions[3].z() = NAN;
    EXPECT_EQ(errorOf([&] { writer.write(not_finite); }),
              path.string() + ": point 3 has a coordinate that is not finite");
    EXPECT_NE(errorOf([&] { writer.write(points); }).find("a write failed"), std::string::npos);
  }
  {
    DracoWriter writer;
    writer.open(path, description);
    PointChunk uncoloured = points;
    uncoloured.colors.clear();
    EXPECT_EQ(errorOf([&] { writer.write(uncoloured); }),
              path.string() + ": a chunk lacks the announced colours");
    PointChunk unknown = points;
    unknown.classes[0] = 200;
    DracoWriter second;
    second.open(path, description);
    EXPECT_EQ(errorOf([&] { second.write(unknown); }),
              path.string() + ": point 0 has class id 200, which is not in the class table");
  }
  {
    DracoWriter writer;
    writer.open(path, description);
    writer.write(points);
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  PointSetDescription no_bounds = description;
  no_bounds.bounds.setEmpty();
  EXPECT_EQ(errorOf([&] { DracoWriter().open(path, no_bounds); }),
            path.string() + ": the point set description has no bounds to choose the origin from");
  PointSetDescription no_table = description;
  no_table.classes = nullptr;
  EXPECT_EQ(errorOf([&] { DracoWriter().open(path, no_table); }),
            path.string() + ": a labelled point set needs its class table to name the classes");
  PointSetDescription too_many = description;
  too_many.count = 5'000'000'000ull;
  EXPECT_EQ(errorOf([&] { DracoWriter().open(path, too_many); }),
            path.string() + ": Draco holds at most 4294967295 points, the set has 5000000000");
  EXPECT_EQ(errorOf([&] { DracoWriter().open(dir / "missing" / "x.drc", description); }),
            (dir / "missing" / "x.drc").string() + ": cannot be written: folder " +
                (dir / "missing").string() + " does not exist");
  EXPECT_EQ(folderEntries(dir.path()), std::vector<std::string>());
}

TEST(DracoWriter, RefusesACloudTooLargeForTheMemoryBeforeWritingAnything) {
  testing::TempDir dir;
  const auto path = dir / "city.drc";
  EXPECT_NO_THROW(requireMemoryForDraco(path, 10'000'000, 1'000'000'000));
  EXPECT_EQ(errorOf([&] { requireMemoryForDraco(path, 100'000'000, 4'000'000'000); }),
            path.string() + ": a Draco cloud of 100000000 points needs about 8.5 GB of memory to encode (Draco has "
                            "no streamed encoder) and 4.0 GB is available: export LAS, LAZ or PLY, which stream, or "
                            "fewer points");
  // open() checks against what this machine has left: 4 000 M points need 340 GB.
  const std::optional<std::uint64_t> available = availableMemoryBytes();
  ASSERT_TRUE(available.has_value());
  if (*available > 340'000'000'000ull) GTEST_SKIP() << "this machine has 340 GB to spare";
  const PointChunk points = utmPoints(10);
  PointSetDescription huge = testing::describePoints(points, testing::shenzhenGeoreference().defaultCrs(),
                                                     ClassTable::defaults());
  huge.count = 4'000'000'000ull;
  EXPECT_NE(errorOf([&] { DracoWriter().open(path, huge); })
                .find(path.string() + ": a Draco cloud of 4000000000 points needs about 340.0 GB"),
            std::string::npos);
  EXPECT_EQ(folderEntries(dir.path()), std::vector<std::string>());
}

}  // namespace
}  // namespace aerial_lift
