// PlyWriter: PCL's PLY reader (independent) reads our fields, count and double coordinates; our
// PlyReader reads every value and the header comments back; bad chunks and counts leave nothing.
#include "aerial_lift/exporters/ply_point_writer.h"

#include <gtest/gtest.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/ply_io.h>

#include <cstring>

#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/class_table.h"
#include "building_test_inventory.h"
#include "export_test_points.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::errorOf;
using testing::folderEntries;

// The test points converted to UTM zone 49N.
PointChunk utmPoints(std::size_t count) {
  const Georeference georeference = testing::shenzhenGeoreference();
  PointChunk points = testing::labelledEnuPoints(count);
  CrsTransform(georeference, georeference.defaultCrs()).fromEnu(points.positions);
  return points;
}

// Bytes after the header.
std::size_t bodySize(const std::filesystem::path& path) {
  const std::string bytes = testing::readFile(path);
  const std::size_t end = bytes.find("end_header\n");
  return end == std::string::npos ? 0 : bytes.size() - end - 11;
}

template <class Value>
Value fieldValue(const pcl::PCLPointCloud2& cloud, const pcl::PCLPointField& field, std::size_t i) {
  Value value;
  std::memcpy(&value, cloud.data.data() + i * cloud.point_step + field.offset, sizeof value);
  return value;
}

TEST(PlyWriter, PclReadsOurFieldsCountAndDoubleCoordinates) {
  testing::TempDir dir;
  const auto path = dir / "city.ply";
  const ClassTable classes = ClassTable::defaults();
  const Crs crs = testing::shenzhenGeoreference().defaultCrs();
  const PointChunk points = utmPoints(2000);
  PlyWriter writer;
  testing::writeInChunks(writer, path, testing::describePoints(points, crs, classes), points, 700);

  pcl::PCLPointCloud2 cloud;
  pcl::PLYReader reader;
  ASSERT_EQ(reader.read(path.string(), cloud), 0);
  EXPECT_EQ(cloud.width * cloud.height, 2000u);
  std::vector<std::pair<std::string, int>> fields;
  for (const auto& f : cloud.fields) fields.emplace_back(f.name, f.datatype);
  const std::vector<std::pair<std::string, int>> expected_fields{
      {"x", pcl::PCLPointField::FLOAT64},       {"y", pcl::PCLPointField::FLOAT64},
      {"z", pcl::PCLPointField::FLOAT64},       {"rgb", pcl::PCLPointField::FLOAT32},
      {"class", pcl::PCLPointField::UINT8},     {"building_id", pcl::PCLPointField::UINT32},
      {"confidence", pcl::PCLPointField::UINT8}};
  ASSERT_EQ(fields, expected_fields);
  const auto& f = cloud.fields;
  for (std::size_t i = 0; i < points.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    for (int a = 0; a < 3; ++a)
      ASSERT_EQ(fieldValue<double>(cloud, f[a], i), points.positions[i][a]);
    // PCL packs red, green and blue into one "rgb" float: 0x00RRGGBB.
    const auto rgb = fieldValue<std::uint32_t>(cloud, f[3], i);
    const Rgb8& c = points.colors[i];
    ASSERT_EQ(rgb & 0xffffffu, (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2]);
    ASSERT_EQ(fieldValue<std::uint8_t>(cloud, f[4], i), points.classes[i]);
    ASSERT_EQ(fieldValue<std::uint32_t>(cloud, f[5], i), points.building_ids[i]);
    ASSERT_EQ(fieldValue<std::uint8_t>(cloud, f[6], i), points.confidences[i]);
  }
}

TEST(PlyWriter, OurReaderReadsEveryValueAndTheHeaderComments) {
  testing::TempDir dir;
  const auto path = dir / "city.ply";
  const ClassTable classes = ClassTable::defaults();
  const Crs crs = testing::shenzhenGeoreference().defaultCrs();
  ASSERT_EQ(crs.epsg, 32649);
  const PointChunk points = utmPoints(1500);
  PlyWriter writer;
  testing::writeInChunks(writer, path, testing::describePoints(points, crs, classes), points, 1000);

  PlyReader reader(path);
  EXPECT_EQ(reader.comments(), (std::vector<std::string>{
                                   "software aerial_lift " AERIAL_LIFT_VERSION,
                                   "crs EPSG:32649",
                                   "crs_name WGS 84 / UTM zone 49N",
                                   "crs_wkt " + crs.wkt1,
                                   "class 0 las_class 1 unlabelled",
                                   "class 1 las_class 6 building",
                                   "class 2 las_class 2 ground",
                                   "class 3 las_class 64 car",
                                   "class 4 las_class 5 tree",
                               }));
  EXPECT_NE(crs.wkt1.find("AUTHORITY[\"EPSG\",\"32649\"]]"), std::string::npos);
  ASSERT_EQ(reader.elements().size(), 1u);
  std::vector<std::string> names;
  for (const PlyProperty& p : reader.elements()[0].properties) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "red", "green", "blue", "class",
                                             "building_id", "confidence"}));
  EXPECT_EQ(reader.elements()[0].properties[0].type, PlyScalar::Float64);
  PointChunk back;
  ASSERT_TRUE(reader.read(5000, back));
  EXPECT_EQ(back.positions, points.positions);
  EXPECT_EQ(back.colors, points.colors);
  EXPECT_EQ(back.classes, points.classes);
  EXPECT_EQ(back.building_ids, points.building_ids);
  EXPECT_EQ(back.confidences, points.confidences);
  EXPECT_EQ(bodySize(path), 1500u * 33u);  // double x y z, 3 uchar, uchar, uint, uchar
}

TEST(PlyWriter, LocalEnuWithoutLabelsOrColours) {
  testing::TempDir dir;
  const auto path = dir / "enu.ply";
  const ClassTable classes = ClassTable::defaults();
  const Georeference georeference = testing::shenzhenGeoreference();
  const Crs enu = georeference.resolveCrs("enu");
  PointChunk points = testing::labelledEnuPoints(50);
  points.colors.clear();
  points.classes.clear();
  points.building_ids.clear();
  points.confidences.clear();
  PlyWriter writer;
  testing::writeInChunks(writer, path, testing::describePoints(points, enu, classes), points, 50);
  PlyReader reader(path);
  EXPECT_EQ(reader.comments().size(), 4u);
  EXPECT_EQ(reader.comments()[1], "crs ENU");
  EXPECT_EQ(reader.comments()[2], "crs_name Local ENU at 22.5431N 113.9366E");
  EXPECT_EQ(reader.comments()[3].rfind("crs_wkt LOCAL_CS[\"Local ENU at 22.5431N 113.9366E\"", 0),
            0u);
  EXPECT_EQ(reader.elements()[0].properties.size(), 3u);
  PointChunk back;
  ASSERT_TRUE(reader.read(100, back));
  EXPECT_EQ(back.positions, points.positions);
  EXPECT_EQ(bodySize(path), 50u * 24u);
}

TEST(PlyWriter, WrongCountsAndChunksAreClearErrorsAndLeaveNothing) {
  testing::TempDir dir;
  const auto path = dir / "bad.ply";
  const ClassTable classes = ClassTable::defaults();
  const Crs crs = testing::shenzhenGeoreference().defaultCrs();
  const PointChunk points = utmPoints(10);
  const PointSetDescription description = testing::describePoints(points, crs, classes);
  {
    PlyWriter writer;
    writer.open(path, description);
    writer.write(points.slice(0, 6));
    EXPECT_EQ(errorOf([&] { writer.commit(); }),
              path.string() + ": 6 points written, but the point set description announced 10");
  }
  {
    PlyWriter writer;
    writer.open(path, description);
    writer.write(points);
    EXPECT_EQ(
        errorOf([&] { writer.write(points.slice(0, 1)); }),
        path.string() + ": more points written than the 10 the point set description announced");
    EXPECT_NE(errorOf([&] { writer.commit(); }).find("a write failed"), std::string::npos);
  }
  {
    PlyWriter writer;
    writer.open(path, description);
    PointChunk unknown = points;
    unknown.classes[4] = 7;
    EXPECT_EQ(errorOf([&] { writer.write(unknown); }),
              path.string() + ": point 4 has class id 7, which is not in the class table");
  }
  {
    PlyWriter writer;
    writer.open(path, description);
    PointChunk unlabelled = points;
    unlabelled.building_ids.clear();
    EXPECT_EQ(errorOf([&] { writer.write(unlabelled); }),
              path.string() +
                  ": a chunk lacks the announced labels (classes, building ids, confidences)");
  }
  {
    PlyWriter writer;
    writer.open(path, description);
    writer.write(points);
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  PointSetDescription no_crs = description;
  no_crs.crs.wkt1.clear();
  EXPECT_EQ(errorOf([&] { PlyWriter().open(path, no_crs); }),
            path.string() + ": the point set has no CRS (WKT1) to record");
  EXPECT_EQ(folderEntries(dir.path()), std::vector<std::string>());
}

}  // namespace
}  // namespace aerial_lift
