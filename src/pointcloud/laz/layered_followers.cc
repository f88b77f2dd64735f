// The parts of LAZ's layered chunked compressor that follow POINT14's context (item version 3):
// the RGB of RGB14 / RGBNIR14, the NIR of RGBNIR14, and the extra bytes of BYTE14. Written by
// hand from the LAZ format description, as Debian 12 packages no LAZ library; the symbols and
// predictions are the format's, so that our streams and LASzip's are the same bytes.
#include <algorithm>
#include <array>

#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/laz/layered_parts.h"

namespace aerial_lift {
namespace {

std::uint8_t low(std::uint16_t v) { return static_cast<std::uint8_t>(v); }
std::uint8_t high(std::uint16_t v) { return static_cast<std::uint8_t>(v >> 8); }
std::uint16_t word(std::uint8_t high_byte, std::uint8_t low_byte) {
  return static_cast<std::uint16_t>(high_byte << 8 | low_byte);
}
// A byte difference as coded: modulo 256.
std::uint8_t byteDifference(int a, int b) { return static_cast<std::uint8_t>(a - b); }

// The four contexts of a follower part and how LASzip's version 3 items pick the values to code
// against. A context not used yet in the chunk is made from the last context's last values; and,
// a quirk the format keeps, on a switch to a context used before the values are coded (with the
// new context's models) against the *last* context's values, which are then overwritten.
template <typename Context>
class FollowerContexts {
 public:
  using Values = decltype(Context::last);
  struct Selected {
    Context& models;
    Values& reference;  // coded against, then set to the new values
  };

  void start(std::uint32_t context, const Values& first) {
    contexts_[context] = std::make_unique<Context>(first);
    current_ = context;
  }

  Selected select(std::uint32_t context) {
    Values* reference = &contexts_[current_]->last;
    auto& slot = contexts_[context];
    if (!slot) {
      slot = std::make_unique<Context>(*reference);
      reference = &slot->last;
    }
    current_ = context;
    return {*slot, *reference};
  }

 private:
  std::array<std::unique_ptr<Context>, 4> contexts_;
  std::uint32_t current_ = 0;
};

// --- RGB ---

using Rgb = std::array<std::uint16_t, 3>;

Rgb readRgb(const std::uint8_t* b) { return {loadLe<std::uint16_t>(b), loadLe<std::uint16_t>(b + 2), loadLe<std::uint16_t>(b + 4)}; }

void writeRgb(const Rgb& rgb, std::uint8_t* b) {
  for (std::size_t i = 0; i < 3; ++i) storeLe<std::uint16_t>(b + 2 * i, rgb[i]);
}

struct RgbContext {
  explicit RgbContext(const Rgb& seed) : last(seed) {}
  Rgb last;
  LazSymbolModel changes{128};  // the mask of rgbChanges()
  // The byte differences: 0 red low, 1 red high, 2 green low, 3 green high, 4 blue low, 5 blue
  // high (green and blue as corrections of a prediction from red).
  std::array<LazSymbolModel, 6> bytes{LazSymbolModel(256), LazSymbolModel(256),
                                      LazSymbolModel(256), LazSymbolModel(256),
                                      LazSymbolModel(256), LazSymbolModel(256)};
};

constexpr std::uint32_t kNotGreyBit = 1u << 6;

// Bits 0-5: which bytes changed (red low, red high, green low, ...); bit 6: whether green or blue
// differ from red (if not, only red is coded).
std::uint32_t rgbChanges(const Rgb& rgb, const Rgb& last) {
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    if (low(rgb[i]) != low(last[i])) mask |= 1u << (2 * i);
    if (high(rgb[i]) != high(last[i])) mask |= 2u << (2 * i);
  }
  if (rgb[1] != rgb[0] || rgb[2] != rgb[0]) mask |= kNotGreyBit;
  return mask;
}

// Green and blue are predicted from their last value moved as much as red moved (blue: the mean
// of red's and green's moves), clamped to a byte.
std::uint8_t predictFromMove(int move, std::uint8_t last) {
  return static_cast<std::uint8_t>(std::clamp(move + last, 0, 255));
}

// The low (or high) bytes of one colour: `byte_of` picks them, `first_model` is 0 (or 1).
struct ColourBytes {
  std::uint8_t (*byte_of)(std::uint16_t);
  std::uint32_t red_bit, green_bit, blue_bit;
  std::size_t red_model, green_model, blue_model;
};
constexpr ColourBytes kLowBytes{low, 1u << 0, 1u << 2, 1u << 4, 0, 2, 4};
constexpr ColourBytes kHighBytes{high, 1u << 1, 1u << 3, 1u << 5, 1, 3, 5};

class RgbEncoder final : public LayeredFollowerEncoder {
 public:
  std::size_t size() const override { return 6; }
  std::size_t layers() const override { return 1; }
  void start(const std::uint8_t* bytes, std::uint32_t context) override {
    contexts_.start(context, readRgb(bytes));
  }
  void encode(const std::uint8_t* bytes, std::uint32_t context) override {
    const Rgb rgb = readRgb(bytes);
    const auto selected = contexts_.select(context);
    const Rgb& last = selected.reference;
    const std::uint32_t mask = rgbChanges(rgb, last);
    if (mask != 0) layer_.kept = true;
    layer_.coder.encodeSymbol(selected.models.changes, mask);
    // The order of the symbols is the format's: red low, red high, then low, then high bytes.
    const int low_move = encodeRed(selected.models, mask, rgb, last, kLowBytes);
    const int high_move = encodeRed(selected.models, mask, rgb, last, kHighBytes);
    if (mask & kNotGreyBit) {
      encodeGreenBlue(selected.models, mask, rgb, last, kLowBytes, low_move);
      encodeGreenBlue(selected.models, mask, rgb, last, kHighBytes, high_move);
    }
    selected.reference = rgb;
  }
  void finish(std::vector<std::vector<std::uint8_t>>& layers) override {
    layers.push_back(layer_.finish());
  }

 private:
  // Returns red's move (0 when the byte did not change).
  int encodeRed(RgbContext& models, std::uint32_t mask, const Rgb& rgb, const Rgb& last,
                const ColourBytes& part) {
    if (!(mask & part.red_bit)) return 0;
    const int move = part.byte_of(rgb[0]) - part.byte_of(last[0]);
    layer_.coder.encodeSymbol(models.bytes[part.red_model], static_cast<std::uint8_t>(move));
    return move;
  }

  void encodeGreenBlue(RgbContext& models, std::uint32_t mask, const Rgb& rgb, const Rgb& last,
                       const ColourBytes& part, int red_move) {
    const std::uint8_t green = part.byte_of(rgb[1]), last_green = part.byte_of(last[1]);
    if (mask & part.green_bit)
      layer_.coder.encodeSymbol(models.bytes[part.green_model],
                                byteDifference(green, predictFromMove(red_move, last_green)));
    if (mask & part.blue_bit) {
      const int move = (red_move + green - last_green) / 2;
      layer_.coder.encodeSymbol(
          models.bytes[part.blue_model],
          byteDifference(part.byte_of(rgb[2]), predictFromMove(move, part.byte_of(last[2]))));
    }
  }

  FollowerContexts<RgbContext> contexts_;
  LazLayerWriter layer_;
};

class RgbDecoder final : public LayeredFollowerDecoder {
 public:
  explicit RgbDecoder(const LazLayerRange* layers) { layer_.open(layers[0].begin, layers[0].end); }
  std::size_t size() const override { return 6; }
  std::size_t layers() const override { return 1; }
  void start(const std::uint8_t* bytes, std::uint32_t context) override {
    contexts_.start(context, readRgb(bytes));
  }
  void decode(std::uint8_t* bytes, std::uint32_t context) override {
    const auto selected = contexts_.select(context);
    // A layer left out: the colour never changes within the chunk.
    if (layer_.present) selected.reference = decodeColour(selected.models, selected.reference);
    writeRgb(selected.reference, bytes);
  }
  std::size_t overrun() const override { return layer_.coder.overrun(); }

 private:
  Rgb decodeColour(RgbContext& models, const Rgb& last) {
    const std::uint32_t mask = layer_.coder.decodeSymbol(models.changes);
    const std::uint8_t red_low = decodeRed(models, mask, last, kLowBytes);
    const std::uint8_t red_high = decodeRed(models, mask, last, kHighBytes);
    const std::uint16_t red = word(red_high, red_low);
    if (!(mask & kNotGreyBit)) return {red, red, red};
    std::array<std::uint8_t, 2> low_green_blue =
        decodeGreenBlue(models, mask, last, kLowBytes, red_low - low(last[0]));
    std::array<std::uint8_t, 2> high_green_blue =
        decodeGreenBlue(models, mask, last, kHighBytes, red_high - high(last[0]));
    return {red, word(high_green_blue[0], low_green_blue[0]),
            word(high_green_blue[1], low_green_blue[1])};
  }

  std::uint8_t decodeRed(RgbContext& models, std::uint32_t mask, const Rgb& last,
                         const ColourBytes& part) {
    const std::uint8_t last_red = part.byte_of(last[0]);
    if (!(mask & part.red_bit)) return last_red;
    return static_cast<std::uint8_t>(layer_.coder.decodeSymbol(models.bytes[part.red_model]) +
                                     last_red);
  }

  // Green and blue bytes.
  std::array<std::uint8_t, 2> decodeGreenBlue(RgbContext& models, std::uint32_t mask,
                                              const Rgb& last, const ColourBytes& part,
                                              int red_move) {
    const std::uint8_t last_green = part.byte_of(last[1]), last_blue = part.byte_of(last[2]);
    std::uint8_t green = last_green, blue = last_blue;
    if (mask & part.green_bit)
      green = static_cast<std::uint8_t>(layer_.coder.decodeSymbol(models.bytes[part.green_model]) +
                                        predictFromMove(red_move, last_green));
    if (mask & part.blue_bit) {
      const int move = (red_move + green - last_green) / 2;
      blue = static_cast<std::uint8_t>(layer_.coder.decodeSymbol(models.bytes[part.blue_model]) +
                                       predictFromMove(move, last_blue));
    }
    return {green, blue};
  }

  FollowerContexts<RgbContext> contexts_;
  LazLayerReader layer_;
};

// --- NIR ---

struct NirContext {
  explicit NirContext(std::uint16_t seed) : last(seed) {}
  std::uint16_t last;
  LazSymbolModel changes{4};  // bit 0: the low byte changed, bit 1: the high byte
  std::array<LazSymbolModel, 2> bytes{LazSymbolModel(256), LazSymbolModel(256)};
};

class NirEncoder final : public LayeredFollowerEncoder {
 public:
  std::size_t size() const override { return 2; }
  std::size_t layers() const override { return 1; }
  void start(const std::uint8_t* bytes, std::uint32_t context) override {
    contexts_.start(context, loadLe<std::uint16_t>(bytes));
  }
  void encode(const std::uint8_t* bytes, std::uint32_t context) override {
    const std::uint16_t nir = loadLe<std::uint16_t>(bytes);
    const auto selected = contexts_.select(context);
    const std::uint16_t last = selected.reference;
    const std::uint32_t mask =
        (low(nir) != low(last) ? 1u : 0u) | (high(nir) != high(last) ? 2u : 0u);
    if (mask != 0) layer_.kept = true;
    layer_.coder.encodeSymbol(selected.models.changes, mask);
    if (mask & 1u)
      layer_.coder.encodeSymbol(selected.models.bytes[0], byteDifference(low(nir), low(last)));
    if (mask & 2u)
      layer_.coder.encodeSymbol(selected.models.bytes[1], byteDifference(high(nir), high(last)));
    selected.reference = nir;
  }
  void finish(std::vector<std::vector<std::uint8_t>>& layers) override {
    layers.push_back(layer_.finish());
  }

 private:
  FollowerContexts<NirContext> contexts_;
  LazLayerWriter layer_;
};

class NirDecoder final : public LayeredFollowerDecoder {
 public:
  explicit NirDecoder(const LazLayerRange* layers) { layer_.open(layers[0].begin, layers[0].end); }
  std::size_t size() const override { return 2; }
  std::size_t layers() const override { return 1; }
  void start(const std::uint8_t* bytes, std::uint32_t context) override {
    contexts_.start(context, loadLe<std::uint16_t>(bytes));
  }
  void decode(std::uint8_t* bytes, std::uint32_t context) override {
    const auto selected = contexts_.select(context);
    if (layer_.present) {
      const std::uint16_t last = selected.reference;
      const std::uint32_t mask = layer_.coder.decodeSymbol(selected.models.changes);
      std::uint8_t low_byte = low(last), high_byte = high(last);
      if (mask & 1u)
        low_byte = static_cast<std::uint8_t>(low_byte +
                                             layer_.coder.decodeSymbol(selected.models.bytes[0]));
      if (mask & 2u)
        high_byte = static_cast<std::uint8_t>(high_byte +
                                              layer_.coder.decodeSymbol(selected.models.bytes[1]));
      selected.reference = word(high_byte, low_byte);
    }
    storeLe<std::uint16_t>(bytes, selected.reference);
  }
  std::size_t overrun() const override { return layer_.coder.overrun(); }

 private:
  FollowerContexts<NirContext> contexts_;
  LazLayerReader layer_;
};

// --- extra bytes ---

using Bytes = std::vector<std::uint8_t>;

// Each extra byte is coded as its difference from the last, with a model and a layer of its own.
struct BytesContext {
  explicit BytesContext(const Bytes& seed)
      : last(seed), differences(seed.size(), LazSymbolModel(256)) {}
  Bytes last;
  std::vector<LazSymbolModel> differences;
};

class BytesEncoder final : public LayeredFollowerEncoder {
 public:
  explicit BytesEncoder(std::size_t count) : layers_(count) {}
  std::size_t size() const override { return layers_.size(); }
  std::size_t layers() const override { return layers_.size(); }
  void start(const std::uint8_t* bytes, std::uint32_t context) override {
    contexts_.start(context, Bytes(bytes, bytes + layers_.size()));
  }
  void encode(const std::uint8_t* bytes, std::uint32_t context) override {
    const auto selected = contexts_.select(context);
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const std::uint8_t difference = byteDifference(bytes[i], selected.reference[i]);
      if (difference != 0) layers_[i].kept = true;
      layers_[i].coder.encodeSymbol(selected.models.differences[i], difference);
      selected.reference[i] = bytes[i];
    }
  }
  void finish(std::vector<std::vector<std::uint8_t>>& layers) override {
    for (LazLayerWriter& l : layers_) layers.push_back(l.finish());
  }

 private:
  FollowerContexts<BytesContext> contexts_;
  std::vector<LazLayerWriter> layers_;
};

class BytesDecoder final : public LayeredFollowerDecoder {
 public:
  BytesDecoder(std::size_t count, const LazLayerRange* layers) : layers_(count) {
    for (std::size_t i = 0; i < count; ++i) layers_[i].open(layers[i].begin, layers[i].end);
  }
  std::size_t size() const override { return layers_.size(); }
  std::size_t layers() const override { return layers_.size(); }
  void start(const std::uint8_t* bytes, std::uint32_t context) override {
    contexts_.start(context, Bytes(bytes, bytes + layers_.size()));
  }
  void decode(std::uint8_t* bytes, std::uint32_t context) override {
    const auto selected = contexts_.select(context);
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      if (layers_[i].present)
        selected.reference[i] = static_cast<std::uint8_t>(
            selected.reference[i] + layers_[i].coder.decodeSymbol(selected.models.differences[i]));
      bytes[i] = selected.reference[i];
    }
  }
  std::size_t overrun() const override {
    std::size_t most = 0;
    for (const LazLayerReader& l : layers_) most = std::max(most, l.coder.overrun());
    return most;
  }

 private:
  FollowerContexts<BytesContext> contexts_;
  std::vector<LazLayerReader> layers_;
};

}  // namespace

std::unique_ptr<LayeredFollowerEncoder> makeLayeredRgbEncoder() {
  return std::make_unique<RgbEncoder>();
}
std::unique_ptr<LayeredFollowerDecoder> makeLayeredRgbDecoder(const LazLayerRange* layers) {
  return std::make_unique<RgbDecoder>(layers);
}
std::unique_ptr<LayeredFollowerEncoder> makeLayeredNirEncoder() {
  return std::make_unique<NirEncoder>();
}
std::unique_ptr<LayeredFollowerDecoder> makeLayeredNirDecoder(const LazLayerRange* layers) {
  return std::make_unique<NirDecoder>(layers);
}
std::unique_ptr<LayeredFollowerEncoder> makeLayeredBytesEncoder(std::size_t count) {
  return std::make_unique<BytesEncoder>(count);
}
std::unique_ptr<LayeredFollowerDecoder> makeLayeredBytesDecoder(std::size_t count,
                                                                const LazLayerRange* layers) {
  return std::make_unique<BytesDecoder>(count, layers);
}

}  // namespace aerial_lift
