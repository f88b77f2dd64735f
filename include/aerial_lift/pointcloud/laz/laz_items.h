#pragma once
// What a LAZ file's "laszip encoded" VLR (record 22204) says: the compressor (pointwise chunked
// for point formats 0-5, layered chunked for 6-10), the chunk size, and the items a record is made
// of (POINT10, GPSTIME11, RGB12, BYTE for formats 0-3; POINT14, RGB14, RGBNIR14, BYTE14 for 6-8).

#include <cstdint>
#include <string>
#include <vector>

namespace aerial_lift {

enum class LazItemType : std::uint16_t {
  Byte = 0,
  Point10 = 6,
  GpsTime11 = 7,
  Rgb12 = 8,
  WavePacket13 = 9,
  Point14 = 10,
  Rgb14 = 11,
  RgbNir14 = 12,
  WavePacket14 = 13,
  Byte14 = 14,
};

struct LazItem {
  LazItemType type = LazItemType::Byte;
  std::uint16_t size = 0;     // bytes of the record it covers
  std::uint16_t version = 0;  // 2 for the pointwise items, 3 for the layered ones
};

enum class LazCompressor : std::uint16_t { None = 0, Pointwise = 1, PointwiseChunked = 2, LayeredChunked = 3 };

struct LazParameters {
  LazCompressor compressor = LazCompressor::LayeredChunked;
  std::uint32_t chunk_size = 50000;  // points per chunk; kVariableChunkSize: the table says
  std::vector<LazItem> items;

  static constexpr std::uint32_t kVariableChunkSize = 0xFFFFFFFFu;
  static constexpr const char* kUserId = "laszip encoded";
  static constexpr std::uint16_t kRecordId = 22204;

  // The items of a record of LAS point format 0-3 or 6-8 with `extra_bytes` bytes after the
  // standard fields, as LASzip writes them; Error for other formats.
  static LazParameters forPointFormat(int format, int extra_bytes, std::uint32_t chunk_size = 50000);
};

// Parses the VLR payload and checks it against the header's point format and record length;
// Error "LAZ VLR: problem" (the caller adds the file).
LazParameters parseLazVlr(const std::vector<std::uint8_t>& payload, int point_format,
                          int record_length);
std::vector<std::uint8_t> encodeLazVlr(const LazParameters& parameters);

}  // namespace aerial_lift
