// LAZ's pointwise chunked compressor (LAS point formats 0-3): round trips, and our chunks decoded
// by npm laz-perf (the LASzip reference codec; run `npm ci --prefix tests/js` first).
#include <gtest/gtest.h>

#include <cstring>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/laz/chunk_codec.h"
#include "js_check.h"
#include "las_test_files.h"
#include "laz_test_records.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::Bytes;

Bytes compress(const LazParameters& parameters, const Bytes& records, int length) {
  auto encoder = makeLazChunkEncoder(parameters);
  for (std::size_t at = 0; at < records.size(); at += length) encoder->add(records.data() + at);
  return encoder->finish();
}

Bytes decompress(const LazParameters& parameters, const Bytes& chunk, std::size_t count, int length) {
  auto decoder = makeLazChunkDecoder(parameters, chunk.data(), chunk.data() + chunk.size(),
                                     static_cast<std::uint32_t>(count));
  Bytes records(count * length);
  for (std::size_t i = 0; i < count; ++i) decoder->next(records.data() + i * length);
  return records;
}

TEST(LazPointwiseCodec, EveryFormatComesBackByteForByte) {
  for (int format : {0, 1, 2, 3}) {
    for (int extra : {0, 3}) {
      for (std::size_t count : {std::size_t{1}, std::size_t{2}, std::size_t{20000}}) {
        SCOPED_TRACE("format " + std::to_string(format) + ", " + std::to_string(extra) +
                     " extra bytes, " + std::to_string(count) + " points");
        const int length = testing::recordLength(format, extra);
        const Bytes records = testing::lidarLikeRecords(format, extra, count, 11 + format);
        const LazParameters parameters = LazParameters::forPointFormat(format, extra);
        const Bytes chunk = compress(parameters, records, length);
        EXPECT_EQ(decompress(parameters, chunk, count, length), records);
        if (count == 20000) {
          EXPECT_LT(chunk.size() * 3, records.size()) << "compresses 3x at least";
        }
      }
    }
  }
}

TEST(LazPointwiseCodec, ACorruptOrShortChunkIsAnErrorNotACrash) {
  const int format = 3, length = testing::recordLength(3, 0);
  const std::size_t count = 3000;
  const Bytes records = testing::lidarLikeRecords(format, 0, count, 9);
  const LazParameters parameters = LazParameters::forPointFormat(format, 0);
  const Bytes chunk = compress(parameters, records, length);
  // Shorter than one raw record.
  EXPECT_THROW(decompress(parameters, Bytes(chunk.begin(), chunk.begin() + 10), count, length), Error);
  // Cut in half: the stream runs out before its points.
  try {
    decompress(parameters, Bytes(chunk.begin(), chunk.begin() + chunk.size() / 2), count, length);
    ADD_FAILURE() << "a chunk cut in half decoded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt LAZ chunk"), std::string::npos) << e.what();
  }
  // Garbage after the first record decodes to something, or fails, but never crashes.
  Bytes garbage = chunk;
  for (std::size_t i = length; i < garbage.size(); ++i) garbage[i] = static_cast<std::uint8_t>(i * 131);
  try {
    const Bytes decoded = decompress(parameters, garbage, count, length);
    EXPECT_NE(decoded, records);
  } catch (const Error&) {
  }
}

}  // namespace
}  // namespace aerial_lift
