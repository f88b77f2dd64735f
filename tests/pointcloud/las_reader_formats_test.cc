// Our LAS reader on small synthetic files of every point format 0-10 and LAS version 1.0-1.4, whose
// records are packed here by hand after the tables of the LAS 1.4 R15 specification.
#include <gtest/gtest.h>

#include <cmath>

#include "aerial_lift/pointcloud/las_reader.h"
#include "las_test_files.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::Bytes;
using testing::patch;

const char* const kWkt32650 =
    "PROJCS[\"WGS 84 / UTM zone 50N\",GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\","
    "6378137,298.257223563,AUTHORITY[\"EPSG\",\"7030\"]],AUTHORITY[\"EPSG\",\"6326\"]],PRIMEM["
    "\"Greenwich\",0,AUTHORITY[\"EPSG\",\"8901\"]],UNIT[\"degree\",0.0174532925199433,AUTHORITY["
    "\"EPSG\",\"9122\"]],AUTHORITY[\"EPSG\",\"4326\"]],PROJECTION[\"Transverse_Mercator\"],"
    "PARAMETER[\"latitude_of_origin\",0],PARAMETER[\"central_meridian\",117],PARAMETER["
    "\"scale_factor\",0.9996],PARAMETER[\"false_easting\",500000],PARAMETER[\"false_northing\",0],"
    "UNIT[\"metre\",1,AUTHORITY[\"EPSG\",\"9001\"]],AXIS[\"Easting\",EAST],AXIS[\"Northing\","
    "NORTH],AUTHORITY[\"EPSG\",\"32650\"]]";

struct FormatFacts {
  int format;
  int size;  // bytes of the standard fields
  int gps;   // offsets, -1 when absent
  int rgb;
  int nir;
  int wave;
};

// LAS 1.4 R15 tables 7-17.
const FormatFacts kFormats[] = {
    {0, 20, -1, -1, -1, -1}, {1, 28, 20, -1, -1, -1},  {2, 26, -1, 20, -1, -1},
    {3, 34, 20, 28, -1, -1}, {4, 57, 20, -1, -1, 28},  {5, 63, 20, 28, -1, 34},
    {6, 30, 22, -1, -1, -1}, {7, 36, 22, 30, -1, -1},  {8, 38, 22, 30, 36, -1},
    {9, 59, 22, -1, -1, 30}, {10, 67, 22, 30, 36, 38},
};

constexpr int kExtra = 3;  // int16 "height_cm" (scale 0.01, offset 100) + uint8 "tag"

LasVlr extraBytesVlr() {
  Bytes payload(2 * 192, 0);
  payload[2] = 4;           // int16
  payload[3] = 1 | 8 | 16;  // no_data, scale, offset
  std::memcpy(payload.data() + 4, "height_cm", 9);
  patch<std::int64_t>(payload, 40, -32768);
  patch<double>(payload, 112, 0.01);
  patch<double>(payload, 136, 100.0);
  std::memcpy(payload.data() + 160, "height above 100 m", 18);
  payload[192 + 2] = 1;  // uint8
  std::memcpy(payload.data() + 192 + 4, "tag", 3);
  return LasVlr{"LASF_Spec", 4, "Extra Bytes Record", payload, false};
}

Bytes packRecords(const FormatFacts& f, int count) {
  const int length = f.size + kExtra;
  Bytes records(static_cast<std::size_t>(length) * count, 0);
  for (int i = 0; i < count; ++i) {
    const std::size_t at = static_cast<std::size_t>(length) * i;
    auto put = [&](int offset, auto value) { patch(records, at + offset, value); };
    put(0, std::int32_t(1000 + i));
    put(4, std::int32_t(-2000 - i));
    put(8, std::int32_t(300 + i));
    put(12, std::uint16_t(1234 + i));
    if (f.format < 6) {
      put(14, std::uint8_t(2 | 3 << 3 | 1 << 6 | (i & 1) << 7));
      put(15, std::uint8_t(17 | 1 << 5 | (i & 1) << 6 | 1 << 7));
      put(16, std::int8_t(-12));
      put(17, std::uint8_t(77));
      put(18, std::uint16_t(4321));
    } else {
      put(14, std::uint8_t(9 | 12 << 4));
      put(15, std::uint8_t(0b1101 | 2 << 4 | 1 << 6));
      put(16, std::uint8_t(200));
      put(17, std::uint8_t(77));
      put(18, std::int16_t(-1500));
      put(20, std::uint16_t(4321));
    }
    if (f.gps >= 0) put(f.gps, 123456.789 + i);
    if (f.rgb >= 0) {
      put(f.rgb, std::uint16_t(65535));
      put(f.rgb + 2, std::uint16_t(257 * 10));
      put(f.rgb + 4, std::uint16_t(i));
    }
    if (f.nir >= 0) put(f.nir, std::uint16_t(999));
    if (f.wave >= 0) std::memset(records.data() + at + f.wave, 0xEE, 29);
    put(f.size, std::int16_t(i == 0 ? 2550 : -32768));
    put(f.size + 2, std::uint8_t(40 + i));
  }
  return records;
}

LasHeader headerFor(const FormatFacts& f) {
  LasHeader h;
  h.version_minor = f.format >= 6 ? 4 : f.format >= 4 ? 3 : f.format >= 2 ? 2 : 0;
  h.point_format = static_cast<std::uint8_t>(f.format);
  h.point_record_length = static_cast<std::uint16_t>(f.size + kExtra);
  h.scale = {0.01, 0.02, 0.5};
  h.offset = {100.0, 200.0, -5.0};
  h.system_identifier = "hand-packed";
  h.generating_software = "las_reader_formats_test";
  return h;
}

TEST(LasReaderFormats, EveryFieldOfEveryPointFormat) {
  testing::TempDir dir;
  for (const FormatFacts& f : kFormats) {
    SCOPED_TRACE("point format " + std::to_string(f.format));
    const auto path = dir / ("format" + std::to_string(f.format) + ".las");
    testing::writeBytes(path,
                        testing::assembleLas(headerFor(f), {extraBytesVlr()}, packRecords(f, 2)));
    LasReader reader(path);
    EXPECT_EQ(reader.layout().size, f.size);
    EXPECT_EQ(reader.header().header_size, f.format >= 6 ? 375 : f.format >= 4 ? 235 : 227);
    EXPECT_EQ(reader.header().generating_software, "las_reader_formats_test");
    EXPECT_EQ(reader.count(), 2u);
    EXPECT_EQ(reader.hasColors(), f.rgb >= 0);
    std::vector<LasPointRecord> records;
    ASSERT_TRUE(reader.readRecords(10, records));
    ASSERT_EQ(records.size(), 2u);
    for (int i = 0; i < 2; ++i) {
      SCOPED_TRACE("record " + std::to_string(i));
      const LasPointRecord& r = records[i];
      EXPECT_DOUBLE_EQ(r.position.x(), (1000 + i) * 0.01 + 100.0);
      EXPECT_DOUBLE_EQ(r.position.y(), (-2000 - i) * 0.02 + 200.0);
      EXPECT_DOUBLE_EQ(r.position.z(), (300 + i) * 0.5 - 5.0);
      EXPECT_EQ(r.intensity, 1234 + i);
      EXPECT_EQ(r.user_data, 77);
      EXPECT_EQ(r.point_source_id, 4321);
      if (f.format < 6) {
        EXPECT_EQ(r.return_number, 2);
        EXPECT_EQ(r.number_of_returns, 3);
        EXPECT_TRUE(r.scan_direction);
        EXPECT_EQ(r.edge_of_flight_line, i == 1);
        EXPECT_EQ(r.classification, 17);
        EXPECT_TRUE(r.synthetic);
        EXPECT_EQ(r.key_point, i == 1);
        EXPECT_TRUE(r.withheld);
        EXPECT_FALSE(r.overlap);
        EXPECT_EQ(r.scan_angle, -12.0);
      } else {
        EXPECT_EQ(r.return_number, 9);
        EXPECT_EQ(r.number_of_returns, 12);
        EXPECT_TRUE(r.synthetic);
        EXPECT_FALSE(r.key_point);
        EXPECT_TRUE(r.withheld);
        EXPECT_TRUE(r.overlap);
        EXPECT_EQ(r.scanner_channel, 2);
        EXPECT_TRUE(r.scan_direction);
        EXPECT_FALSE(r.edge_of_flight_line);
        EXPECT_EQ(r.classification, 200);
        EXPECT_NEAR(r.scan_angle, -9.0, 1e-12);
      }
      EXPECT_EQ(r.gps_time, f.gps >= 0 ? 123456.789 + i : 0.0);
      const std::array<std::uint16_t, 3> rgb{65535, 2570, static_cast<std::uint16_t>(i)};
      EXPECT_EQ(r.rgb, f.rgb >= 0 ? rgb : (std::array<std::uint16_t, 3>{0, 0, 0}));
      EXPECT_EQ(r.nir, f.nir >= 0 ? 999 : 0);
      ASSERT_EQ(r.extra_bytes.size(), static_cast<std::size_t>(kExtra));
      EXPECT_EQ(reader.extraBytesValue(r, "tag"), 40 + i);
      EXPECT_DOUBLE_EQ(reader.extraBytesValue(r, "height_cm"), i == 0 ? 125.5 : -227.68);
    }
    const LasExtraBytesField& height = reader.extraBytesField("height_cm");
    EXPECT_TRUE(height.has(LasExtraBytesField::kNoData));
    EXPECT_EQ(height.no_data[0], -32768.0);
    EXPECT_EQ(height.description, "height above 100 m");
    EXPECT_EQ(reader.extraBytesField("tag").byte_offset, 2u);
    if (f.rgb >= 0) {
      // 65535 > 255: the file's colours are 16-bit and divided by 257.
      LasReader colours(path);
      PointChunk chunk;
      ASSERT_TRUE(colours.read(10, chunk));
      EXPECT_EQ(chunk.colors[0], (Rgb8{255, 10, 0}));
    }
  }
}

TEST(LasReaderFormats, SmallChunksGiveWhatOneLargeReadGives) {
  testing::TempDir dir;
  const auto path = dir / "many.las";
  testing::writeBytes(path, testing::assembleLas(headerFor(kFormats[3]), {extraBytesVlr()},
                                                 packRecords(kFormats[3], 50)));
  LasReader whole(path), pieces(path);
  std::vector<LasPointRecord> all, piece;
  ASSERT_TRUE(whole.readRecords(1000, all));
  ASSERT_EQ(all.size(), 50u);
  std::size_t at = 0;
  while (pieces.readRecords(7, piece)) {
    EXPECT_LE(piece.size(), 7u);
    for (const auto& r : piece) {
      EXPECT_EQ(r.position, all[at].position);
      EXPECT_EQ(r.gps_time, all[at].gps_time);
      EXPECT_EQ(r.extra_bytes, all[at].extra_bytes);
      ++at;
    }
  }
  EXPECT_EQ(at, 50u);
}

TEST(LasReaderFormats, WktInAnEvlrAndItsEpsg) {
  testing::TempDir dir;
  const auto path = dir / "evlr.las";
  const std::string wkt = kWkt32650;
  LasVlr evlr{"LASF_Projection", 2112, "OGC WKT", Bytes(wkt.begin(), wkt.end()), true};
  evlr.payload.push_back(0);
  LasVlr other{"someone", 7, "private", Bytes{1, 2, 3}, false};
  LasHeader header = headerFor(kFormats[7]);
  header.global_encoding = kLasGlobalEncodingWkt;
  testing::writeBytes(path, testing::assembleLas(header, {other, extraBytesVlr()},
                                                 packRecords(kFormats[7], 3), {evlr}));
  LasReader reader(path);
  EXPECT_EQ(reader.header().evlr_count, 1u);
  ASSERT_EQ(reader.vlrs().size(), 3u);
  EXPECT_FALSE(reader.vlrs()[0].extended);
  EXPECT_EQ(reader.vlrs()[0].payload, (Bytes{1, 2, 3}));
  EXPECT_TRUE(reader.vlrs()[2].extended);
  EXPECT_EQ(reader.findVlr("someone", 7), &reader.vlrs()[0]);
  EXPECT_EQ(reader.findVlr("someone", 8), nullptr);
  EXPECT_EQ(reader.crs().wkt, wkt);
  EXPECT_EQ(reader.crs().epsg, 32650);  // the top-level AUTHORITY, not GEOGCS's 4326
  std::vector<LasPointRecord> records;
  ASSERT_TRUE(reader.readRecords(10, records));
  EXPECT_EQ(records.size(), 3u);
}

TEST(LasReaderFormats, EvlrPayloadPastTheEndOfTheFile) {
  testing::TempDir dir;
  const auto path = dir / "evlr.las";
  LasVlr evlr{"LASF_Projection", 2112, "OGC WKT", Bytes(100, 'x'), true};
  Bytes bytes =
      testing::assembleLas(headerFor(kFormats[6]), {}, packRecords(kFormats[6], 2), {evlr});
  bytes.resize(bytes.size() - 1);
  testing::writeBytes(path, bytes);
  try {
    LasReader reader(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() +
                  ": EVLR 1 of 1 (LASF_Projection 2112) claims 100 bytes, past the "
                  "end of the file (" +
                  std::to_string(bytes.size()) + ")");
  }
}

TEST(LasReaderFormats, HeaderEncodingRoundTripsEveryField) {
  LasHeader h;
  h.file_source_id = 12;
  h.global_encoding = 17;
  for (int i = 0; i < 16; ++i) h.project_guid[i] = static_cast<std::uint8_t>(i * 7);
  h.system_identifier = "system";
  h.generating_software = std::string(32, 's');
  h.creation_day_of_year = 200;
  h.creation_year = 2024;
  h.point_format = 8;
  h.point_record_length = 40;
  h.legacy_points_by_return = {1, 2, 3, 4, 5};
  h.scale = {0.1, 0.2, 0.3};
  h.offset = {-1, -2, -3};
  h.min = {1, 2, 3};
  h.max = {4, 5, 6};
  h.waveform_data_offset = 77;
  for (int r = 0; r < 15; ++r) h.points_by_return[r] = 100 + r;
  testing::TempDir dir;
  const auto path = dir / "header.las";
  testing::writeBytes(path, testing::assembleLas(h, {}, Bytes(40 * 5, 0)));
  LasReader reader(path);
  const LasHeader& r = reader.header();
  EXPECT_EQ(r.file_source_id, 12);
  EXPECT_EQ(r.global_encoding, 17);
  EXPECT_EQ(r.project_guid, h.project_guid);
  EXPECT_EQ(r.system_identifier, "system");
  EXPECT_EQ(r.generating_software, h.generating_software);
  EXPECT_EQ(r.creation_day_of_year, 200);
  EXPECT_EQ(r.creation_year, 2024);
  EXPECT_EQ(r.point_format, 8);
  EXPECT_EQ(r.point_record_length, 40);
  EXPECT_EQ(r.legacy_point_count, 5u);
  EXPECT_EQ(r.point_count, 5u);
  EXPECT_EQ(r.legacy_points_by_return, h.legacy_points_by_return);
  EXPECT_EQ(r.points_by_return, h.points_by_return);
  EXPECT_EQ(r.pointsByReturn(), h.points_by_return);
  EXPECT_EQ(r.scale, h.scale);
  EXPECT_EQ(r.offset, h.offset);
  EXPECT_EQ(r.min, h.min);
  EXPECT_EQ(r.max, h.max);
  EXPECT_EQ(r.waveform_data_offset, 77u);
  h.generating_software += "!";
  EXPECT_THROW(encodeLasHeader(h), Error);
}

TEST(LasGeoTiffKeys, DecodesTheDirectoryAndRejectsAShortOne) {
  Bytes directory(8 + 2 * 8, 0);
  const std::uint16_t words[] = {1, 1, 0, 2, 1024, 0, 1, 2, 2048, 0, 1, 4326};
  std::memcpy(directory.data(), words, sizeof(words));
  Bytes doubles(16, 0);
  patch(doubles, 8, 6378137.0);
  const std::string ascii = "WGS 84|";
  const GeoTiffKeys keys =
      parseGeoTiffKeys(directory, doubles, Bytes(ascii.begin(), ascii.end()), "f.las");
  EXPECT_EQ(keys.keys.size(), 2u);
  EXPECT_EQ(keys.shortValue(1024), 2);
  EXPECT_EQ(keys.epsg(), 4326);
  EXPECT_EQ(keys.doubles, (std::vector<double>{0.0, 6378137.0}));
  EXPECT_EQ(keys.ascii, ascii);
  directory.resize(20);
  try {
    parseGeoTiffKeys(directory, {}, {}, "f.las");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "f.las: GeoTIFF key directory announces 2 keys but holds 1");
  }
}

TEST(LasGeoTiffKeys, VerticalKeysOfAnEllipsoidMeanEllipsoidalHeights) {
  GeoTiffKeys keys;
  keys.keys = {{GeoTiffKeys::kProjectedCsType, 0, 1, 32631}, {GeoTiffKeys::kVerticalCsType, 0, 1, 5030}};
  EXPECT_EQ(keys.verticalEpsg(), 0);  // WGS 84 ellipsoid heights, as LAStools writes them
  keys.keys.back().value = 5709;      // NAP height: an EPSG vertical CRS
  EXPECT_EQ(keys.verticalEpsg(), 5709);
}

}  // namespace
}  // namespace aerial_lift
