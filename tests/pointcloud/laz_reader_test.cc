// Reading LAZ files: the real AHN3 tile (LAS 1.2, point format 1) against its LAS twin and against
// npm laz-perf's decoding of the same file; bad LAZ files give one-line errors.
#include <gtest/gtest.h>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/pointcloud/laz/laz_record_reader.h"
#include "js_check.h"
#include "las_test_files.h"
#include "laz_test_records.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::Bytes;

std::filesystem::path ahn3(const std::string& extension) {
  return testing::sharedDir() / "data" / "real" / "delft" / ("ahn3_delft_east" + extension);
}

Bytes allRawRecords(LasReader& reader, std::size_t piece = 70000) {
  Bytes all, chunk;
  while (reader.readRawRecords(piece, chunk)) all.insert(all.end(), chunk.begin(), chunk.end());
  return all;
}

TEST(LazReader, Ahn3DecodesToItsLasTwinAndToLazPerfsPoints) {
  LasReader laz(ahn3(".laz"));
  LasReader las(ahn3(".las"));
  EXPECT_TRUE(laz.header().laz_compressed);
  EXPECT_EQ(laz.header().point_format, 1);
  EXPECT_EQ(laz.count(), 208432u);
  ASSERT_NE(laz.laz(), nullptr);
  EXPECT_EQ(laz.laz()->chunks().size(), 5u);  // 50 000 points a chunk
  EXPECT_EQ(laz.crs().epsg, las.crs().epsg);

  const Bytes ours = allRawRecords(laz);
  EXPECT_EQ(ours, allRawRecords(las));
  // One request for the whole file: its chunks decoded side by side.
  LasReader whole(ahn3(".laz"));
  EXPECT_EQ(allRawRecords(whole, 1u << 20), ours);

  testing::TempDir dir;
  const nlohmann::json result =
      testing::runJsCheck("decode_laz.mjs", {ahn3(".laz").string(), (dir / "lazperf.bin").string()});
  EXPECT_EQ(result["points"], 208432);
  EXPECT_EQ(result["format"], 1);
  EXPECT_EQ(testing::readBytes(dir / "lazperf.bin"), ours);
}

TEST(LazReader, PointsAndRecordsReadAsFromLas) {
  LasReader laz(ahn3(".laz"));
  LasReader las(ahn3(".las"));
  PointChunk a, b;
  std::vector<std::uint8_t> codes_a, codes_b;
  std::size_t total = 0;
  while (laz.read(33333, a, codes_a)) {
    ASSERT_TRUE(las.read(33333, b, codes_b));
    ASSERT_EQ(a.positions, b.positions);
    ASSERT_EQ(codes_a, codes_b);
    total += a.size();
  }
  EXPECT_EQ(total, 208432u);
}

TEST(LazReader, EveryChunkCanBeReachedDirectly) {
  // Reads chunk by chunk in reverse order, each from a point inside it: random access by chunk.
  LasReader las(ahn3(".las"));
  const Bytes all = allRawRecords(las);
  BinaryReader file(ahn3(".laz"));
  const LasHeader header = readLasHeader(file);
  LasReader laz(ahn3(".laz"));
  LazRecordReader records(file, header, laz.vlrs());
  const std::size_t length = header.point_record_length;
  for (std::uint64_t first : {200000u, 150001u, 99999u, 50000u, 7u}) {
    Bytes some(1000 * length);
    records.read(first, 1000, some.data());
    EXPECT_EQ(some, Bytes(all.begin() + first * length, all.begin() + (first + 1000) * length))
        << "from point " << first;
  }
}

// Files that laz-perf's own encoder wrote (tests/data/laz/README.md): our decoding is the points
// that went in, and what laz-perf decodes.
TEST(LazReader, FilesOfLazPerfsEncoderDecodeToTheirPoints) {
  testing::TempDir dir;
  const std::pair<int, int> formats[] = {{0, 0}, {1, 0}, {2, 0}, {3, 4}, {6, 0}, {7, 3}, {8, 2}};
  for (const auto& [format, extra] : formats) {
    SCOPED_TRACE("format " + std::to_string(format));
    const auto path = std::filesystem::path("tests/data/laz") /
                      ("lazperf_format_" + std::to_string(format) + ".laz");
    LasReader reader(path);
    EXPECT_EQ(reader.header().point_format, format);
    EXPECT_EQ(reader.laz()->chunks().size(), 3u);
    const Bytes ours = allRawRecords(reader, 1000);
    EXPECT_EQ(ours, testing::lidarLikeRecords(format, extra, 6000, 100 + format));
    testing::runJsCheck("decode_laz.mjs", {path.string(), (dir / "lazperf.bin").string()});
    EXPECT_EQ(testing::readBytes(dir / "lazperf.bin"), ours);
  }
}

// Files of every format we compress, written by us, several chunks each (one short), read by us
// and by laz-perf: the same records as went in.
TEST(LazReader, OurFilesOfEveryFormatDecodeWithLazPerfAndWithUs) {
  testing::TempDir dir;
  for (int format : {0, 1, 2, 3, 6, 7, 8}) {
    for (int extra : {0, 5}) {
      SCOPED_TRACE("format " + std::to_string(format) + ", " + std::to_string(extra) + " extra bytes");
      const Bytes records = testing::lidarLikeRecords(format, extra, 12345, 21 + format);
      const auto path = dir / ("format_" + std::to_string(format) + ".laz");
      testing::writeBytes(path, testing::assembleLaz(format, extra, records, 5000));
      LasReader reader(path);
      ASSERT_EQ(reader.laz()->chunks().size(), 3u);
      EXPECT_EQ(allRawRecords(reader, 4000), records);
      const nlohmann::json result =
          testing::runJsCheck("decode_laz.mjs", {path.string(), (dir / "lazperf.bin").string()});
      EXPECT_EQ(result["points"], 12345);
      EXPECT_EQ(result["format"], format);
      EXPECT_EQ(testing::readBytes(dir / "lazperf.bin"), records);
    }
  }
}

// A writer that could not seek back leaves -1 as the table's offset and puts the offset in the
// file's last 8 bytes (LASzip's convention).
TEST(LazReader, TheChunkTableOffsetCanComeAtTheEndOfTheFile) {
  testing::TempDir dir;
  Bytes bytes = testing::readBytes(ahn3(".laz"));
  const std::uint32_t points_at = 329;
  std::int64_t offset;
  std::memcpy(&offset, bytes.data() + points_at, 8);
  testing::patch<std::int64_t>(bytes, points_at, -1);
  bytes.resize(bytes.size() + 8);
  testing::patch<std::int64_t>(bytes, bytes.size() - 8, offset);
  testing::writeBytes(dir / "streamed.laz", bytes);
  LasReader streamed(dir / "streamed.laz");
  LasReader las(ahn3(".las"));
  EXPECT_EQ(allRawRecords(streamed), allRawRecords(las));
}

std::string errorOf(const std::filesystem::path& path) {
  try {
    LasReader reader(path);
    std::vector<std::uint8_t> records;
    while (reader.readRawRecords(100000, records)) {
    }
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LazReader, BrokenFilesGiveOneLineErrorsNamingTheFile) {
  testing::TempDir dir;
  const Bytes good = testing::readBytes(ahn3(".laz"));
  const std::uint32_t points_at = 329;  // the LAZ's offset to point data
  const auto table_offset = [&good] {
    std::int64_t offset;
    std::memcpy(&offset, good.data() + points_at, 8);
    return offset;
  }();
  struct Case {
    std::string name;
    Bytes bytes;
    std::string message;
  };
  std::vector<Case> cases;
  cases.push_back({"truncated.laz", Bytes(good.begin(), good.begin() + good.size() / 2),
                   "chunk table offset"});
  Bytes bad_offset = good;
  testing::patch<std::int64_t>(bad_offset, points_at, 12);
  cases.push_back({"bad_offset.laz", bad_offset, "LAZ chunk table offset 12 lies outside"});
  Bytes bad_version = good;
  testing::patch<std::uint32_t>(bad_version, table_offset, 7);
  cases.push_back({"bad_version.laz", bad_version, "LAZ chunk table version 7"});
  Bytes more_chunks = good;
  testing::patch<std::uint32_t>(more_chunks, table_offset + 4, 6);
  cases.push_back({"more_chunks.laz", more_chunks, "LAZ chunk table"});
  Bytes garbage_stream = good;
  for (std::size_t i = points_at + 8 + 28 + 100; i < points_at + 8 + 28 + 5000; ++i)
    garbage_stream[i] = static_cast<std::uint8_t>(i * 7919);
  cases.push_back({"garbage_stream.laz", garbage_stream, ""});
  for (const Case& c : cases) {
    testing::writeBytes(dir / c.name, c.bytes);
    const std::string message = errorOf(dir / c.name);
    SCOPED_TRACE(c.name + ": " + message);
    if (c.message.empty()) {
      // A corrupt arithmetic stream decodes to wrong points or is found corrupt; never a crash.
      if (!message.empty()) {
        EXPECT_NE(message.find("corrupt LAZ chunk"), std::string::npos);
      }
      continue;
    }
    EXPECT_NE(message.find((dir / c.name).string()), std::string::npos);
    EXPECT_NE(message.find(c.message), std::string::npos);
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace aerial_lift
