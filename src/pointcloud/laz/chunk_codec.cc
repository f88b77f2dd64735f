#include "aerial_lift/pointcloud/laz/chunk_codec.h"

namespace aerial_lift {

std::unique_ptr<LazChunkEncoder> makeLazChunkEncoder(const LazParameters& parameters) {
  if (parameters.compressor == LazCompressor::LayeredChunked)
    return makeLayeredChunkEncoder(parameters.items);
  return makePointwiseChunkEncoder(parameters.items);
}

std::unique_ptr<LazChunkDecoder> makeLazChunkDecoder(const LazParameters& parameters,
                                                     const std::uint8_t* begin,
                                                     const std::uint8_t* end, std::uint32_t points) {
  if (parameters.compressor == LazCompressor::LayeredChunked)
    return makeLayeredChunkDecoder(parameters.items, begin, end, points);
  return makePointwiseChunkDecoder(parameters.items, begin, end);
}

}  // namespace aerial_lift
