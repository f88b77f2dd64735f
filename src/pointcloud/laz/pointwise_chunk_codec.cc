// LAZ's pointwise chunked compressor (compressor 2, LAS point formats 0-5): the items POINT10,
// GPSTIME11, RGB12 and BYTE, version 2, all in one arithmetic stream after the chunk's first record,
// which is stored raw. Written by hand from the LAZ format description (Debian 12 has no LAZ
// library); each item keeps one state that its encoder and decoder share, so the two cannot drift.
#include <array>
#include <cstring>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/laz/chunk_codec.h"
#include "aerial_lift/pointcloud/laz/integer_codec.h"
#include "aerial_lift/pointcloud/laz/laz_predictors.h"

namespace aerial_lift {
namespace {

// One item of a record: the first record sets the state, later ones are coded against it.
class PointwiseItem {
 public:
  virtual ~PointwiseItem() = default;
  virtual void first(const std::uint8_t* raw) = 0;
  virtual void encode(LazEncoder& encoder, const std::uint8_t* item) = 0;
  virtual void decode(LazDecoder& decoder, std::uint8_t* item) = 0;
};

// --- POINT10 v2: the 20 bytes of formats 0-5 ---

struct Point10 {
  std::int32_t x = 0, y = 0, z = 0;
  std::uint16_t intensity = 0;
  std::uint8_t returns = 0;  // return number (bits 0-2), count (3-5), scan direction, edge
  std::uint8_t classification = 0;
  std::uint8_t scan_angle = 0;
  std::uint8_t user_data = 0;
  std::uint16_t point_source = 0;

  std::uint32_t returnNumber() const { return returns & 7u; }
  std::uint32_t numberOfReturns() const { return (returns >> 3) & 7u; }
  std::uint32_t scanDirection() const { return (returns >> 6) & 1u; }

  static Point10 load(const std::uint8_t* b) {
    Point10 p;
    p.x = loadLe<std::int32_t>(b);
    p.y = loadLe<std::int32_t>(b + 4);
    p.z = loadLe<std::int32_t>(b + 8);
    p.intensity = loadLe<std::uint16_t>(b + 12);
    p.returns = b[14];
    p.classification = b[15];
    p.scan_angle = b[16];
    p.user_data = b[17];
    p.point_source = loadLe<std::uint16_t>(b + 18);
    return p;
  }
  void store(std::uint8_t* b) const {
    storeLe(b, x);
    storeLe(b + 4, y);
    storeLe(b + 8, z);
    storeLe(b + 12, intensity);
    b[14] = returns;
    b[15] = classification;
    b[16] = scan_angle;
    b[17] = user_data;
    storeLe(b + 18, point_source);
  }
};

// The contexts of (number of returns, return number): which of 16 intensity / coordinate
// histories, and which of 8 height histories, a point uses.
constexpr std::uint8_t kReturnMap[8][8] = {
    {15, 14, 13, 12, 11, 10, 9, 8}, {14, 0, 1, 3, 6, 10, 10, 9},   {13, 1, 2, 4, 7, 11, 11, 10},
    {12, 3, 4, 5, 8, 12, 12, 11},   {11, 6, 7, 8, 9, 13, 13, 12},  {10, 10, 11, 12, 13, 14, 14, 13},
    {9, 10, 11, 12, 13, 14, 15, 14}, {8, 9, 10, 11, 12, 13, 14, 15}};
constexpr std::uint8_t kReturnLevel[8][8] = {
    {0, 1, 2, 3, 4, 5, 6, 7}, {1, 0, 1, 2, 3, 4, 5, 6}, {2, 1, 0, 1, 2, 3, 4, 5},
    {3, 2, 1, 0, 1, 2, 3, 4}, {4, 3, 2, 1, 0, 1, 2, 3}, {5, 4, 3, 2, 1, 0, 1, 2},
    {6, 5, 4, 3, 2, 1, 0, 1}, {7, 6, 5, 4, 3, 2, 1, 0}};

// Which fields changed against the last point: a 6-bit symbol.
enum Point10Change : std::uint32_t {
  kPointSourceChanged = 1,
  kUserDataChanged = 2,
  kScanAngleChanged = 4,
  kClassificationChanged = 8,
  kIntensityChanged = 16,
  kReturnsChanged = 32,
};

class Point10Item : public PointwiseItem {
 public:
  void first(const std::uint8_t* raw) override {
    last_ = Point10::load(raw);
    // LASzip forgets the first intensity: an unchanged intensity after it means 0.
    last_.intensity = 0;
  }

  void encode(LazEncoder& encoder, const std::uint8_t* item) override {
    const Point10 p = Point10::load(item);
    const std::uint32_t r = p.returnNumber(), n = p.numberOfReturns();
    const std::uint32_t m = kReturnMap[n][r];
    std::uint32_t changed = 0;
    if (p.returns != last_.returns) changed |= kReturnsChanged;
    if (p.intensity != last_intensity_[m]) changed |= kIntensityChanged;
    if (p.classification != last_.classification) changed |= kClassificationChanged;
    if (p.scan_angle != last_.scan_angle) changed |= kScanAngleChanged;
    if (p.user_data != last_.user_data) changed |= kUserDataChanged;
    if (p.point_source != last_.point_source) changed |= kPointSourceChanged;
    encoder.encodeSymbol(changed_values_, changed);
    if (changed & kReturnsChanged) encoder.encodeSymbol(returns_[last_.returns], p.returns);
    if (changed & kIntensityChanged) {
      intensity_.encode(encoder, last_intensity_[m], p.intensity, m < 3 ? m : 3);
      last_intensity_[m] = p.intensity;
    }
    if (changed & kClassificationChanged)
      encoder.encodeSymbol(classification_[last_.classification], p.classification);
    if (changed & kScanAngleChanged)
      encoder.encodeSymbol(scan_angle_[p.scanDirection()],
                           static_cast<std::uint8_t>(p.scan_angle - last_.scan_angle));
    if (changed & kUserDataChanged) encoder.encodeSymbol(user_data_[last_.user_data], p.user_data);
    if (changed & kPointSourceChanged)
      point_source_.encode(encoder, last_.point_source, p.point_source, 0);
    last_.returns = p.returns;
    last_.intensity = p.intensity;
    last_.classification = p.classification;
    last_.scan_angle = p.scan_angle;
    last_.user_data = p.user_data;
    last_.point_source = p.point_source;
    codeCoordinates(n, m, kReturnLevel[n][r], [&](LazIntegerCodec& codec, std::int32_t prediction,
                                                 std::int32_t value, std::uint32_t context) {
      codec.encode(encoder, prediction, value, context);
      return value;
    }, p);
  }

  void decode(LazDecoder& decoder, std::uint8_t* item) override {
    const std::uint32_t changed = decoder.decodeSymbol(changed_values_);
    std::uint32_t m;
    if (changed != 0) {
      if (changed & kReturnsChanged)
        last_.returns = static_cast<std::uint8_t>(decoder.decodeSymbol(returns_[last_.returns]));
      m = kReturnMap[last_.numberOfReturns()][last_.returnNumber()];
      if (changed & kIntensityChanged) {
        last_.intensity =
            static_cast<std::uint16_t>(intensity_.decode(decoder, last_intensity_[m], m < 3 ? m : 3));
        last_intensity_[m] = last_.intensity;
      } else {
        last_.intensity = last_intensity_[m];
      }
      if (changed & kClassificationChanged)
        last_.classification =
            static_cast<std::uint8_t>(decoder.decodeSymbol(classification_[last_.classification]));
      if (changed & kScanAngleChanged)
        last_.scan_angle = static_cast<std::uint8_t>(
            decoder.decodeSymbol(scan_angle_[last_.scanDirection()]) + last_.scan_angle);
      if (changed & kUserDataChanged)
        last_.user_data =
            static_cast<std::uint8_t>(decoder.decodeSymbol(user_data_[last_.user_data]));
      if (changed & kPointSourceChanged)
        last_.point_source =
            static_cast<std::uint16_t>(point_source_.decode(decoder, last_.point_source, 0));
    } else {
      m = kReturnMap[last_.numberOfReturns()][last_.returnNumber()];
    }
    const std::uint32_t r = last_.returnNumber(), n = last_.numberOfReturns();
    codeCoordinates(n, m, kReturnLevel[n][r],
                    [&](LazIntegerCodec& codec, std::int32_t prediction, std::int32_t,
                        std::uint32_t context) { return codec.decode(decoder, prediction, context); },
                    last_);
    last_.store(item);
  }

 private:
  // x and y as differences from the last point (predicted by the median of this context's last
  // differences), z from the last height of this return level; the contexts follow the bit
  // lengths of the x and y correctors. `code` encodes (returning the value) or decodes.
  template <typename Code>
  void codeCoordinates(std::uint32_t n, std::uint32_t m, std::uint32_t l, Code code,
                       const Point10& p) {
    const std::uint32_t single = n == 1 ? 1 : 0;
    const std::int32_t dx =
        code(dx_, x_median_[m].get(), wrappingDifference(p.x, last_.x), single);
    last_.x = wrappingSum(last_.x, dx);
    x_median_[m].add(dx);
    std::uint32_t k = dx_.k();
    const std::int32_t dy = code(dy_, y_median_[m].get(), wrappingDifference(p.y, last_.y),
                                 single + (k < 20 ? (k & ~1u) : 20));
    last_.y = wrappingSum(last_.y, dy);
    y_median_[m].add(dy);
    k = (dx_.k() + dy_.k()) / 2;
    last_.z = code(z_, last_height_[l], p.z, single + (k < 18 ? (k & ~1u) : 18));
    last_height_[l] = last_.z;
  }

  Point10 last_;
  std::array<std::uint16_t, 16> last_intensity_{};
  std::array<Median5, 16> x_median_;
  std::array<Median5, 16> y_median_;
  std::array<std::int32_t, 8> last_height_{};
  LazSymbolModel changed_values_{64};
  std::array<LazSymbolModel, 2> scan_angle_{LazSymbolModel(256), LazSymbolModel(256)};
  LazyModels<256> returns_{256};
  LazyModels<256> classification_{256};
  LazyModels<256> user_data_{256};
  LazIntegerCodec intensity_{16, 4};
  LazIntegerCodec point_source_{16, 1};
  LazIntegerCodec dx_{32, 2};
  LazIntegerCodec dy_{32, 22};
  LazIntegerCodec z_{32, 20};
};

// --- GPSTIME11 v2: the GPS time as the 64 bits of its double, in four running sequences ---

// The symbols of the GPS time model: a multiple of the last difference (1..499), negative
// multiples (501..509), and these.
constexpr std::uint32_t kMulti = 500;
constexpr std::int32_t kMultiMinus = -10;
constexpr std::uint32_t kMultiUnchanged = kMulti - kMultiMinus + 1;  // 511
constexpr std::uint32_t kMultiCodeFull = kMulti - kMultiMinus + 2;   // 512; +1..3: switch sequence
constexpr std::uint32_t kMultiTotal = kMulti - kMultiMinus + 6;      // 516
// The symbols when the last difference was 0: 0 unchanged, 1 a difference, 2 a full value,
// 3..5 a switch of sequence.
constexpr std::uint32_t kZeroDiffSymbols = 6;

bool fitsInt32(std::int64_t v) { return v == static_cast<std::int32_t>(v); }

// The 64 bits of a GPS time moved by a difference, wrapping as the encoder's subtraction did.
std::int64_t plus(std::int64_t time, std::int32_t difference) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(time) +
                                   static_cast<std::uint64_t>(static_cast<std::int64_t>(difference)));
}

class GpsTime11Item : public PointwiseItem {
 public:
  void first(const std::uint8_t* raw) override { times_[0] = loadLe<std::int64_t>(raw); }

  void encode(LazEncoder& encoder, const std::uint8_t* item) override {
    const auto t = loadLe<std::int64_t>(item);
    // Each pass either codes the time or switches to the sequence it is close to and tries again.
    for (;;) {
      if (t == times_[last_]) {
        encoder.encodeSymbol(diffs_[last_] == 0 ? zero_diff_ : multi_,
                             diffs_[last_] == 0 ? 0 : kMultiUnchanged);
        return;
      }
      const std::int64_t diff64 = static_cast<std::int64_t>(static_cast<std::uint64_t>(t) -
                                                            static_cast<std::uint64_t>(times_[last_]));
      const bool zero = diffs_[last_] == 0;
      if (fitsInt32(diff64)) {
        const auto diff = static_cast<std::int32_t>(diff64);
        if (zero) {
          encoder.encodeSymbol(zero_diff_, 1);
          codec_.encode(encoder, 0, diff, 0);
          diffs_[last_] = diff;
          extremes_[last_] = 0;
        } else {
          encodeMultiple(encoder, diff);
        }
        times_[last_] = t;
        return;
      }
      if (const int other = closeSequence(t)) {
        encoder.encodeSymbol(zero ? zero_diff_ : multi_,
                             (zero ? 2 : kMultiCodeFull) + static_cast<std::uint32_t>(other));
        last_ = (last_ + other) & 3;
        continue;
      }
      encoder.encodeSymbol(zero ? zero_diff_ : multi_, zero ? 2 : kMultiCodeFull);
      codec_.encode(encoder, static_cast<std::int32_t>(times_[last_] >> 32),
                    static_cast<std::int32_t>(t >> 32), 8);
      encoder.writeInt(static_cast<std::uint32_t>(t));
      next_ = (next_ + 1) & 3;
      last_ = next_;
      diffs_[last_] = 0;
      extremes_[last_] = 0;
      times_[last_] = t;
      return;
    }
  }

  void decode(LazDecoder& decoder, std::uint8_t* item) override {
    for (;;) {
      if (diffs_[last_] == 0) {
        const std::uint32_t symbol = decoder.decodeSymbol(zero_diff_);
        if (symbol == 1) {
          diffs_[last_] = codec_.decode(decoder, 0, 0);
          times_[last_] = plus(times_[last_], diffs_[last_]);
          extremes_[last_] = 0;
        } else if (symbol == 2) {
          decodeFull(decoder);
        } else if (symbol > 2) {
          last_ = (last_ + symbol - 2) & 3;
          continue;
        }
      } else {
        const std::uint32_t symbol = decoder.decodeSymbol(multi_);
        if (symbol < kMultiUnchanged) {
          times_[last_] = plus(times_[last_], decodeMultiple(decoder, symbol));
        } else if (symbol == kMultiCodeFull) {
          decodeFull(decoder);
        } else if (symbol > kMultiCodeFull) {
          last_ = (last_ + symbol - kMultiCodeFull) & 3;
          continue;
        }
      }
      storeLe(item, times_[last_]);
      return;
    }
  }

 private:
  // The first of the other three sequences (1..3 ahead) whose time is within int32 of t, or 0.
  int closeSequence(std::int64_t t) const {
    for (int i = 1; i < 4; ++i) {
      const std::int64_t d = static_cast<std::int64_t>(static_cast<std::uint64_t>(t) -
                                                       static_cast<std::uint64_t>(times_[(last_ + i) & 3]));
      if (fitsInt32(d)) return i;
    }
    return 0;
  }

  // A difference that the last one (diffs_[last_] != 0) predicts up to a rounded multiple.
  void encodeMultiple(LazEncoder& encoder, std::int32_t diff) {
    const std::int32_t last = diffs_[last_];
    const std::int32_t multi = roundRatio(static_cast<float>(diff) / static_cast<float>(last));
    if (multi == 1) {
      encoder.encodeSymbol(multi_, 1);
      codec_.encode(encoder, last, diff, 1);
      extremes_[last_] = 0;
    } else if (multi > 0 && multi < static_cast<std::int32_t>(kMulti)) {
      encoder.encodeSymbol(multi_, static_cast<std::uint32_t>(multi));
      codec_.encode(encoder, wrappingProduct(multi, last), diff, multi < 10 ? 2 : 3);
    } else if (multi >= static_cast<std::int32_t>(kMulti)) {
      encoder.encodeSymbol(multi_, kMulti);
      codec_.encode(encoder, wrappingProduct(kMulti, last), diff, 4);
      countExtreme(diff);
    } else if (multi < 0 && multi > kMultiMinus) {
      encoder.encodeSymbol(multi_, static_cast<std::uint32_t>(static_cast<std::int32_t>(kMulti) - multi));
      codec_.encode(encoder, wrappingProduct(multi, last), diff, 5);
    } else if (multi < 0) {
      encoder.encodeSymbol(multi_, kMulti - kMultiMinus);
      codec_.encode(encoder, wrappingProduct(kMultiMinus, last), diff, 6);
      countExtreme(diff);
    } else {
      encoder.encodeSymbol(multi_, 0);
      codec_.encode(encoder, 0, diff, 7);
      countExtreme(diff);
    }
  }

  std::int32_t decodeMultiple(LazDecoder& decoder, std::uint32_t symbol) {
    const std::int32_t last = diffs_[last_];
    if (symbol == 1) {
      extremes_[last_] = 0;
      return codec_.decode(decoder, last, 1);
    }
    std::int32_t diff;
    if (symbol == 0) {
      diff = codec_.decode(decoder, 0, 7);
      countExtreme(diff);
    } else if (symbol < kMulti) {
      const auto multi = static_cast<std::int32_t>(symbol);
      diff = codec_.decode(decoder, wrappingProduct(multi, last), multi < 10 ? 2 : 3);
    } else if (symbol == kMulti) {
      diff = codec_.decode(decoder, wrappingProduct(kMulti, last), 4);
      countExtreme(diff);
    } else {
      const std::int32_t multi = static_cast<std::int32_t>(kMulti) - static_cast<std::int32_t>(symbol);
      if (multi > kMultiMinus) {
        diff = codec_.decode(decoder, wrappingProduct(multi, last), 5);
      } else {
        diff = codec_.decode(decoder, wrappingProduct(kMultiMinus, last), 6);
        countExtreme(diff);
      }
    }
    return diff;
  }

  // After more than three differences far from the prediction, the last one becomes the new one.
  void countExtreme(std::int32_t diff) {
    if (++extremes_[last_] > 3) {
      diffs_[last_] = diff;
      extremes_[last_] = 0;
    }
  }

  void decodeFull(LazDecoder& decoder) {
    next_ = (next_ + 1) & 3;
    const auto high = static_cast<std::uint32_t>(
        codec_.decode(decoder, static_cast<std::int32_t>(times_[last_] >> 32), 8));
    times_[next_] = static_cast<std::int64_t>((static_cast<std::uint64_t>(high) << 32) |
                                              decoder.readInt());
    last_ = next_;
    diffs_[last_] = 0;
    extremes_[last_] = 0;
  }

  std::array<std::int64_t, 4> times_{};
  std::array<std::int32_t, 4> diffs_{};
  std::array<std::int32_t, 4> extremes_{};
  std::uint32_t last_ = 0, next_ = 0;
  LazSymbolModel multi_{kMultiTotal};
  LazSymbolModel zero_diff_{kZeroDiffSymbols};
  LazIntegerCodec codec_{32, 9};
};

// --- RGB12 v2: 16-bit colours, the bytes of red predicting green and blue ---

std::uint8_t clampByte(int v) { return static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v)); }

struct Rgb {
  std::array<std::uint16_t, 3> c{};
  static Rgb load(const std::uint8_t* b) {
    return Rgb{{loadLe<std::uint16_t>(b), loadLe<std::uint16_t>(b + 2), loadLe<std::uint16_t>(b + 4)}};
  }
  void store(std::uint8_t* b) const {
    for (int i = 0; i < 3; ++i) storeLe(b + 2 * i, c[i]);
  }
};

class Rgb12Item : public PointwiseItem {
 public:
  void first(const std::uint8_t* raw) override { last_ = Rgb::load(raw); }

  // Symbol bits: 0/1 red low/high byte changed, 2/3 green, 4/5 blue, 6: not grey (r = g = b).
  void encode(LazEncoder& encoder, const std::uint8_t* item) override {
    const Rgb v = Rgb::load(item);
    const auto byteOf = [](std::uint16_t x, int high) { return high ? x >> 8 : x & 0xFF; };
    std::uint32_t symbol = 0;
    for (int channel = 0; channel < 3; ++channel)
      for (int high = 0; high < 2; ++high)
        if (byteOf(v.c[channel], high) != byteOf(last_.c[channel], high))
          symbol |= 1u << (2 * channel + high);
    if ((v.c[0] & 0xFF) != (v.c[1] & 0xFF) || (v.c[0] & 0xFF) != (v.c[2] & 0xFF) ||
        (v.c[0] >> 8) != (v.c[1] >> 8) || (v.c[0] >> 8) != (v.c[2] >> 8))
      symbol |= 1u << 6;
    encoder.encodeSymbol(used_, symbol);
    for (int high = 0; high < 2; ++high) {
      const int red = static_cast<int>(byteOf(v.c[0], high)) - static_cast<int>(byteOf(last_.c[0], high));
      if (symbol & (1u << high)) encoder.encodeSymbol(diff_[high], static_cast<std::uint8_t>(red));
    }
    if (symbol & (1u << 6)) {
      for (int high = 0; high < 2; ++high) {
        int diff = static_cast<int>(byteOf(v.c[0], high)) - static_cast<int>(byteOf(last_.c[0], high));
        if (symbol & (1u << (2 + high)))
          encoder.encodeSymbol(diff_[2 + high],
                               static_cast<std::uint8_t>(static_cast<int>(byteOf(v.c[1], high)) -
                                                         clampByte(diff + static_cast<int>(byteOf(last_.c[1], high)))));
        if (symbol & (1u << (4 + high))) {
          diff = (diff + static_cast<int>(byteOf(v.c[1], high)) - static_cast<int>(byteOf(last_.c[1], high))) / 2;
          encoder.encodeSymbol(diff_[4 + high],
                               static_cast<std::uint8_t>(static_cast<int>(byteOf(v.c[2], high)) -
                                                         clampByte(diff + static_cast<int>(byteOf(last_.c[2], high)))));
        }
      }
    }
    last_ = v;
  }

  void decode(LazDecoder& decoder, std::uint8_t* item) override {
    const std::uint32_t symbol = decoder.decodeSymbol(used_);
    std::array<std::array<int, 2>, 3> bytes{};  // [channel][low, high]
    const auto lastByte = [this](int channel, int high) {
      return static_cast<int>(high ? last_.c[channel] >> 8 : last_.c[channel] & 0xFF);
    };
    for (int high = 0; high < 2; ++high)
      bytes[0][high] = symbol & (1u << high)
                           ? static_cast<std::uint8_t>(decoder.decodeSymbol(diff_[high]) + lastByte(0, high))
                           : lastByte(0, high);
    if (symbol & (1u << 6)) {
      for (int high = 0; high < 2; ++high) {
        int diff = bytes[0][high] - lastByte(0, high);
        bytes[1][high] = symbol & (1u << (2 + high))
                             ? static_cast<std::uint8_t>(decoder.decodeSymbol(diff_[2 + high]) +
                                                         clampByte(diff + lastByte(1, high)))
                             : lastByte(1, high);
        if (symbol & (1u << (4 + high))) {
          diff = (diff + bytes[1][high] - lastByte(1, high)) / 2;
          bytes[2][high] = static_cast<std::uint8_t>(decoder.decodeSymbol(diff_[4 + high]) +
                                                     clampByte(diff + lastByte(2, high)));
        } else {
          bytes[2][high] = lastByte(2, high);
        }
      }
    } else {
      bytes[1] = bytes[0];
      bytes[2] = bytes[0];
    }
    for (int channel = 0; channel < 3; ++channel)
      last_.c[channel] = static_cast<std::uint16_t>(bytes[channel][0] | (bytes[channel][1] << 8));
    last_.store(item);
  }

 private:
  Rgb last_;
  LazSymbolModel used_{128};
  // Red low/high, green low/high, blue low/high.
  std::array<LazSymbolModel, 6> diff_{LazSymbolModel(256), LazSymbolModel(256), LazSymbolModel(256),
                                      LazSymbolModel(256), LazSymbolModel(256), LazSymbolModel(256)};
};

// --- BYTE v2: extra bytes, each the difference from its last value in its own model ---

class ByteItem : public PointwiseItem {
 public:
  explicit ByteItem(std::size_t count) : last_(count), models_(count, LazSymbolModel(256)) {}
  void first(const std::uint8_t* raw) override { std::memcpy(last_.data(), raw, last_.size()); }
  void encode(LazEncoder& encoder, const std::uint8_t* item) override {
    for (std::size_t i = 0; i < last_.size(); ++i) {
      encoder.encodeSymbol(models_[i], static_cast<std::uint8_t>(item[i] - last_[i]));
      last_[i] = item[i];
    }
  }
  void decode(LazDecoder& decoder, std::uint8_t* item) override {
    for (std::size_t i = 0; i < last_.size(); ++i)
      item[i] = last_[i] = static_cast<std::uint8_t>(last_[i] + decoder.decodeSymbol(models_[i]));
  }

 private:
  std::vector<std::uint8_t> last_;
  std::vector<LazSymbolModel> models_;
};

// --- the chunk ---

struct PointwiseRecord {
  std::vector<std::unique_ptr<PointwiseItem>> items;
  std::vector<std::size_t> offsets;  // of each item in the record
  std::size_t size = 0;

  explicit PointwiseRecord(const std::vector<LazItem>& layout) {
    for (const LazItem& item : layout) {
      if (item.version != 2)
        throw Error("LAZ: pointwise item type " + std::to_string(static_cast<int>(item.type)) +
                    " version " + std::to_string(item.version) + " is not supported (version 2 is)");
      switch (item.type) {
        case LazItemType::Point10: items.push_back(std::make_unique<Point10Item>()); break;
        case LazItemType::GpsTime11: items.push_back(std::make_unique<GpsTime11Item>()); break;
        case LazItemType::Rgb12: items.push_back(std::make_unique<Rgb12Item>()); break;
        case LazItemType::Byte: items.push_back(std::make_unique<ByteItem>(item.size)); break;
        default:
          throw Error("LAZ: item type " + std::to_string(static_cast<int>(item.type)) +
                      " has no pointwise compressor");
      }
      offsets.push_back(size);
      size += item.size;
    }
  }
};

class PointwiseChunkEncoder : public LazChunkEncoder {
 public:
  explicit PointwiseChunkEncoder(const std::vector<LazItem>& items) : record_(items) {}

  void add(const std::uint8_t* record) override {
    if (first_.empty()) {
      first_.assign(record, record + record_.size);
      for (std::size_t i = 0; i < record_.items.size(); ++i)
        record_.items[i]->first(record + record_.offsets[i]);
      return;
    }
    for (std::size_t i = 0; i < record_.items.size(); ++i)
      record_.items[i]->encode(encoder_, record + record_.offsets[i]);
  }

  std::vector<std::uint8_t> finish() override {
    encoder_.done();
    std::vector<std::uint8_t> chunk = std::move(first_);
    chunk.insert(chunk.end(), encoder_.bytes().begin(), encoder_.bytes().end());
    return chunk;
  }

 private:
  PointwiseRecord record_;
  std::vector<std::uint8_t> first_;
  LazEncoder encoder_;
};

class PointwiseChunkDecoder : public LazChunkDecoder {
 public:
  PointwiseChunkDecoder(const std::vector<LazItem>& items, const std::uint8_t* begin,
                        const std::uint8_t* end)
      : record_(items), begin_(begin), end_(end) {}

  void next(std::uint8_t* record) override {
    if (!started_) {
      if (static_cast<std::size_t>(end_ - begin_) < record_.size)
        throw Error("corrupt LAZ chunk: " + std::to_string(end_ - begin_) +
                    " bytes, less than one raw record (" + std::to_string(record_.size) + ")");
      std::memcpy(record, begin_, record_.size);
      for (std::size_t i = 0; i < record_.items.size(); ++i)
        record_.items[i]->first(record + record_.offsets[i]);
      decoder_ = LazDecoder(begin_ + record_.size, end_);
      started_ = true;
      return;
    }
    for (std::size_t i = 0; i < record_.items.size(); ++i)
      record_.items[i]->decode(decoder_, record + record_.offsets[i]);
    // The encoder pads its stream with 2-3 zero bytes past the decoder's 4-byte look-ahead.
    if (decoder_.overrun() > 4)
      throw Error("corrupt LAZ chunk: the arithmetic stream ends before its points");
  }

 private:
  PointwiseRecord record_;
  const std::uint8_t* begin_;
  const std::uint8_t* end_;
  LazDecoder decoder_;
  bool started_ = false;
};

}  // namespace

std::unique_ptr<LazChunkEncoder> makePointwiseChunkEncoder(const std::vector<LazItem>& items) {
  return std::make_unique<PointwiseChunkEncoder>(items);
}

std::unique_ptr<LazChunkDecoder> makePointwiseChunkDecoder(const std::vector<LazItem>& items,
                                                           const std::uint8_t* begin,
                                                           const std::uint8_t* end) {
  return std::make_unique<PointwiseChunkDecoder>(items, begin, end);
}

}  // namespace aerial_lift
