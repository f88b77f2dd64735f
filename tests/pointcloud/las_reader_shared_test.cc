// Our LAS reader on the real files of ../shared/data/las/valid (PDAL's test data).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "aerial_lift/pointcloud/las_reader.h"
#include "las_test_files.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::sharedLas;

std::set<int> classesOf(LasReader& reader) {
  std::set<int> classes;
  std::vector<LasPointRecord> records;
  while (reader.readRecords(5000, records))
    for (const auto& r : records) classes.insert(r.classification);
  return classes;
}

// Every file's points lie within its header bounds (to one scale step), except the one point of
// spurious.las that PDAL put outside them on purpose.
TEST(LasReaderShared, ReadsEveryValidFileWithTheCountAndBoundsOfItsHeader) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(testing::sharedDir() / "data/las/valid")) {
    if (entry.path().extension() != ".las") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    LasReader reader(entry.path());
    const LasHeader& h = reader.header();
    const Eigen::Vector3d step = h.scale.cwiseAbs() * 1.0001;
    Eigen::Vector3d low = Eigen::Vector3d::Constant(INFINITY), high = -low;
    std::uint64_t count = 0;
    std::vector<Eigen::Vector3d> outside;
    std::vector<LasPointRecord> records;
    while (reader.readRecords(4096, records)) {
      for (const auto& r : records) {
        const bool inside = (r.position.array() >= (h.min - step).array()).all() &&
                            (r.position.array() <= (h.max + step).array()).all();
        if (!inside) {
          outside.push_back(r.position);
          continue;
        }
        low = low.cwiseMin(r.position);
        high = high.cwiseMax(r.position);
      }
      count += records.size();
    }
    EXPECT_EQ(count, h.pointCount());
    EXPECT_EQ(count, reader.count());
    if (name == "spurious.las") {
      ASSERT_EQ(outside.size(), 1u);
      EXPECT_DOUBLE_EQ(outside[0].x(), -124.0687348);
    } else {
      EXPECT_TRUE(outside.empty());
    }
    if (count == 0) continue;
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(low[a], h.min[a], step[a]) << "axis " << a;
      EXPECT_NEAR(high[a], h.max[a], step[a]) << "axis " << a;
    }
  }
  EXPECT_EQ(files, 13);
}

TEST(LasReaderShared, PointSourceYieldsTheRecordPositionsInChunks) {
  LasReader records_reader(sharedLas("valid", "autzen_trim.las"));
  LasReader chunk_reader(sharedLas("valid", "autzen_trim.las"));
  EXPECT_TRUE(chunk_reader.hasColors());
  EXPECT_FALSE(chunk_reader.hasNormals());
  std::vector<LasPointRecord> records;
  PointChunk chunk;
  std::uint64_t total = 0;
  while (chunk_reader.read(7000, chunk)) {
    ASSERT_LE(chunk.size(), 7000u);
    ASSERT_TRUE(records_reader.readRecords(chunk.size(), records));
    ASSERT_EQ(records.size(), chunk.size());
    EXPECT_TRUE(chunk.classes.empty());
    EXPECT_TRUE(chunk.normals.empty());
    ASSERT_EQ(chunk.colors.size(), chunk.size());
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      ASSERT_EQ(chunk.positions[i], records[i].position);
      // autzen's colours are 8-bit values (at most 236): taken as they are.
      for (int c = 0; c < 3; ++c) ASSERT_EQ(chunk.colors[i][c], records[i].rgb[c]);
    }
    total += chunk.size();
  }
  EXPECT_EQ(total, 110000u);
  EXPECT_FALSE(records_reader.readRecords(10, records));
  EXPECT_TRUE(records.empty());
}

TEST(LasReaderShared, SixteenBitColoursAreDividedBy257) {
  LasReader records_reader(sharedLas("valid", "warsaw_small.las"));
  LasReader chunk_reader(sharedLas("valid", "warsaw_small.las"));
  std::vector<LasPointRecord> records;
  ASSERT_TRUE(records_reader.readRecords(3000, records));
  PointChunk chunk;
  ASSERT_TRUE(chunk_reader.read(3000, chunk));
  ASSERT_EQ(chunk.size(), 3000u);
  std::uint16_t largest = 0;
  for (std::size_t i = 0; i < chunk.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      largest = std::max(largest, records[i].rgb[c]);
      ASSERT_EQ(chunk.colors[i][c], std::lround(records[i].rgb[c] / 257.0));
    }
  EXPECT_EQ(largest, 53760);
}

TEST(LasReaderShared, HeaderFieldsOfLas12AndLas14Files) {
  LasReader autzen(sharedLas("valid", "autzen_trim.las"));
  const LasHeader& a = autzen.header();
  EXPECT_EQ(a.version_minor, 2);
  EXPECT_EQ(a.point_format, 3);
  EXPECT_EQ(a.point_record_length, 34);
  EXPECT_EQ(a.system_identifier, "PDAL");
  EXPECT_EQ(a.generating_software, "PDAL 1.0.0 (9e8465)");
  EXPECT_EQ(a.pointsByReturn()[0], 99257u);
  EXPECT_EQ(a.pointsByReturn()[3], 99u);
  EXPECT_EQ(a.scale, Eigen::Vector3d(0.01, 0.01, 0.01));
  EXPECT_DOUBLE_EQ(a.max.x(), 637179.22);
  EXPECT_EQ(autzen.vlrs().size(), 5u);
  EXPECT_EQ(autzen.vlrs()[3].user_id, "LASF_Projection");
  EXPECT_EQ(autzen.vlrs()[3].record_id, 2112);
  EXPECT_EQ(autzen.vlrs()[3].description, "OGC Tranformation Record");
  EXPECT_EQ(autzen.vlrs()[3].payload.size(), 593u);
  EXPECT_EQ(classesOf(autzen), (std::set<int>{1, 2}));

  LasReader test14(sharedLas("valid", "test1_4.las"));
  const LasHeader& t = test14.header();
  EXPECT_EQ(t.version_minor, 4);
  EXPECT_EQ(t.point_format, 6);
  EXPECT_EQ(t.header_size, 375);
  EXPECT_EQ(t.global_encoding, 17);
  EXPECT_EQ(t.point_count, 1000u);
  EXPECT_EQ(t.legacy_point_count, 1000u);
  EXPECT_EQ(t.points_by_return[1], 23u);
  EXPECT_EQ(t.generating_software, "Global Mapper");
  EXPECT_EQ(t.evlr_count, 0u);
  EXPECT_DOUBLE_EQ(t.offset.x(), 1692500.352);
  EXPECT_FALSE(test14.hasColors());
  EXPECT_NE(test14.crs().wkt.find("AUTHORITY[\"EPSG\",\"5703\"]"), std::string::npos);
}

TEST(LasReaderShared, ClassesOfTheSurveys) {
  LasReader mvk(sharedLas("valid", "mvk-thin.las"));
  EXPECT_EQ(classesOf(mvk), (std::set<int>{1, 2, 4, 5, 9, 12}));
  LasReader warsaw(sharedLas("valid", "warsaw_small.las"));
  EXPECT_EQ(classesOf(warsaw), (std::set<int>{0, 2, 3, 4, 5}));
}

TEST(LasReaderShared, CrsFromGeoTiffKeysOrWkt) {
  const auto epsgOf = [](const std::string& name) {
    return LasReader(sharedLas("valid", name)).crs().epsg;
  };
  EXPECT_EQ(epsgOf("utm17.las"), 32617);     // ProjectedCSTypeGeoKey
  EXPECT_EQ(epsgOf("4_6_crop.las"), 2903);   // ProjectedCSTypeGeoKey
  EXPECT_EQ(epsgOf("mvk-thin.las"), 26995);  // projected wins over GeographicTypeGeoKey 4269
  EXPECT_EQ(epsgOf("epsg_4326.las"), 4326);  // GeographicTypeGeoKey
  EXPECT_EQ(epsgOf("no-points.las"), 4269);
  // autzen: the keys say "user-defined" (32767) and the WKT has no top-level AUTHORITY.
  LasReader autzen(sharedLas("valid", "autzen_trim.las"));
  ASSERT_TRUE(autzen.crs().geotiff.has_value());
  EXPECT_EQ(autzen.crs().geotiff->shortValue(GeoTiffKeys::kProjectedCsType), 32767);
  EXPECT_EQ(autzen.crs().epsg, 0);
  EXPECT_EQ(autzen.crs().wkt.rfind("PROJCS[\"NAD_1983_HARN_Lambert_Conformal_Conic\"", 0), 0u);
  LasReader utm17(sharedLas("valid", "utm17.las"));
  EXPECT_NE(utm17.crs().geotiff->ascii.find("UTM"), std::string::npos)
      << utm17.crs().geotiff->ascii;
  LasReader autzen7(sharedLas("valid", "autzen_trim_7.las"));
  EXPECT_FALSE(autzen7.crs().geotiff.has_value());
  EXPECT_EQ(autzen7.header().global_encoding & kLasGlobalEncodingWkt, kLasGlobalEncodingWkt);
  EXPECT_EQ(autzen7.crs().wkt.back(), ']');
}

TEST(LasReaderShared, ExtraBytesDescriptorsAndValues) {
  LasReader extra(sharedLas("valid", "extrabytes.las"));
  const auto& fields = extra.extraBytes();
  ASSERT_EQ(fields.size(), 5u);
  EXPECT_EQ(fields[0].name, "Colors");
  EXPECT_EQ(fields[0].data_type, 23);  // 3 x uint16
  EXPECT_EQ(fields[0].scalar(), LasExtraBytesField::Scalar::UInt16);
  EXPECT_EQ(fields[0].elementCount(), 3);
  EXPECT_EQ(fields[0].size(), 6u);
  EXPECT_EQ(fields[1].name, "Reserved");
  EXPECT_EQ(fields[1].data_type, 0);  // undocumented, options = byte count
  EXPECT_EQ(fields[1].size(), 7u);
  EXPECT_EQ(fields[2].name, "Flags");
  EXPECT_EQ(fields[2].elementCount(), 2);
  EXPECT_EQ(fields[2].byte_offset, 13u);
  EXPECT_EQ(fields[3].name, "Intensity");
  EXPECT_EQ(fields[3].description, "Brightness");
  EXPECT_EQ(fields[3].scalar(), LasExtraBytesField::Scalar::UInt32);
  EXPECT_EQ(fields[4].name, "Time");
  EXPECT_EQ(fields[4].scalar(), LasExtraBytesField::Scalar::UInt64);
  EXPECT_EQ(fields[4].byte_offset, 19u);
  EXPECT_THROW(extra.extraBytesField("nothing"), Error);

  // The file is simple.las with its own fields copied into extra bytes.
  LasReader simple(sharedLas("valid", "simple.las"));
  std::vector<LasPointRecord> with_extra, plain;
  ASSERT_TRUE(extra.readRecords(2000, with_extra));
  ASSERT_TRUE(simple.readRecords(2000, plain));
  ASSERT_EQ(with_extra.size(), 1065u);
  ASSERT_EQ(plain.size(), 1065u);
  for (std::size_t i = 0; i < plain.size(); ++i) {
    const LasPointRecord& e = with_extra[i];
    ASSERT_EQ(e.extra_bytes.size(), 27u);
    ASSERT_EQ(e.position, plain[i].position);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(extra.extraBytesValue(e, "Colors", c), plain[i].rgb[c]);
    ASSERT_EQ(extra.extraBytesValue(e, "Intensity"), plain[i].intensity);
    ASSERT_EQ(extra.extraBytesValue(e, "Flags", 0), plain[i].return_number);
    ASSERT_EQ(extra.extraBytesValue(e, "Flags", 1), plain[i].number_of_returns);
    ASSERT_EQ(extra.extraBytesValue(e, "Time"), std::floor(plain[i].gps_time));
  }
  EXPECT_THROW(extra.extraBytesValue(with_extra[0], "Reserved"), Error);
  EXPECT_THROW(extra.extraBytesValue(with_extra[0], "Colors", 3), Error);
}

TEST(LasReaderShared, FileWithoutPoints) {
  LasReader reader(sharedLas("valid", "no-points.las"));
  EXPECT_EQ(reader.count(), 0u);
  PointChunk chunk;
  EXPECT_FALSE(reader.read(100, chunk));
  EXPECT_TRUE(chunk.empty());
}

}  // namespace
}  // namespace aerial_lift
