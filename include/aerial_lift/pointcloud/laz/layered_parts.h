#pragma once
// The parts of a LAS 1.4 record that LAZ's layered chunked compressor (compressor 3, point formats
// 6-8) codes, each into layers of its own: POINT14 (nine layers), the RGB of RGB14 / RGBNIR14, the
// NIR of RGBNIR14 and BYTE14 (a layer per extra byte). Internal to the LAZ codec: the chunk codec
// (layered_chunk_codec.cc) lays the parts' layers out; the parts hold the models and the state.
//
// Each part keeps four contexts, one per scanner channel, made when first needed. POINT14 switches
// between them by the point's channel and tells the other parts which context to use: the channel
// on the first point of a chunk and on a point whose channel differs from the last point's, and 0
// on every other point. That 0 is what LASzip does (its reader sets the context only on a change),
// so streams interoperate only if we follow it too.
//
// Written by hand from the LAZ format description: Debian 12 packages no LAZ library.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "aerial_lift/pointcloud/laz/arithmetic_coder.h"

namespace aerial_lift {

// A layer being written: its range coder, and whether the chunk keeps it. LASzip leaves out the
// layer of a field that never changes within the chunk (size 0); its decoder repeats the value.
struct LazLayerWriter {
  LazEncoder coder;
  bool kept = false;

  // The layer's bytes for the chunk (empty when left out).
  std::vector<std::uint8_t> finish();
};

// A layer being read: the range coder over its bytes, `present` unless the layer was left out.
struct LazLayerReader {
  LazDecoder coder;
  bool present = false;

  void open(const std::uint8_t* begin, const std::uint8_t* end);
};

// The byte range of one layer within a chunk.
struct LazLayerRange {
  const std::uint8_t* begin = nullptr;
  const std::uint8_t* end = nullptr;
};

// --- POINT14 ---

class LayeredPoint14Encoder {
 public:
  static constexpr std::size_t kLayers = 9;
  LayeredPoint14Encoder();
  ~LayeredPoint14Encoder();

  // The first point of the chunk (stored raw by the chunk): seeds the state. Returns the context
  // the other parts use for this point.
  std::uint32_t start(const std::uint8_t* point);
  std::uint32_t encode(const std::uint8_t* point);
  // Appends the nine layers' bytes in the format's order.
  void finish(std::vector<std::vector<std::uint8_t>>& layers);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class LayeredPoint14Decoder {
 public:
  static constexpr std::size_t kLayers = 9;
  // `layers`: the nine layers' ranges in the format's order.
  explicit LayeredPoint14Decoder(const LazLayerRange* layers);
  ~LayeredPoint14Decoder();

  std::uint32_t start(const std::uint8_t* point);
  // Error "corrupt LAZ chunk: ..." when the stream contradicts itself.
  std::uint32_t decode(std::uint8_t* point);
  // The most any of its layers read past its end.
  std::size_t overrun() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// --- the parts that follow POINT14's context: RGB, NIR, extra bytes ---

class LayeredFollowerEncoder {
 public:
  virtual ~LayeredFollowerEncoder() = default;
  virtual std::size_t size() const = 0;    // bytes of the record
  virtual std::size_t layers() const = 0;  // layers in the chunk
  virtual void start(const std::uint8_t* bytes, std::uint32_t context) = 0;
  virtual void encode(const std::uint8_t* bytes, std::uint32_t context) = 0;
  virtual void finish(std::vector<std::vector<std::uint8_t>>& layers) = 0;
};

class LayeredFollowerDecoder {
 public:
  virtual ~LayeredFollowerDecoder() = default;
  virtual std::size_t size() const = 0;
  virtual std::size_t layers() const = 0;
  virtual void start(const std::uint8_t* bytes, std::uint32_t context) = 0;
  virtual void decode(std::uint8_t* bytes, std::uint32_t context) = 0;
  virtual std::size_t overrun() const = 0;
};

// RGB14 and the RGB of RGBNIR14: 3 x u16, one layer.
std::unique_ptr<LayeredFollowerEncoder> makeLayeredRgbEncoder();
std::unique_ptr<LayeredFollowerDecoder> makeLayeredRgbDecoder(const LazLayerRange* layers);
// The NIR of RGBNIR14: u16, one layer.
std::unique_ptr<LayeredFollowerEncoder> makeLayeredNirEncoder();
std::unique_ptr<LayeredFollowerDecoder> makeLayeredNirDecoder(const LazLayerRange* layers);
// BYTE14: `count` extra bytes, a layer each.
std::unique_ptr<LayeredFollowerEncoder> makeLayeredBytesEncoder(std::size_t count);
std::unique_ptr<LayeredFollowerDecoder> makeLayeredBytesDecoder(std::size_t count,
                                                                const LazLayerRange* layers);

}  // namespace aerial_lift
