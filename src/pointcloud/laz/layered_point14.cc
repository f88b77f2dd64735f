// POINT14 in LAZ's layered chunked compressor (item version 3), both directions. Written by hand
// from the LAZ format description, as Debian 12 packages no LAZ library; the contexts, tables and
// update rules below are the format's, so that our streams and LASzip's are the same bytes.
//
// A point is coded against the last point of its scanner channel, field by field into nine
// layers: the returns and X/Y (with a 7-bit mask of what else changed), Z, classification, flags,
// intensity, scan angle, user data, point source ID and GPS time.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/laz/integer_codec.h"
#include "aerial_lift/pointcloud/laz/layered_parts.h"
#include "aerial_lift/pointcloud/laz/laz_predictors.h"

namespace aerial_lift {
namespace {

// The layers, in the chunk's order.
enum Layer : std::size_t {
  kReturnsXY,
  kZ,
  kClassification,
  kFlags,
  kIntensity,
  kScanAngle,
  kUserData,
  kPointSource,
  kGpsTime,
};

// The bits of the changed-values mask that starts every point but the first.
constexpr std::uint32_t kReturnStepBits = 0x03;  // return number: 1 = +1, 2 = -1, 3 = other
constexpr std::uint32_t kReturnCountBit = 1u << 2;
constexpr std::uint32_t kScanAngleBit = 1u << 3;
constexpr std::uint32_t kGpsTimeBit = 1u << 4;
constexpr std::uint32_t kPointSourceBit = 1u << 5;
constexpr std::uint32_t kChannelBit = 1u << 6;

// --- the record ---

// The 30 bytes of a LAS 1.4 point (formats 6-10), unpacked.
struct Point14 {
  std::int32_t x = 0, y = 0, z = 0;
  std::uint16_t intensity = 0;
  std::uint8_t returns = 0;  // return number (bits 0-3), number of returns (4-7)
  std::uint8_t flags = 0;    // classification flags (0-3), channel (4-5), scan direction, edge
  std::uint8_t classification = 0;
  std::uint8_t user_data = 0;
  std::int16_t scan_angle = 0;
  std::uint16_t point_source = 0;
  std::uint64_t gps_time = 0;  // the double's bits

  static Point14 read(const std::uint8_t* b) {
    Point14 p;
    p.x = static_cast<std::int32_t>(loadLe<std::uint32_t>(b));
    p.y = static_cast<std::int32_t>(loadLe<std::uint32_t>(b + 4));
    p.z = static_cast<std::int32_t>(loadLe<std::uint32_t>(b + 8));
    p.intensity = loadLe<std::uint16_t>(b + 12);
    p.returns = b[14];
    p.flags = b[15];
    p.classification = b[16];
    p.user_data = b[17];
    p.scan_angle = static_cast<std::int16_t>(loadLe<std::uint16_t>(b + 18));
    p.point_source = loadLe<std::uint16_t>(b + 20);
    p.gps_time = static_cast<std::uint64_t>(loadLe<std::uint32_t>(b + 22)) |
                 static_cast<std::uint64_t>(loadLe<std::uint32_t>(b + 26)) << 32;
    return p;
  }

  void write(std::uint8_t* b) const {
    storeLe<std::uint32_t>(b, static_cast<std::uint32_t>(x));
    storeLe<std::uint32_t>(b + 4, static_cast<std::uint32_t>(y));
    storeLe<std::uint32_t>(b + 8, static_cast<std::uint32_t>(z));
    storeLe<std::uint16_t>(b + 12, intensity);
    b[14] = returns;
    b[15] = flags;
    b[16] = classification;
    b[17] = user_data;
    storeLe<std::uint16_t>(b + 18, static_cast<std::uint16_t>(scan_angle));
    storeLe<std::uint16_t>(b + 20, point_source);
    storeLe<std::uint32_t>(b + 22, static_cast<std::uint32_t>(gps_time));
    storeLe<std::uint32_t>(b + 26, static_cast<std::uint32_t>(gps_time >> 32));
  }

  std::uint32_t returnNumber() const { return returns & 0x0Fu; }
  std::uint32_t numberOfReturns() const { return returns >> 4; }
  void setReturns(std::uint32_t number, std::uint32_t count) {
    returns = static_cast<std::uint8_t>(count << 4 | number);
  }
  std::uint32_t channel() const { return (flags >> 4) & 0x03u; }
  void setChannel(std::uint32_t channel) {
    flags = static_cast<std::uint8_t>((flags & ~0x30u) | channel << 4);
  }
  // The flags as the format codes them, without the channel (coded on its own): classification
  // flags in bits 0-3, scan direction in bit 4, edge of flight line in bit 5.
  std::uint32_t codedFlags() const { return (flags & 0x0Fu) | ((flags >> 2) & 0x30u); }
  void setCodedFlags(std::uint32_t coded) {
    flags = static_cast<std::uint8_t>((flags & 0x30u) | (coded & 0x0Fu) | (coded & 0x30u) << 2);
  }
};

// LASzip compares GPS times as doubles: +0.0 after -0.0 is no change (and decodes as -0.0), a NaN
// is always a change. Following it keeps our chunks the same bytes as LASzip's.
bool gpsTimeChanged(std::uint64_t time, std::uint64_t last) {
  double a, b;
  std::memcpy(&a, &time, sizeof a);
  std::memcpy(&b, &last, sizeof b);
  return std::isless(a, b) || std::isgreater(a, b) || std::isunordered(a, b);
}

// --- the contexts ---

// Which of six return classes (single, first, last, intermediate ... of how many) the return
// number r (column) of n returns (row) falls in: a table of the format.
// clang-format off
constexpr std::uint8_t kReturnClass[16][16] = {
    {0, 1, 2, 3, 4, 5, 3, 4, 4, 5, 5, 5, 5, 5, 5, 5},
    {1, 0, 1, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3},
    {2, 1, 2, 4, 4, 4, 4, 4, 4, 4, 4, 3, 3, 3, 3, 3},
    {3, 3, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4},
    {4, 3, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4},
    {5, 3, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4},
    {3, 3, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4},
    {4, 3, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4},
    {4, 3, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4},
    {5, 3, 4, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4},
    {5, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4},
    {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 4, 4, 4},
    {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 4, 4},
    {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 4},
    {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5},
    {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5},
};
// clang-format on

// The X/Y difference medians kept per return class and GPS time change (12).
std::uint32_t coordinateContext(std::uint32_t n, std::uint32_t r, bool gps_time_changed) {
  return static_cast<std::uint32_t>(kReturnClass[n][r]) << 1 | (gps_time_changed ? 1u : 0u);
}

// The Z predictions kept per distance between the return number and count, up to 7 (8).
std::uint32_t zLevel(std::uint32_t n, std::uint32_t r) {
  return std::min(n > r ? n - r : r - n, 7u);
}

// The Y codec's context: X's corrector bit length (even, up to 20) and whether a single return.
std::uint32_t yContext(std::uint32_t x_bits, std::uint32_t n) {
  return (std::min(x_bits, 20u) & ~1u) | (n == 1 ? 1u : 0u);
}

// The Z codec's context: the mean of X's and Y's bit lengths (even, up to 18), single return.
std::uint32_t zContext(std::uint32_t x_bits, std::uint32_t y_bits, std::uint32_t n) {
  return (std::min((x_bits + y_bits) / 2, 18u) & ~1u) | (n == 1 ? 1u : 0u);
}

// The classification models: by the last class (its low 5 bits) and whether a single return.
std::uint32_t classificationContext(std::uint8_t last_class, std::uint32_t n, std::uint32_t r) {
  return static_cast<std::uint32_t>(last_class & 0x1F) << 1 | (r == 1 && r >= n ? 1u : 0u);
}

// The intensity predictions: by GPS time change, last return, first return (8); the codec's
// context drops the GPS time bit.
std::uint32_t intensityContext(std::uint32_t n, std::uint32_t r, bool gps_time_changed) {
  return (gps_time_changed ? 1u : 0u) | (r >= n ? 2u : 0u) | (r == 1 ? 4u : 0u);
}

// How the return number moved: 0 not, 1 up by one, 2 down by one (mod 16), 3 otherwise.
std::uint32_t returnStep(std::uint32_t last, std::uint32_t now) {
  if (now == last) return 0;
  if (now == (last + 1) % 16) return 1;
  if (now == (last + 15) % 16) return 2;
  return 3;
}

// --- GPS time ---

// The multiplier symbols: 1..499 the ratio to the last difference, 500 larger, 501..509 the
// negative ratios -1..-9, 510 smaller, 0 a ratio near zero; 511 a new full time, 512..514 a
// switch to another of the four time sequences.
constexpr std::int32_t kMultiMax = 500;
constexpr std::int32_t kMultiMin = -10;
constexpr std::uint32_t kMultiFullTime = kMultiMax - kMultiMin + 1;
constexpr std::uint32_t kMultiSymbols = kMultiFullTime + 4;
// A valid stream switches sequence at most once per point (the encoder switches to one whose
// difference fits); more means a corrupt stream, which must not loop for long.
constexpr int kMaxSequenceSwitches = 3;

// The GPS time coder of one channel: four time sequences (interleaved pulses: the scanner's
// flight lines, several lasers), each with its last time and its last regular difference of the
// doubles' bits; `current` is the sequence in use, `newest` the one started last.
struct GpsTimeState {
  explicit GpsTimeState(std::uint64_t first) { last_time[0] = first; }

  std::array<std::uint64_t, 4> last_time{};
  std::array<std::int32_t, 4> last_difference{};
  std::array<std::int32_t, 4> extreme_count{};  // ratios off the scale since the difference was set
  std::uint32_t current = 0;
  std::uint32_t newest = 0;
  LazSymbolModel multiplier{kMultiSymbols};
  LazSymbolModel zero_difference{5};  // after a zero difference: 0 fits, 1 full, 2..4 switch
  LazIntegerCodec codec{32, 9};

  // After a ratio off the scale: the fourth in a row makes the difference the new regular one.
  void countExtreme(std::int32_t difference) {
    if (++extreme_count[current] > 3) {
      last_difference[current] = difference;
      extreme_count[current] = 0;
    }
  }
  void switchSequence(std::uint32_t steps) { current = (current + steps) & 3; }
  void startSequence() {
    newest = (newest + 1) & 3;
    current = newest;
    last_difference[current] = 0;
    extreme_count[current] = 0;
  }
};

std::int32_t highWord(std::uint64_t time) { return static_cast<std::int32_t>(time >> 32); }

// Whether `time` is within a 32-bit difference of `reference` (the doubles' bits as integers).
bool differenceFits(std::uint64_t time, std::uint64_t reference, std::int32_t& difference) {
  const auto wide = static_cast<std::int64_t>(time - reference);
  difference = static_cast<std::int32_t>(wide);
  return wide == difference;
}

// --- the per-channel context ---

// The models and last values of one scanner channel. A context starts from the last point coded
// (of whichever channel): its values are the predictions of the channel's first point.
struct Point14Channel {
  explicit Point14Channel(const Point14& seed) : last(seed), gps(seed.gps_time) {
    last_z.fill(seed.z);
    last_intensity.fill(seed.intensity);
  }

  Point14 last;
  bool last_gps_time_changed = false;

  // returns and X/Y layer
  LazyModels<8> changed_values{128};      // by changeContext()
  LazSymbolModel channel_step{3};         // the new channel, 1..3 after the last (mod 4)
  LazyModels<16> return_count{16};        // by the last count
  LazyModels<16> return_number{16};       // by the last number, when the GPS time changed
  LazSymbolModel return_number_step{13};  // the number's step 2..14, when the GPS time did not
  LazIntegerCodec dx{32, 2};
  LazIntegerCodec dy{32, 22};
  std::array<Median5, 12> x_median, y_median;
  // Z layer
  LazIntegerCodec z{32, 20};
  std::array<std::int32_t, 8> last_z;
  // the other layers
  LazyModels<64> classification{256};
  LazyModels<64> flags{64};  // by the last coded flags
  LazIntegerCodec intensity{16, 4};
  std::array<std::uint16_t, 8> last_intensity;
  LazIntegerCodec scan_angle{16, 2};
  LazyModels<64> user_data{256};  // by the last user data / 4
  LazIntegerCodec point_source{16, 1};
  GpsTimeState gps;
};

// The context of the changed-values mask: whether the last point was a first and / or a last
// return, and whether its GPS time changed.
std::uint32_t changeContext(const Point14Channel& c) {
  const std::uint32_t r = c.last.returnNumber(), n = c.last.numberOfReturns();
  return (r == 1 ? 1u : 0u) | (r >= n ? 2u : 0u) | (c.last_gps_time_changed ? 4u : 0u);
}

// What both directions share: the four channels' contexts and the channel of the last point.
class Point14State {
 public:
  std::uint32_t start(const Point14& first) {
    current_ = first.channel();
    channels_[current_] = std::make_unique<Point14Channel>(first);
    return current_;
  }

  std::uint32_t currentChannel() const { return current_; }
  Point14Channel& current() { return *channels_[current_]; }

  // The context of `channel`, made from the last point if the chunk has not used it yet.
  Point14Channel& enter(std::uint32_t channel) {
    auto& slot = channels_[channel];
    if (!slot) slot = std::make_unique<Point14Channel>(channels_[current_]->last);
    return *slot;
  }

  // Records the point just coded in context `c` and returns the context of the other parts.
  std::uint32_t finishPoint(Point14Channel& c, const Point14& point, bool gps_time_changed) {
    const bool switched = point.channel() != current_;
    c.last = point;
    c.last_gps_time_changed = gps_time_changed;
    current_ = point.channel();
    return switched ? current_ : 0;
  }

 private:
  std::array<std::unique_ptr<Point14Channel>, 4> channels_;
  std::uint32_t current_ = 0;
};

Error corrupt(const std::string& problem) { return Error("corrupt LAZ chunk: " + problem); }

}  // namespace

// --- encoder ---

struct LayeredPoint14Encoder::Impl {
  Point14State state;
  std::array<LazLayerWriter, kLayers> layers;

  Impl() {
    // LASzip always keeps these two.
    layers[kReturnsXY].kept = true;
    layers[kZ].kept = true;
  }

  // The coder of layer `l`, which the chunk keeps once its field has changed.
  LazEncoder& keptIf(bool changed, Layer l) {
    if (changed) layers[l].kept = true;
    return layers[l].coder;
  }

  std::uint32_t encode(const Point14& p);
  void encodeReturnsAndXY(Point14Channel& previous, Point14Channel& c, const Point14& p,
                          bool gps_time_changed);
  void encodeGpsTime(GpsTimeState& g, std::uint64_t time);
  void encodeWithMultiplier(GpsTimeState& g, std::int32_t difference);
  void encodeFullTime(GpsTimeState& g, std::uint64_t time);
};

std::uint32_t LayeredPoint14Encoder::Impl::encode(const Point14& p) {
  Point14Channel& previous = state.current();
  Point14Channel& c = state.enter(p.channel());
  const Point14 last = c.last;
  const bool gps_time_changed = gpsTimeChanged(p.gps_time, last.gps_time);
  const std::uint32_t n = p.numberOfReturns(), r = p.returnNumber();

  encodeReturnsAndXY(previous, c, p, gps_time_changed);

  const std::uint32_t level = zLevel(n, r);
  c.z.encode(layers[kZ].coder, c.last_z[level], p.z, zContext(c.dx.k(), c.dy.k(), n));
  c.last_z[level] = p.z;

  keptIf(p.classification != last.classification, kClassification)
      .encodeSymbol(c.classification[classificationContext(last.classification, n, r)],
                    p.classification);
  keptIf(p.codedFlags() != last.codedFlags(), kFlags)
      .encodeSymbol(c.flags[last.codedFlags()], p.codedFlags());

  const std::uint32_t i = intensityContext(n, r, gps_time_changed);
  c.intensity.encode(keptIf(p.intensity != last.intensity, kIntensity), c.last_intensity[i],
                     p.intensity, i >> 1);
  c.last_intensity[i] = p.intensity;

  if (p.scan_angle != last.scan_angle)
    c.scan_angle.encode(keptIf(true, kScanAngle), last.scan_angle, p.scan_angle,
                        gps_time_changed ? 1 : 0);
  keptIf(p.user_data != last.user_data, kUserData)
      .encodeSymbol(c.user_data[last.user_data / 4], p.user_data);
  if (p.point_source != last.point_source)
    c.point_source.encode(keptIf(true, kPointSource), last.point_source, p.point_source, 0);
  if (gps_time_changed) encodeGpsTime(c.gps, p.gps_time);

  return state.finishPoint(c, p, gps_time_changed);
}

void LayeredPoint14Encoder::Impl::encodeReturnsAndXY(Point14Channel& previous, Point14Channel& c,
                                                     const Point14& p, bool gps_time_changed) {
  LazEncoder& out = layers[kReturnsXY].coder;
  const Point14& last = c.last;
  const std::uint32_t n = p.numberOfReturns(), r = p.returnNumber();
  const std::uint32_t last_n = last.numberOfReturns(), last_r = last.returnNumber();
  const std::uint32_t last_channel = state.currentChannel();
  const bool switched = p.channel() != last_channel;
  const std::uint32_t step = returnStep(last_r, r);

  const std::uint32_t changed =
      step | (n != last_n ? kReturnCountBit : 0) |
      (p.scan_angle != last.scan_angle ? kScanAngleBit : 0) | (gps_time_changed ? kGpsTimeBit : 0) |
      (p.point_source != last.point_source ? kPointSourceBit : 0) | (switched ? kChannelBit : 0);
  // The mask and the channel use the last point's context: the decoder learns the new one here.
  out.encodeSymbol(previous.changed_values[changeContext(previous)], changed);
  if (switched) out.encodeSymbol(previous.channel_step, (p.channel() + 3 - last_channel) % 4);
  if (n != last_n) out.encodeSymbol(c.return_count[last_n], n);
  if (step == 3) {
    if (gps_time_changed)
      out.encodeSymbol(c.return_number[last_r], r);
    else
      out.encodeSymbol(c.return_number_step, (r + 14 - last_r) % 16);
  }

  const std::uint32_t m = coordinateContext(n, r, gps_time_changed);
  const std::int32_t dx = wrappingDifference(p.x, last.x);
  c.dx.encode(out, c.x_median[m].get(), dx, n == 1 ? 1 : 0);
  c.x_median[m].add(dx);
  const std::int32_t dy = wrappingDifference(p.y, last.y);
  c.dy.encode(out, c.y_median[m].get(), dy, yContext(c.dx.k(), n));
  c.y_median[m].add(dy);
}

void LayeredPoint14Encoder::Impl::encodeGpsTime(GpsTimeState& g, std::uint64_t time) {
  LazEncoder& out = keptIf(true, kGpsTime);
  for (;;) {
    std::int32_t difference = 0;
    if (g.last_difference[g.current] == 0) {
      std::uint32_t steps = 0;
      while (steps < 4 && !differenceFits(time, g.last_time[(g.current + steps) & 3], difference))
        ++steps;
      if (steps == 0) {
        out.encodeSymbol(g.zero_difference, 0);
        g.codec.encode(out, 0, difference, 0);
        g.last_difference[g.current] = difference;
        g.extreme_count[g.current] = 0;
      } else if (steps < 4) {
        out.encodeSymbol(g.zero_difference, steps + 1);
        g.switchSequence(steps);
        continue;
      } else {
        out.encodeSymbol(g.zero_difference, 1);
        encodeFullTime(g, time);
      }
    } else if (differenceFits(time, g.last_time[g.current], difference)) {
      encodeWithMultiplier(g, difference);
    } else {
      std::uint32_t steps = 1;
      while (steps < 4 && !differenceFits(time, g.last_time[(g.current + steps) & 3], difference))
        ++steps;
      if (steps < 4) {
        out.encodeSymbol(g.multiplier, kMultiFullTime + steps);
        g.switchSequence(steps);
        continue;
      }
      out.encodeSymbol(g.multiplier, kMultiFullTime);
      encodeFullTime(g, time);
    }
    g.last_time[g.current] = time;
    return;
  }
}

void LayeredPoint14Encoder::Impl::encodeWithMultiplier(GpsTimeState& g, std::int32_t difference) {
  LazEncoder& out = layers[kGpsTime].coder;
  const std::int32_t last = g.last_difference[g.current];
  const std::int32_t multi = roundRatio(static_cast<float>(difference) / static_cast<float>(last));
  if (multi == 1) {
    out.encodeSymbol(g.multiplier, 1);
    g.codec.encode(out, last, difference, 1);
    g.extreme_count[g.current] = 0;
  } else if (multi > 1 && multi < kMultiMax) {
    out.encodeSymbol(g.multiplier, static_cast<std::uint32_t>(multi));
    g.codec.encode(out, wrappingProduct(multi, last), difference, multi < 10 ? 2 : 3);
  } else if (multi >= kMultiMax) {
    out.encodeSymbol(g.multiplier, kMultiMax);
    g.codec.encode(out, wrappingProduct(kMultiMax, last), difference, 4);
    g.countExtreme(difference);
  } else if (multi < 0 && multi > kMultiMin) {
    out.encodeSymbol(g.multiplier, static_cast<std::uint32_t>(kMultiMax - multi));
    g.codec.encode(out, wrappingProduct(multi, last), difference, 5);
  } else if (multi <= kMultiMin) {
    out.encodeSymbol(g.multiplier, static_cast<std::uint32_t>(kMultiMax - kMultiMin));
    g.codec.encode(out, wrappingProduct(kMultiMin, last), difference, 6);
    g.countExtreme(difference);
  } else {
    out.encodeSymbol(g.multiplier, 0);
    g.codec.encode(out, 0, difference, 7);
    g.countExtreme(difference);
  }
}

void LayeredPoint14Encoder::Impl::encodeFullTime(GpsTimeState& g, std::uint64_t time) {
  LazEncoder& out = layers[kGpsTime].coder;
  g.codec.encode(out, highWord(g.last_time[g.current]), highWord(time), 8);
  out.writeInt(static_cast<std::uint32_t>(time));
  g.startSequence();
}

LayeredPoint14Encoder::LayeredPoint14Encoder() : impl_(std::make_unique<Impl>()) {}
LayeredPoint14Encoder::~LayeredPoint14Encoder() = default;

std::uint32_t LayeredPoint14Encoder::start(const std::uint8_t* point) {
  return impl_->state.start(Point14::read(point));
}

std::uint32_t LayeredPoint14Encoder::encode(const std::uint8_t* point) {
  return impl_->encode(Point14::read(point));
}

void LayeredPoint14Encoder::finish(std::vector<std::vector<std::uint8_t>>& layers) {
  for (LazLayerWriter& l : impl_->layers) layers.push_back(l.finish());
}

// --- decoder ---

struct LayeredPoint14Decoder::Impl {
  Point14State state;
  std::array<LazLayerReader, kLayers> layers;

  // The layer of a field the mask says changed: a stream without it is corrupt.
  LazDecoder& required(Layer l, const char* field) {
    if (!layers[l].present)
      throw corrupt(std::string("the ") + field + " changes, its layer is empty");
    return layers[l].coder;
  }

  std::uint32_t decode(Point14& p);
  std::uint32_t decodeReturnsAndXY(Point14Channel*& c, Point14& p);
  std::uint64_t decodeGpsTime(GpsTimeState& g);
  std::int32_t decodeWithMultiplier(GpsTimeState& g, std::uint32_t symbol);
  void decodeFullTime(GpsTimeState& g);
};

// Decodes the mask, the returns and X/Y of the next point into `p` (a copy of its context's last
// point, which `context` is set to); returns the mask.
std::uint32_t LayeredPoint14Decoder::Impl::decodeReturnsAndXY(Point14Channel*& context,
                                                              Point14& p) {
  LazDecoder& in = layers[kReturnsXY].coder;
  Point14Channel& previous = state.current();
  const std::uint32_t changed = in.decodeSymbol(previous.changed_values[changeContext(previous)]);
  std::uint32_t channel = state.currentChannel();
  if (changed & kChannelBit) channel = (channel + in.decodeSymbol(previous.channel_step) + 1) % 4;
  Point14Channel& c = state.enter(channel);
  context = &c;
  const Point14& last = c.last;
  p = last;
  p.setChannel(channel);
  const bool gps_time_changed = changed & kGpsTimeBit;

  const std::uint32_t last_n = last.numberOfReturns(), last_r = last.returnNumber();
  const std::uint32_t n =
      changed & kReturnCountBit ? in.decodeSymbol(c.return_count[last_n]) : last_n;
  std::uint32_t r = last_r;
  switch (changed & kReturnStepBits) {
    case 1:
      r = (last_r + 1) % 16;
      break;
    case 2:
      r = (last_r + 15) % 16;
      break;
    case 3:
      r = gps_time_changed ? in.decodeSymbol(c.return_number[last_r])
                           : (last_r + in.decodeSymbol(c.return_number_step) + 2) % 16;
      break;
    default:
      break;
  }
  p.setReturns(r, n);

  const std::uint32_t m = coordinateContext(n, r, gps_time_changed);
  const std::int32_t dx = c.dx.decode(in, c.x_median[m].get(), n == 1 ? 1 : 0);
  p.x = wrappingSum(last.x, dx);
  c.x_median[m].add(dx);
  const std::int32_t dy = c.dy.decode(in, c.y_median[m].get(), yContext(c.dx.k(), n));
  p.y = wrappingSum(last.y, dy);
  c.y_median[m].add(dy);
  return changed;
}

std::uint32_t LayeredPoint14Decoder::Impl::decode(Point14& p) {
  if (!layers[kReturnsXY].present) throw corrupt("the returns and X/Y layer is empty");
  Point14Channel* context = nullptr;
  const std::uint32_t changed = decodeReturnsAndXY(context, p);
  Point14Channel& c = *context;
  const Point14& last = c.last;
  const bool gps_time_changed = changed & kGpsTimeBit;
  const std::uint32_t n = p.numberOfReturns(), r = p.returnNumber();

  // A layer left out means the field keeps its last value throughout the chunk.
  if (layers[kZ].present) {
    const std::uint32_t level = zLevel(n, r);
    p.z = c.z.decode(layers[kZ].coder, c.last_z[level], zContext(c.dx.k(), c.dy.k(), n));
    c.last_z[level] = p.z;
  }
  if (layers[kClassification].present)
    p.classification = static_cast<std::uint8_t>(layers[kClassification].coder.decodeSymbol(
        c.classification[classificationContext(last.classification, n, r)]));
  if (layers[kFlags].present)
    p.setCodedFlags(layers[kFlags].coder.decodeSymbol(c.flags[last.codedFlags()]));
  if (layers[kIntensity].present) {
    const std::uint32_t i = intensityContext(n, r, gps_time_changed);
    p.intensity = static_cast<std::uint16_t>(
        c.intensity.decode(layers[kIntensity].coder, c.last_intensity[i], i >> 1));
    c.last_intensity[i] = p.intensity;
  }
  if (changed & kScanAngleBit)
    p.scan_angle = static_cast<std::int16_t>(c.scan_angle.decode(
        required(kScanAngle, "scan angle"), last.scan_angle, gps_time_changed ? 1 : 0));
  if (layers[kUserData].present)
    p.user_data = static_cast<std::uint8_t>(
        layers[kUserData].coder.decodeSymbol(c.user_data[last.user_data / 4]));
  if (changed & kPointSourceBit)
    p.point_source = static_cast<std::uint16_t>(
        c.point_source.decode(required(kPointSource, "point source ID"), last.point_source, 0));
  if (gps_time_changed) p.gps_time = decodeGpsTime(c.gps);
  return state.finishPoint(c, p, gps_time_changed);
}

std::uint64_t LayeredPoint14Decoder::Impl::decodeGpsTime(GpsTimeState& g) {
  LazDecoder& in = required(kGpsTime, "GPS time");
  for (int switches = 0; switches <= kMaxSequenceSwitches; ++switches) {
    if (g.last_difference[g.current] == 0) {
      const std::uint32_t symbol = in.decodeSymbol(g.zero_difference);
      if (symbol >= 2) {
        g.switchSequence(symbol - 1);
        continue;
      }
      if (symbol == 0) {
        const std::int32_t difference = g.codec.decode(in, 0, 0);
        g.last_difference[g.current] = difference;
        g.last_time[g.current] += static_cast<std::uint64_t>(static_cast<std::int64_t>(difference));
        g.extreme_count[g.current] = 0;
      } else {
        decodeFullTime(g);
      }
    } else {
      const std::uint32_t symbol = in.decodeSymbol(g.multiplier);
      if (symbol > kMultiFullTime) {
        g.switchSequence(symbol - kMultiFullTime);
        continue;
      }
      if (symbol == kMultiFullTime) {
        decodeFullTime(g);
      } else {
        const std::int32_t difference = decodeWithMultiplier(g, symbol);
        g.last_time[g.current] += static_cast<std::uint64_t>(static_cast<std::int64_t>(difference));
      }
    }
    return g.last_time[g.current];
  }
  throw corrupt("the GPS time switches sequence again and again");
}

std::int32_t LayeredPoint14Decoder::Impl::decodeWithMultiplier(GpsTimeState& g,
                                                               std::uint32_t symbol) {
  LazDecoder& in = layers[kGpsTime].coder;
  const std::int32_t last = g.last_difference[g.current];
  const auto multi = static_cast<std::int32_t>(symbol);
  if (multi == 1) {
    const std::int32_t difference = g.codec.decode(in, last, 1);
    g.extreme_count[g.current] = 0;
    return difference;
  }
  if (multi == 0) {
    const std::int32_t difference = g.codec.decode(in, 0, 7);
    g.countExtreme(difference);
    return difference;
  }
  if (multi < kMultiMax)
    return g.codec.decode(in, wrappingProduct(multi, last), multi < 10 ? 2 : 3);
  if (multi == kMultiMax) {
    const std::int32_t difference = g.codec.decode(in, wrappingProduct(kMultiMax, last), 4);
    g.countExtreme(difference);
    return difference;
  }
  const std::int32_t negative = kMultiMax - multi;
  if (negative > kMultiMin) return g.codec.decode(in, wrappingProduct(negative, last), 5);
  const std::int32_t difference = g.codec.decode(in, wrappingProduct(kMultiMin, last), 6);
  g.countExtreme(difference);
  return difference;
}

void LayeredPoint14Decoder::Impl::decodeFullTime(GpsTimeState& g) {
  LazDecoder& in = layers[kGpsTime].coder;
  const auto high =
      static_cast<std::uint32_t>(g.codec.decode(in, highWord(g.last_time[g.current]), 8));
  const std::uint32_t low = in.readInt();
  g.startSequence();
  g.last_time[g.current] = static_cast<std::uint64_t>(high) << 32 | low;
}

LayeredPoint14Decoder::LayeredPoint14Decoder(const LazLayerRange* ranges)
    : impl_(std::make_unique<Impl>()) {
  for (std::size_t l = 0; l < kLayers; ++l) impl_->layers[l].open(ranges[l].begin, ranges[l].end);
}

LayeredPoint14Decoder::~LayeredPoint14Decoder() = default;

std::uint32_t LayeredPoint14Decoder::start(const std::uint8_t* point) {
  return impl_->state.start(Point14::read(point));
}

std::uint32_t LayeredPoint14Decoder::decode(std::uint8_t* point) {
  Point14 p;
  const std::uint32_t context = impl_->decode(p);
  p.write(point);
  return context;
}

std::size_t LayeredPoint14Decoder::overrun() const {
  std::size_t most = 0;
  for (const LazLayerReader& l : impl_->layers) most = std::max(most, l.coder.overrun());
  return most;
}

}  // namespace aerial_lift
