#pragma once
// The chunk table of a LAZ file: where each chunk of compressed points starts and how many points
// it holds. In the file: an int64 after the VLRs points to it (-1: look in the file's last 8
// bytes); there, a version (0) and a chunk count, then each chunk's point count (variable chunk
// sizes only) and byte size, coded by the integer compressor against the previous entry.

#include <cstdint>
#include <vector>

namespace aerial_lift {

struct LazChunk {
  std::uint64_t offset = 0;  // of its first byte in the file
  std::uint64_t bytes = 0;
  std::uint32_t points = 0;
  std::uint64_t first_point = 0;  // index of its first point in the file
};

// Decodes the table's entries (the bytes after version and count) for `count` chunks; the point
// counts of fixed-size chunks follow from `chunk_size` and `total_points`. `first_chunk` is the
// offset of the first chunk. Error "LAZ chunk table: problem" when the entries cannot be right
// (their points do not add up to total_points, chunks overlap or pass `data_end`).
std::vector<LazChunk> decodeLazChunkTable(const std::uint8_t* begin, const std::uint8_t* end,
                                          std::uint32_t count, bool variable,
                                          std::uint32_t chunk_size, std::uint64_t total_points,
                                          std::uint64_t first_chunk, std::uint64_t data_end);

// The whole table (version, count, entries) for chunks written in order.
std::vector<std::uint8_t> encodeLazChunkTable(const std::vector<LazChunk>& chunks, bool variable);

}  // namespace aerial_lift
