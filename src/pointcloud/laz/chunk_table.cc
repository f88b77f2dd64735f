// The LAZ chunk table (LAZ format description), read and written by hand.
#include "aerial_lift/pointcloud/laz/chunk_table.h"

#include <algorithm>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/laz/integer_codec.h"

namespace aerial_lift {
namespace {

Error tableError(const std::string& problem) { return Error("LAZ chunk table: " + problem); }

// Contexts of the table's integer compressor.
constexpr std::uint32_t kCountContext = 0, kSizeContext = 1;

}  // namespace

std::vector<LazChunk> decodeLazChunkTable(const std::uint8_t* begin, const std::uint8_t* end,
                                          std::uint32_t count, bool variable,
                                          std::uint32_t chunk_size, std::uint64_t total_points,
                                          std::uint64_t first_chunk, std::uint64_t data_end) {
  // Every chunk holds a point and a byte at least: a count beyond either is no table of this file.
  if (count > total_points || (first_chunk <= data_end && count > data_end - first_chunk))
    throw tableError(std::to_string(count) + " chunks for " + std::to_string(total_points) +
                     " points in " + std::to_string(data_end - std::min(first_chunk, data_end)) +
                     " bytes");
  LazDecoder decoder(begin, end);
  LazIntegerCodec codec(32, 2);
  std::vector<LazChunk> chunks;
  chunks.reserve(count);
  std::int32_t last_count = 0, last_size = 0;
  std::uint64_t offset = first_chunk, points = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    LazChunk chunk;
    if (variable) {
      last_count = codec.decode(decoder, last_count, kCountContext);
      chunk.points = static_cast<std::uint32_t>(last_count);
    } else {
      chunk.points = static_cast<std::uint32_t>(std::min<std::uint64_t>(chunk_size, total_points - points));
    }
    last_size = codec.decode(decoder, last_size, kSizeContext);
    chunk.bytes = static_cast<std::uint32_t>(last_size);
    chunk.offset = offset;
    chunk.first_point = points;
    if (decoder.overrun() > 4) throw tableError("its entries end early (truncated)");
    if (chunk.points == 0 || points + chunk.points > total_points)
      throw tableError("chunk " + std::to_string(i + 1) + " of " + std::to_string(count) +
                       " holds " + std::to_string(chunk.points) + " points, past the " +
                       std::to_string(total_points) + " of the header");
    if (chunk.bytes == 0)
      throw tableError("chunk " + std::to_string(i + 1) + " of " + std::to_string(count) + " is empty");
    if (chunk.bytes > data_end || offset > data_end - chunk.bytes)
      throw tableError("chunk " + std::to_string(i + 1) + " of " + std::to_string(count) +
                       " (" + std::to_string(chunk.bytes) + " bytes at byte " +
                       std::to_string(offset) + ") passes the end of the point data (" +
                       std::to_string(data_end) + ")");
    offset += chunk.bytes;
    points += chunk.points;
    chunks.push_back(chunk);
  }
  if (points != total_points)
    throw tableError(std::to_string(count) + " chunks hold " + std::to_string(points) +
                     " points, the header announces " + std::to_string(total_points));
  return chunks;
}

std::vector<std::uint8_t> encodeLazChunkTable(const std::vector<LazChunk>& chunks, bool variable) {
  LazEncoder encoder;
  LazIntegerCodec codec(32, 2);
  std::int32_t last_count = 0, last_size = 0;
  for (const LazChunk& chunk : chunks) {
    if (variable) {
      codec.encode(encoder, last_count, static_cast<std::int32_t>(chunk.points), kCountContext);
      last_count = static_cast<std::int32_t>(chunk.points);
    }
    codec.encode(encoder, last_size, static_cast<std::int32_t>(chunk.bytes), kSizeContext);
    last_size = static_cast<std::int32_t>(chunk.bytes);
  }
  encoder.done();
  const std::vector<std::uint8_t>& entries = encoder.bytes();
  std::vector<std::uint8_t> table(8 + entries.size());
  storeLe<std::uint32_t>(table.data(), 0);
  storeLe(table.data() + 4, static_cast<std::uint32_t>(chunks.size()));
  std::copy(entries.begin(), entries.end(), table.begin() + 8);
  return table;
}

}  // namespace aerial_lift
