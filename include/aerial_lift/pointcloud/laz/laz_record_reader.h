#pragma once
// The point records of a LAZ file, decompressed on demand: the chunk table read at open, then the
// chunk holding the wanted point decoded (random access by chunk, streaming within it).

#include <cstdint>
#include <memory>
#include <vector>

#include "aerial_lift/pointcloud/las_header.h"
#include "aerial_lift/pointcloud/laz/chunk_codec.h"
#include "aerial_lift/pointcloud/laz/chunk_table.h"
#include "aerial_lift/pointcloud/laz/laz_items.h"

namespace aerial_lift {

class BinaryReader;

class LazRecordReader {
 public:
  // Reads the chunk table of the file `reader` is open on (`header` and `vlrs` read already).
  // Error "path: problem" when the VLR or the table is missing or wrong.
  LazRecordReader(BinaryReader& reader, const LasHeader& header, const std::vector<LasVlr>& vlrs);

  const LazParameters& parameters() const { return parameters_; }
  const std::vector<LazChunk>& chunks() const { return chunks_; }

  // Writes records [first, first + count) to `records` (count * record length bytes). Whole chunks
  // that a request covers are decoded side by side, on all cores.
  void read(std::uint64_t first, std::size_t count, std::uint8_t* records);

 private:
  void startChunk(std::size_t index);
  // The next `count` records of the chunk being decoded.
  void decodeFromCurrent(std::size_t count, std::uint8_t* records);
  // Chunks [first, first + count) whole, in parallel; leaves no chunk being decoded.
  void decodeWholeChunks(std::size_t first, std::size_t count, std::uint8_t* records);

  BinaryReader& reader_;
  std::size_t record_length_;
  LazParameters parameters_;
  std::vector<LazChunk> chunks_;
  // The chunk being decoded and the index of the next point it gives.
  std::size_t chunk_ = 0;
  std::uint64_t next_point_ = 0;
  std::vector<std::uint8_t> chunk_bytes_;
  std::unique_ptr<LazChunkDecoder> decoder_;
};

}  // namespace aerial_lift
