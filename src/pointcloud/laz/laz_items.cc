// The "laszip encoded" VLR (LAZ format description: the LASzip VLR of 34 bytes + 6 per item).
#include "aerial_lift/pointcloud/laz/laz_items.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_format.h"

namespace aerial_lift {
namespace {

constexpr std::size_t kFixedSize = 34;
constexpr std::size_t kItemSize = 6;
// What we write as the LASzip version: the layered compressor's, 3.4 revision 3.
constexpr std::uint8_t kVersionMajor = 3, kVersionMinor = 4;
constexpr std::uint16_t kRevision = 3;

Error vlrError(const std::string& problem) { return Error("LAZ VLR: " + problem); }

std::uint16_t itemSize(LazItemType type) {
  switch (type) {
    case LazItemType::Point10: return 20;
    case LazItemType::GpsTime11: return 8;
    case LazItemType::Rgb12: return 6;
    case LazItemType::Point14: return 30;
    case LazItemType::Rgb14: return 6;
    case LazItemType::RgbNir14: return 8;
    default: return 0;
  }
}

}  // namespace

LazParameters LazParameters::forPointFormat(int format, int extra_bytes, std::uint32_t chunk_size) {
  LazParameters p;
  p.chunk_size = chunk_size;
  const auto add = [&p](LazItemType type, int size, int version) {
    p.items.push_back({type, static_cast<std::uint16_t>(size), static_cast<std::uint16_t>(version)});
  };
  if (format >= 0 && format <= 3) {
    p.compressor = LazCompressor::PointwiseChunked;
    add(LazItemType::Point10, 20, 2);
    if (format == 1 || format == 3) add(LazItemType::GpsTime11, 8, 2);
    if (format == 2 || format == 3) add(LazItemType::Rgb12, 6, 2);
    if (extra_bytes > 0) add(LazItemType::Byte, extra_bytes, 2);
  } else if (format >= 6 && format <= 8) {
    p.compressor = LazCompressor::LayeredChunked;
    add(LazItemType::Point14, 30, 3);
    if (format == 7) add(LazItemType::Rgb14, 6, 3);
    if (format == 8) add(LazItemType::RgbNir14, 8, 3);
    if (extra_bytes > 0) add(LazItemType::Byte14, extra_bytes, 3);
  } else {
    throw Error("LAZ: point format " + std::to_string(format) +
                " cannot be compressed (formats 0-3 and 6-8 can)");
  }
  return p;
}

LazParameters parseLazVlr(const std::vector<std::uint8_t>& payload, int point_format,
                          int record_length) {
  if (payload.size() < kFixedSize)
    throw vlrError("payload of " + std::to_string(payload.size()) + " bytes, " +
                   std::to_string(kFixedSize) + " at least");
  const std::uint8_t* b = payload.data();
  LazParameters p;
  const auto compressor = loadLe<std::uint16_t>(b);
  if (compressor != static_cast<std::uint16_t>(LazCompressor::PointwiseChunked) &&
      compressor != static_cast<std::uint16_t>(LazCompressor::LayeredChunked))
    throw vlrError("compressor " + std::to_string(compressor) +
                   " is not supported (2: pointwise chunked, 3: layered chunked)");
  p.compressor = static_cast<LazCompressor>(compressor);
  if (const auto coder = loadLe<std::uint16_t>(b + 2); coder != 0)
    throw vlrError("coder " + std::to_string(coder) + " is not the arithmetic coder (0)");
  p.chunk_size = loadLe<std::uint32_t>(b + 12);
  if (p.chunk_size == 0) throw vlrError("chunk size 0");
  const std::uint16_t count = loadLe<std::uint16_t>(b + 32);
  if (payload.size() != kFixedSize + kItemSize * count)
    throw vlrError(std::to_string(count) + " items need " +
                   std::to_string(kFixedSize + kItemSize * count) + " bytes, the payload has " +
                   std::to_string(payload.size()));
  int total = 0;
  for (std::uint16_t i = 0; i < count; ++i) {
    const std::uint8_t* item = b + kFixedSize + kItemSize * i;
    LazItem it{static_cast<LazItemType>(loadLe<std::uint16_t>(item)), loadLe<std::uint16_t>(item + 2),
               loadLe<std::uint16_t>(item + 4)};
    const std::uint16_t fixed = itemSize(it.type);
    const bool byte_item = it.type == LazItemType::Byte || it.type == LazItemType::Byte14;
    if (!byte_item && fixed == 0)
      throw vlrError("item type " + std::to_string(static_cast<int>(it.type)) +
                     " is not supported (waveform packets are not)");
    if ((byte_item && it.size == 0) || (!byte_item && it.size != fixed))
      throw vlrError("item " + std::to_string(i + 1) + " has size " + std::to_string(it.size));
    total += it.size;
    p.items.push_back(it);
  }
  const LazParameters expected =
      LazParameters::forPointFormat(point_format, record_length - lasPointLayout(point_format).size);
  if (p.compressor != expected.compressor)
    throw vlrError("compressor " + std::to_string(compressor) + " does not fit point format " +
                   std::to_string(point_format));
  if (total != record_length)
    throw vlrError("the items cover " + std::to_string(total) +
                   " bytes per point, the point record length is " + std::to_string(record_length));
  for (std::size_t i = 0; i < p.items.size(); ++i) {
    if (i >= expected.items.size() || p.items[i].type != expected.items[i].type)
      throw vlrError("item " + std::to_string(i + 1) + " (type " +
                     std::to_string(static_cast<int>(p.items[i].type)) +
                     ") does not fit point format " + std::to_string(point_format));
    if (p.items[i].version != expected.items[i].version)
      throw vlrError("item " + std::to_string(i + 1) + " has version " +
                     std::to_string(p.items[i].version) + ", only version " +
                     std::to_string(expected.items[i].version) + " is supported");
  }
  return p;
}

std::vector<std::uint8_t> encodeLazVlr(const LazParameters& p) {
  std::vector<std::uint8_t> payload(kFixedSize + kItemSize * p.items.size(), 0);
  std::uint8_t* b = payload.data();
  storeLe(b, static_cast<std::uint16_t>(p.compressor));
  storeLe<std::uint16_t>(b + 2, 0);
  b[4] = kVersionMajor;
  b[5] = kVersionMinor;
  storeLe(b + 6, kRevision);
  storeLe<std::uint32_t>(b + 8, 0);
  storeLe(b + 12, p.chunk_size);
  storeLe<std::int64_t>(b + 16, -1);  // no special EVLRs
  storeLe<std::int64_t>(b + 24, -1);
  storeLe(b + 32, static_cast<std::uint16_t>(p.items.size()));
  for (std::size_t i = 0; i < p.items.size(); ++i) {
    std::uint8_t* item = b + kFixedSize + kItemSize * i;
    storeLe(item, static_cast<std::uint16_t>(p.items[i].type));
    storeLe(item + 2, p.items[i].size);
    storeLe(item + 4, p.items[i].version);
  }
  return payload;
}

}  // namespace aerial_lift
