// Our LAS reader on broken files: PDAL's malformed files and damaged copies of valid ones. Every
// error is one line "path: problem".
#include <gtest/gtest.h>

#include <chrono>

#include "aerial_lift/pointcloud/las_reader.h"
#include "las_test_files.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::Bytes;
using testing::patch;
using testing::sharedLas;

// The message of the Error that opening `path` throws (and reading all its points, should opening
// succeed); fails the test when nothing is thrown.
std::string openingError(const std::filesystem::path& path) {
  try {
    LasReader reader(path);
    std::vector<LasPointRecord> records;
    while (reader.readRecords(10000, records)) {
    }
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " was read without error";
  return {};
}

void expectOneLineError(const std::filesystem::path& path, const std::string& fragment) {
  const std::string message = openingError(path);
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find(fragment), std::string::npos) << message;
}

class LasReaderBadInput : public ::testing::Test {
 protected:
  // A copy of a valid shared file, patched by `change`, written under the temp dir.
  template <typename Change>
  std::filesystem::path damaged(const std::string& name, Change change) {
    Bytes bytes = testing::readBytes(sharedLas("valid", name));
    change(bytes);
    const auto path = dir_ / ("damaged_" + std::to_string(count_++) + "_" + name);
    testing::writeBytes(path, bytes);
    return path;
  }
  testing::TempDir dir_;
  int count_ = 0;
};

TEST_F(LasReaderBadInput, MalformedSharedFilesAreRejectedQuickly) {
  const auto start = std::chrono::steady_clock::now();
  expectOneLineError(
      sharedLas("malformed", "garbage_nVariableLength.las"),
      "announces 1069128089 VLRs but only 0 bytes lie between the header and the point data");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  expectOneLineError(sharedLas("malformed", "bad_vlr_count.las"),
                     "VLR 3 of 3 at byte 429 overruns the offset to point data (429)");
}

TEST_F(LasReaderBadInput, MissingFile) { expectOneLineError(dir_ / "absent.las", "not found"); }

TEST_F(LasReaderBadInput, WrongSignature) {
  expectOneLineError(damaged("simple.las", [](Bytes& b) { b[0] = 'X'; }),
                     "not a LAS file (the signature is not \"LASF\")");
  expectOneLineError(damaged("simple.las", [](Bytes& b) { b.resize(3); }),
                     "cannot hold a LAS header");
}

TEST_F(LasReaderBadInput, TruncatedFiles) {
  expectOneLineError(
      damaged("autzen_trim_7.las", [](Bytes& b) { b.resize(b.size() / 2); }),
      "truncated: the header announces 110000 points of 36 bytes but the file holds 54976");
  expectOneLineError(damaged("autzen_trim_7.las", [](Bytes& b) { b.resize(300); }),
                     "header size 375 exceeds the file size (300 bytes)");
  expectOneLineError(damaged("autzen_trim.las", [](Bytes& b) { b.resize(1000); }),
                     "offset to point data 2038 is past the end of the file (1000 bytes)");
}

TEST_F(LasReaderBadInput, HeaderClaimingMorePointsThanTheFileHolds) {
  expectOneLineError(damaged("simple.las", [](Bytes& b) { patch<std::uint32_t>(b, 107, 2000); }),
                     "the header announces 2000 points of 34 bytes but the file holds 1065");
  expectOneLineError(damaged("test1_4.las",
                             [](Bytes& b) {
                               patch<std::uint32_t>(b, 107, 0);
                               patch<std::uint64_t>(b, 247, 5000000000ull);
                             }),
                     "the header announces 5000000000 points");
}

TEST_F(LasReaderBadInput, LegacyCountDisagreeingWithThe64BitCount) {
  expectOneLineError(damaged("test1_4.las", [](Bytes& b) { patch<std::uint32_t>(b, 107, 999); }),
                     "legacy point count 999 disagrees with the LAS 1.4 point count 1000");
}

TEST_F(LasReaderBadInput, VersionHeaderSizeAndFormat) {
  expectOneLineError(damaged("simple.las", [](Bytes& b) { b[24] = 2; }),
                     "unsupported LAS version 2.2");
  expectOneLineError(damaged("simple.las", [](Bytes& b) { b[25] = 5; }),
                     "unsupported LAS version 1.5");
  expectOneLineError(damaged("test1_4.las", [](Bytes& b) { patch<std::uint16_t>(b, 94, 227); }),
                     "header size 227 is too small for LAS 1.4 (375 bytes)");
  expectOneLineError(damaged("simple.las", [](Bytes& b) { patch<std::uint32_t>(b, 96, 100); }),
                     "offset to point data 100 lies inside the header (227 bytes)");
  expectOneLineError(damaged("simple.las", [](Bytes& b) { b[104] = 11; }),
                     "unknown point data record format 11");
  expectOneLineError(damaged("simple.las", [](Bytes& b) { b[104] = 3 | 0x80; }),
                     "the LAZ compression bit is set but there is no \"laszip encoded\" VLR");
  expectOneLineError(damaged("simple.las", [](Bytes& b) { b[104] = 7; }),
                     "point data record format 7 needs LAS 1.4, the file is LAS 1.2");
  expectOneLineError(damaged("simple.las", [](Bytes& b) { patch<std::uint16_t>(b, 105, 28); }),
                     "point record length 28 is shorter than point format 3 needs (34 bytes)");
  expectOneLineError(damaged("simple.las", [](Bytes& b) { patch<double>(b, 139, 0.0); }),
                     "invalid scale factor or offset on axis y");
}

TEST_F(LasReaderBadInput, VlrLengthPastThePointData) {
  // utm17.las: VLR 1 at 227 (64 bytes), VLR 2 at 345 (30 bytes), points at 429.
  expectOneLineError(
      damaged("utm17.las", [](Bytes& b) { patch<std::uint16_t>(b, 345 + 20, 31); }),
      "VLR 2 of 2 (LASF_Projection 34737) claims 31 bytes, past the offset to point data (429)");
}

TEST_F(LasReaderBadInput, ExtraBytesLargerThanTheRecords) {
  // extrabytes.las describes 27 extra bytes in 61-byte records of format 3 (34 bytes).
  expectOneLineError(damaged("extrabytes.las",
                             [](Bytes& b) {
                               patch<std::uint16_t>(b, 105, 60);
                               patch<std::uint32_t>(b, 107, 1);
                               patch<std::uint64_t>(b, 247, 1);
                             }),
                     "the Extra Bytes VLR describes 27 bytes per point but the records hold 26");
}

TEST_F(LasReaderBadInput, EvlrsPastTheEndOfTheFile) {
  expectOneLineError(damaged("test1_4.las",
                             [](Bytes& b) {
                               patch<std::uint64_t>(b, 235, 100);
                               patch<std::uint32_t>(b, 243, 1);
                             }),
                     "offset to the first EVLR 100 is before the point data (2305)");
  expectOneLineError(damaged("test1_4.las",
                             [](Bytes& b) {
                               patch<std::uint64_t>(b, 235, b.size() - 70);
                               patch<std::uint32_t>(b, 243, 2);
                             }),
                     "the header announces 2 EVLRs but only 70 bytes follow their offset");
}

}  // namespace
}  // namespace aerial_lift
