#pragma once
// The point data of a LAZ file, written as records come: the chunk table offset (patched at the
// end), chunks of `chunk_size` points compressed as they fill (several at once, on all cores),
// then the chunk table. With a variable chunk size (COPC) the caller hands whole chunks instead.
// The caller writes the header (compression bit set) and the VLRs, the "laszip encoded" one among
// them, before; it fixes the header's counts after.

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <vector>

#include "aerial_lift/pointcloud/laz/chunk_table.h"
#include "aerial_lift/pointcloud/laz/laz_items.h"

namespace aerial_lift {

class LazRecordWriter {
 public:
  // `out` is positioned at the header's offset to point data and stays valid until finish().
  LazRecordWriter(std::ostream& out, const LazParameters& parameters);

  // Fixed chunk size: appends `count` records (the items' sizes summed, each).
  void write(const std::uint8_t* records, std::size_t count);
  // Variable chunk size: each of `chunks` (whole records) becomes one chunk, in this order.
  void writeChunks(const std::vector<std::vector<std::uint8_t>>& chunks);
  // Compresses what is pending, writes the chunk table and patches its offset. The stream is left
  // at the end of the table.
  void finish();

  const std::vector<LazChunk>& chunks() const { return chunks_; }
  std::size_t recordLength() const { return record_length_; }

 private:
  void compressPending();
  // Compresses the records in [begins[i], ends[i]) as chunk i, side by side, and appends them.
  void compressAndAppend(const std::vector<const std::uint8_t*>& begins,
                         const std::vector<const std::uint8_t*>& ends);

  std::ostream& out_;
  LazParameters parameters_;
  std::size_t record_length_ = 0;
  std::uint64_t table_offset_position_ = 0;
  std::uint64_t written_points_ = 0;
  std::vector<std::uint8_t> pending_;  // records of the chunks not compressed yet
  std::vector<LazChunk> chunks_;
};

}  // namespace aerial_lift
