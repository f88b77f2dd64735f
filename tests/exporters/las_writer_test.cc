// LasWriter: round trip through our LAS reader (every field), the atomic-write and error contracts,
// and independent readings of our files by npm `copc` and @loaders.gl/las (tests/js).
#include "aerial_lift/exporters/las_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <map>

#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/scene/class_table.h"
#include "las_js_check.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

// gdalsrsinfo -o wkt1 --single-line EPSG:32650
const char* const kWkt32650 =
    "PROJCS[\"WGS 84 / UTM zone 50N\",GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\","
    "6378137,298.257223563,AUTHORITY[\"EPSG\",\"7030\"]],AUTHORITY[\"EPSG\",\"6326\"]],PRIMEM["
    "\"Greenwich\",0,AUTHORITY[\"EPSG\",\"8901\"]],UNIT[\"degree\",0.0174532925199433,AUTHORITY["
    "\"EPSG\",\"9122\"]],AUTHORITY[\"EPSG\",\"4326\"]],PROJECTION[\"Transverse_Mercator\"],"
    "PARAMETER[\"latitude_of_origin\",0],PARAMETER[\"central_meridian\",117],PARAMETER["
    "\"scale_factor\",0.9996],PARAMETER[\"false_easting\",500000],PARAMETER[\"false_northing\",0],"
    "UNIT[\"metre\",1,AUTHORITY[\"EPSG\",\"9001\"]],AXIS[\"Easting\",EAST],AXIS[\"Northing\","
    "NORTH],AUTHORITY[\"EPSG\",\"32650\"]]";

constexpr double kHalfMillimetre = 0.0005 + 1e-9;

Crs utm50() {
  Crs crs;
  crs.kind = Crs::Kind::Utm;
  crs.epsg = 32650;
  crs.zone = 50;
  crs.north = true;
  crs.name = "WGS 84 / UTM zone 50N";
  crs.wkt1 = kWkt32650;
  return crs;
}

// Points of a city block in UTM 50N (Shenzhen), with every class of the default table.
PointChunk cityPoints(std::size_t count, std::size_t first = 0) {
  PointChunk chunk;
  chunk.resize(count, false, true, true);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = first + k;
    chunk.positions[k] = {806123.4567891 + 0.3711 * i, 2496543.2109876 - 0.1937 * (i % 1000),
                          3.25 + 0.0417 * (i % 1500)};
    chunk.colors[k] = {static_cast<std::uint8_t>(i % 256), static_cast<std::uint8_t>((7 * i) % 256),
                       static_cast<std::uint8_t>(255 - i % 256)};
    chunk.classes[k] = static_cast<std::uint8_t>(i % 5);
    chunk.building_ids[k] = chunk.classes[k] == 1 ? static_cast<std::uint32_t>(70000 + i / 10) : 0;
    chunk.confidences[k] = static_cast<std::uint8_t>((i * 37) % 256);
  }
  return chunk;
}

PointSetDescription describe(const PointChunk& points, const ClassTable& classes) {
  PointSetDescription d;
  d.count = points.size();
  for (const auto& p : points.positions) d.bounds.extend(p);
  d.has_colors = !points.colors.empty();
  d.has_labels = !points.classes.empty();
  d.crs = utm50();
  d.classes = &classes;
  d.software = "aerial_lift " AERIAL_LIFT_VERSION;
  return d;
}

PointChunk slice(const PointChunk& all, std::size_t begin, std::size_t end) {
  PointChunk part;
  part.positions.assign(all.positions.begin() + begin, all.positions.begin() + end);
  if (!all.colors.empty()) part.colors.assign(all.colors.begin() + begin, all.colors.begin() + end);
  if (!all.classes.empty()) {
    part.classes.assign(all.classes.begin() + begin, all.classes.begin() + end);
    part.building_ids.assign(all.building_ids.begin() + begin, all.building_ids.begin() + end);
    part.confidences.assign(all.confidences.begin() + begin, all.confidences.begin() + end);
  }
  return part;
}

// Writes `points` in chunks of at most 1000.
void writeLas(const std::filesystem::path& path, const PointChunk& points,
              const ClassTable& classes) {
  LasWriter writer;
  writer.open(path, describe(points, classes));
  for (std::size_t begin = 0; begin < points.size(); begin += 1000)
    writer.write(slice(points, begin, std::min(points.size(), begin + 1000)));
  writer.commit();
}

std::vector<LasPointRecord> allRecords(LasReader& reader) {
  std::vector<LasPointRecord> all, chunk;
  while (reader.readRecords(777, chunk)) all.insert(all.end(), chunk.begin(), chunk.end());
  return all;
}

std::map<int, std::string> lookupEntries(const LasVlr& vlr) {
  std::map<int, std::string> named;
  for (std::size_t at = 0; at + 16 <= vlr.payload.size(); at += 16) {
    const std::string description = loadFixedString(vlr.payload.data() + at + 1, 15);
    EXPECT_EQ(vlr.payload[at], at / 16);
    if (!description.empty()) named[vlr.payload[at]] = description;
  }
  return named;
}

std::pair<int, int> todayUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  return {utc.tm_yday + 1, utc.tm_year + 1900};
}

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no Error thrown";
  return {};
}

TEST(LasWriter, RoundTripThroughOurReaderKeepsEveryField) {
  testing::TempDir dir;
  const auto path = dir / "city.las";
  const ClassTable classes = ClassTable::defaults();
  const PointChunk points = cityPoints(2500);
  const auto day_before = todayUtc();
  writeLas(path, points, classes);
  const auto day_after = todayUtc();

  LasReader reader(path);
  const LasHeader& h = reader.header();
  EXPECT_EQ(h.version_major, 1);
  EXPECT_EQ(h.version_minor, 4);
  EXPECT_EQ(h.header_size, 375);
  EXPECT_EQ(h.point_format, 7);
  EXPECT_EQ(h.point_record_length, 36 + 5);
  EXPECT_EQ(h.global_encoding, 16);
  EXPECT_EQ(h.file_source_id, 0);
  EXPECT_EQ(h.system_identifier, "aerial_lift");
  EXPECT_EQ(h.generating_software, "aerial_lift " AERIAL_LIFT_VERSION);
  const std::pair<int, int> created{h.creation_day_of_year, h.creation_year};
  EXPECT_TRUE(created == day_before || created == day_after);
  EXPECT_EQ(h.legacy_point_count, 0u);
  EXPECT_EQ(h.legacy_points_by_return, (std::array<std::uint32_t, 5>{0, 0, 0, 0, 0}));
  EXPECT_EQ(h.point_count, 2500u);
  std::array<std::uint64_t, 15> by_return{};
  by_return[0] = 2500;
  EXPECT_EQ(h.points_by_return, by_return);
  EXPECT_EQ(h.evlr_count, 0u);
  EXPECT_EQ(h.scale, Eigen::Vector3d::Constant(0.001));
  Eigen::AlignedBox3d bounds;
  for (const auto& p : points.positions) bounds.extend(p);
  EXPECT_EQ(h.offset, Eigen::Vector3d(bounds.min().array().floor()));
  EXPECT_EQ(h.offset, Eigen::Vector3d(806123.0, 2496349.0, 3.0));

  ASSERT_EQ(reader.vlrs().size(), 3u);
  const LasVlr& wkt = reader.vlrs()[0];
  EXPECT_EQ(wkt.user_id, "LASF_Projection");
  EXPECT_EQ(wkt.record_id, 2112);
  ASSERT_EQ(wkt.payload.size(), std::string(kWkt32650).size() + 1);
  EXPECT_EQ(wkt.payload.back(), 0);
  EXPECT_EQ(reader.crs().wkt, kWkt32650);
  EXPECT_EQ(reader.crs().epsg, 32650);
  EXPECT_EQ(reader.vlrs()[1].user_id, "LASF_Spec");
  EXPECT_EQ(reader.vlrs()[1].record_id, 4);
  EXPECT_EQ(reader.vlrs()[2].user_id, "LASF_Spec");
  EXPECT_EQ(reader.vlrs()[2].record_id, 0);
  EXPECT_EQ(reader.vlrs()[2].payload.size(), 256u * 16u);
  EXPECT_EQ(lookupEntries(reader.vlrs()[2]),
            (std::map<int, std::string>{
                {1, "unlabelled"}, {2, "ground"}, {5, "tree"}, {6, "building"}, {64, "car"}}));

  ASSERT_EQ(reader.extraBytes().size(), 2u);
  const LasExtraBytesField& building = reader.extraBytesField("building_id");
  EXPECT_EQ(building.scalar(), LasExtraBytesField::Scalar::UInt32);
  EXPECT_EQ(building.byte_offset, 0u);
  EXPECT_TRUE(building.has(LasExtraBytesField::kNoData));
  EXPECT_EQ(building.no_data[0], 0.0);
  EXPECT_FALSE(building.has(LasExtraBytesField::kScale));
  const LasExtraBytesField& confidence = reader.extraBytesField("confidence");
  EXPECT_EQ(confidence.scalar(), LasExtraBytesField::Scalar::UInt8);
  EXPECT_EQ(confidence.byte_offset, 4u);

  const std::vector<LasPointRecord> records = allRecords(reader);
  ASSERT_EQ(records.size(), 2500u);
  Eigen::Vector3d low = Eigen::Vector3d::Constant(INFINITY), high = -low;
  for (std::size_t i = 0; i < records.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    const LasPointRecord& r = records[i];
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(r.position[a], points.positions[i][a], kHalfMillimetre);
    low = low.cwiseMin(r.position);
    high = high.cwiseMax(r.position);
    ASSERT_EQ(r.intensity, 0);
    ASSERT_EQ(r.return_number, 1);
    ASSERT_EQ(r.number_of_returns, 1);
    ASSERT_EQ(r.classification, classes.info(points.classes[i]).las_code);
    ASSERT_FALSE(r.synthetic || r.key_point || r.withheld || r.overlap);
    ASSERT_EQ(r.scanner_channel, 0);
    ASSERT_FALSE(r.scan_direction || r.edge_of_flight_line);
    ASSERT_EQ(r.scan_angle, 0.0);
    ASSERT_EQ(r.user_data, 0);
    ASSERT_EQ(r.point_source_id, 1);
    ASSERT_EQ(r.gps_time, 0.0);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(r.rgb[c], points.colors[i][c] * 257);
    ASSERT_EQ(r.nir, 0);
    ASSERT_EQ(r.extra_bytes.size(), 5u);
    ASSERT_EQ(reader.extraBytesValue(r, "building_id"), points.building_ids[i]);
    ASSERT_EQ(reader.extraBytesValue(r, "confidence"), points.confidences[i]);
  }
  // The header bounds are those of the written (rounded) points.
  EXPECT_EQ(h.min, low);
  EXPECT_EQ(h.max, high);

  LasReader source(path);
  PointChunk chunk;
  ASSERT_TRUE(source.read(5000, chunk));
  ASSERT_EQ(chunk.size(), 2500u);
  EXPECT_EQ(chunk.colors, points.colors);
}

TEST(LasWriter, LookupNamesOnlyTheClassesWritten) {
  testing::TempDir dir;
  const auto path = dir / "two_classes.las";
  const ClassTable classes = ClassTable::defaults();
  PointChunk points = cityPoints(10);
  for (std::size_t i = 0; i < points.size(); ++i)
    points.classes[i] = i % 2 ? classes.car() : classes.building();
  writeLas(path, points, classes);
  LasReader reader(path);
  EXPECT_EQ(lookupEntries(*reader.findVlr("LASF_Spec", 0)),
            (std::map<int, std::string>{{6, "building"}, {64, "car"}}));
}

TEST(LasWriter, NothingAppearsBeforeCommitAndNothingRemainsWithoutIt) {
  testing::TempDir dir;
  const auto path = dir / "atomic.las";
  const ClassTable classes = ClassTable::defaults();
  const PointChunk points = cityPoints(100);
  {
    LasWriter writer;
    writer.open(path, describe(points, classes));
    writer.write(points);
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  LasWriter writer;
  writer.open(path, describe(points, classes));
  writer.write(points);
  EXPECT_FALSE(std::filesystem::exists(path));
  writer.commit();
  EXPECT_EQ(LasReader(path).count(), 100u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
  EXPECT_THROW(writer.write(points), Error);
  EXPECT_THROW(writer.commit(), Error);
}

TEST(LasWriter, PointsOutsideTheInt32RangeAreAClearError) {
  testing::TempDir dir;
  const auto path = dir / "overflow.las";
  const ClassTable classes = ClassTable::defaults();
  PointChunk points = cityPoints(10);
  const PointSetDescription description = describe(points, classes);
  points.positions[7].y() += 3000000.0;  // 3000 km beyond the announced bounds
  {
    LasWriter writer;
    writer.open(path, description);
    const std::string message = errorOf([&] { writer.write(points); });
    EXPECT_EQ(message.rfind(path.string() + ": point 7 at (", 0), 0u) << message;
    EXPECT_NE(message.find("cannot be stored at scale 0.001"), std::string::npos) << message;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  points.positions[7].y() = NAN;
  LasWriter writer;
  writer.open(path, description);
  writer.write(cityPoints(10));
  EXPECT_THROW(writer.write(points), Error);
  // The failed write abandoned the file.
  EXPECT_NE(errorOf([&] { writer.commit(); }).find("a write failed"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(LasWriter, BadDescriptionsAndChunks) {
  testing::TempDir dir;
  const auto path = dir / "bad.las";
  const ClassTable classes = ClassTable::defaults();
  const PointChunk points = cityPoints(10);
  PointSetDescription no_table = describe(points, classes);
  no_table.classes = nullptr;
  EXPECT_NE(errorOf([&] { LasWriter().open(path, no_table); }).find("needs its class table"),
            std::string::npos);
  PointSetDescription no_crs = describe(points, classes);
  no_crs.crs.wkt1.clear();
  EXPECT_EQ(errorOf([&] { LasWriter().open(path, no_crs); }),
            path.string() + ": the point set has no CRS (WKT1) to record");
  PointSetDescription no_bounds = describe(points, classes);
  no_bounds.bounds.setEmpty();
  EXPECT_NE(errorOf([&] { LasWriter().open(path, no_bounds); }).find("no bounds"),
            std::string::npos);
  PointSetDescription huge = describe(points, classes);
  huge.bounds.extend(Eigen::Vector3d(806123.0 + 2200000.0, 2496543.0, 0.0));
  EXPECT_NE(errorOf([&] { LasWriter().open(path, huge); }).find("more than LAS can hold"),
            std::string::npos);

  LasWriter writer;
  writer.open(path, describe(points, classes));
  PointChunk unknown_class = points;
  unknown_class.classes[3] = 9;
  EXPECT_EQ(errorOf([&] { writer.write(unknown_class); }),
            path.string() + ": point 3 has class id 9, which is not in the class table");
  PointChunk no_labels = points;
  no_labels.confidences.clear();
  LasWriter second;
  second.open(path, describe(points, classes));
  EXPECT_NE(errorOf([&] { second.write(no_labels); }).find("lacks the announced labels"),
            std::string::npos);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(LasWriter, UnlabelledPointsWithoutColours) {
  testing::TempDir dir;
  const auto path = dir / "plain.las";
  const ClassTable classes = ClassTable::defaults();
  PointChunk points = cityPoints(20);
  points.colors.clear();
  points.classes.clear();
  points.building_ids.clear();
  points.confidences.clear();
  writeLas(path, points, classes);
  LasReader reader(path);
  EXPECT_EQ(reader.header().point_record_length, 36);
  ASSERT_EQ(reader.vlrs().size(), 1u);
  EXPECT_EQ(reader.vlrs()[0].record_id, 2112);
  EXPECT_TRUE(reader.extraBytes().empty());
  for (const auto& r : allRecords(reader)) {
    EXPECT_EQ(r.classification, 0);
    EXPECT_EQ(r.rgb, (std::array<std::uint16_t, 3>{0, 0, 0}));
    EXPECT_TRUE(r.extra_bytes.empty());
  }
}

TEST(LasWriter, EmptyPointSet) {
  testing::TempDir dir;
  const auto path = dir / "empty.las";
  const ClassTable classes = ClassTable::defaults();
  PointSetDescription description = describe(PointChunk(), classes);
  description.has_colors = description.has_labels = true;
  LasWriter writer;
  writer.open(path, description);
  writer.write(PointChunk());
  writer.commit();
  LasReader reader(path);
  EXPECT_EQ(reader.count(), 0u);
  EXPECT_EQ(reader.header().offset, Eigen::Vector3d::Zero());
  EXPECT_EQ(reader.header().min, Eigen::Vector3d::Zero());
  EXPECT_EQ(reader.header().max, Eigen::Vector3d::Zero());
  const LasVlr* lookup = reader.findVlr("LASF_Spec", 0);
  ASSERT_NE(lookup, nullptr);
  EXPECT_TRUE(lookupEntries(*lookup).empty());
}

TEST(LasWriter, HalfOfOurFileIsReportedTruncated) {
  testing::TempDir dir;
  const auto path = dir / "city.las";
  const ClassTable classes = ClassTable::defaults();
  writeLas(path, cityPoints(1000), classes);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  const std::string message = errorOf([&] { LasReader reader(path); });
  EXPECT_EQ(
      message.rfind(path.string() + ": truncated: the header announces 1000 points of 41 bytes", 0),
      0u)
      << message;
}

TEST(LasWriter, CopcReadsOurHeaderVlrsExtraBytesAndPoints) {
  testing::TempDir dir;
  const auto path = dir / "city.las";
  const ClassTable classes = ClassTable::defaults();
  const PointChunk points = cityPoints(1500);
  writeLas(path, points, classes);
  const nlohmann::json copc = testing::runLasJsCheck("check_las_copc.mjs", path, 1500);
  LasReader reader(path);
  const LasHeader& h = reader.header();

  const auto& ch = copc["header"];
  EXPECT_EQ(ch["majorVersion"], 1);
  EXPECT_EQ(ch["minorVersion"], 4);
  EXPECT_EQ(ch["headerLength"], 375);
  EXPECT_EQ(ch["pointDataRecordFormat"], 7);
  EXPECT_EQ(ch["pointDataRecordLength"], 41);
  EXPECT_EQ(ch["pointCount"], 1500);
  EXPECT_EQ(ch["pointCountByReturn"][0], 1500);
  EXPECT_EQ(ch["globalEncoding"], 16);
  EXPECT_EQ(ch["systemIdentifier"], "aerial_lift");
  EXPECT_EQ(ch["generatingSoftware"], "aerial_lift " AERIAL_LIFT_VERSION);
  EXPECT_EQ(ch["vlrCount"], 3);
  EXPECT_EQ(ch["evlrCount"], 0);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(ch["scale"][a], 0.001);
    EXPECT_EQ(ch["offset"][a], h.offset[a]);
    EXPECT_EQ(ch["min"][a], h.min[a]);
    EXPECT_EQ(ch["max"][a], h.max[a]);
    // copc computes X * scale + offset without a fused multiply-add: equal to an ulp or so.
    const auto& stats = copc["stats"][std::string(1, "XYZ"[a])];
    EXPECT_NEAR(stats["min"].get<double>(), h.min[a], 1e-9);
    EXPECT_NEAR(stats["max"].get<double>(), h.max[a], 1e-9);
  }
  ASSERT_EQ(copc["vlrs"].size(), 3u);
  EXPECT_EQ(copc["vlrs"][0]["userId"], "LASF_Projection");
  EXPECT_EQ(copc["vlrs"][0]["recordId"], 2112);
  EXPECT_EQ(copc["vlrs"][1]["userId"], "LASF_Spec");
  EXPECT_EQ(copc["vlrs"][1]["recordId"], 4);
  EXPECT_EQ(copc["vlrs"][2]["recordId"], 0);
  EXPECT_EQ(copc["wkt"], kWkt32650);
  const nlohmann::json lookup = copc["classificationLookup"];
  ASSERT_EQ(lookup.size(), 5u);
  EXPECT_EQ(lookup[4]["code"], 64);
  EXPECT_EQ(lookup[4]["description"], "car");

  const auto& eb = copc["extraBytes"];
  ASSERT_EQ(eb.size(), 2u);
  EXPECT_EQ(eb[0]["name"], "building_id");
  EXPECT_EQ(eb[0]["type"], "unsigned");
  EXPECT_EQ(eb[0]["length"], 4);
  EXPECT_EQ(eb[0]["nodata"], 0);
  EXPECT_EQ(eb[1]["name"], "confidence");
  EXPECT_EQ(eb[1]["type"], "unsigned");
  EXPECT_EQ(eb[1]["length"], 1);

  ASSERT_EQ(copc["pointCount"], 1500);
  const auto& p = copc["points"];
  for (std::size_t i = 0; i < points.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    ASSERT_NEAR(p["X"][i].get<double>(), points.positions[i].x(), kHalfMillimetre);
    ASSERT_NEAR(p["Y"][i].get<double>(), points.positions[i].y(), kHalfMillimetre);
    ASSERT_NEAR(p["Z"][i].get<double>(), points.positions[i].z(), kHalfMillimetre);
    ASSERT_EQ(p["Classification"][i], classes.info(points.classes[i]).las_code);
    ASSERT_EQ(p["building_id"][i], points.building_ids[i]);
    ASSERT_EQ(p["confidence"][i], points.confidences[i]);
    ASSERT_EQ(p["ReturnNumber"][i], 1);
    ASSERT_EQ(p["NumberOfReturns"][i], 1);
    ASSERT_EQ(p["PointSourceId"][i], 1);
    ASSERT_EQ(p["Intensity"][i], 0);
    ASSERT_EQ(p["GpsTime"][i], 0);
    ASSERT_EQ(p["Red"][i], points.colors[i][0] * 257);
    ASSERT_EQ(p["Green"][i], points.colors[i][1] * 257);
    ASSERT_EQ(p["Blue"][i], points.colors[i][2] * 257);
  }
}

TEST(LasWriter, LoadersGlReadsOurPoints) {
  testing::TempDir dir;
  const auto path = dir / "city.las";
  const ClassTable classes = ClassTable::defaults();
  const PointChunk points = cityPoints(1200);
  writeLas(path, points, classes);
  const nlohmann::json loaders = testing::runLasJsCheck("check_las_loaders.mjs", path, 1200);
  EXPECT_EQ(loaders["count"], 1200);
  EXPECT_EQ(loaders["header"]["pointsFormatId"], 7);
  EXPECT_EQ(loaders["header"]["pointsStructSize"], 41);
  EXPECT_EQ(loaders["header"]["versionAsString"], "1.4");
  const auto& p = loaders["points"];
  ASSERT_EQ(p.size(), 1200u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    for (int a = 0; a < 3; ++a)
      ASSERT_NEAR(p[i]["position"][a].get<double>(), points.positions[i][a], kHalfMillimetre);
    ASSERT_EQ(p[i]["classification"], classes.info(points.classes[i]).las_code);
    // loaders.gl turns 16-bit colours to 8 bits by / 256: (c * 257) / 256 truncates back to c.
    for (int c = 0; c < 3; ++c) ASSERT_EQ(p[i]["color"][c], points.colors[i][c]);
  }
}

}  // namespace
}  // namespace aerial_lift
