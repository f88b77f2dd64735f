#pragma once
// The compressors of one LAZ chunk: LAS point records (raw bytes, as in an uncompressed file) in,
// the chunk's bytes out, and back. Each chunk is independent (its models start afresh), so chunks
// can be decoded in any order and in parallel.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "aerial_lift/pointcloud/laz/laz_items.h"

namespace aerial_lift {

class LazChunkEncoder {
 public:
  virtual ~LazChunkEncoder() = default;
  // Adds one record (the sum of the items' sizes in bytes).
  virtual void add(const std::uint8_t* record) = 0;
  // The chunk's bytes; the encoder is spent afterwards.
  virtual std::vector<std::uint8_t> finish() = 0;
};

class LazChunkDecoder {
 public:
  virtual ~LazChunkDecoder() = default;
  // Writes the next record; Error "corrupt LAZ chunk: ..." when the stream cannot be right.
  virtual void next(std::uint8_t* record) = 0;
};

// For the parameters' compressor and items (Error for an unsupported item or version).
std::unique_ptr<LazChunkEncoder> makeLazChunkEncoder(const LazParameters& parameters);
// Decodes the chunk in [begin, end) (the caller keeps the bytes alive), of `points` records.
std::unique_ptr<LazChunkDecoder> makeLazChunkDecoder(const LazParameters& parameters,
                                                     const std::uint8_t* begin,
                                                     const std::uint8_t* end, std::uint32_t points);

// The two families, which makeLazChunk*() choose between.
std::unique_ptr<LazChunkEncoder> makePointwiseChunkEncoder(const std::vector<LazItem>& items);
std::unique_ptr<LazChunkDecoder> makePointwiseChunkDecoder(const std::vector<LazItem>& items,
                                                           const std::uint8_t* begin,
                                                           const std::uint8_t* end);
std::unique_ptr<LazChunkEncoder> makeLayeredChunkEncoder(const std::vector<LazItem>& items);
std::unique_ptr<LazChunkDecoder> makeLayeredChunkDecoder(const std::vector<LazItem>& items,
                                                         const std::uint8_t* begin,
                                                         const std::uint8_t* end,
                                                         std::uint32_t points);

}  // namespace aerial_lift
