// The layered chunked LAZ compressor (point formats 6-8): round trips of varied records, the
// layers LASzip leaves out, corrupt chunks, and an independent check: npm laz-perf (the LASzip
// codec compiled to WebAssembly, tests/js; run `npm ci --prefix tests/js` first) decodes the
// chunks we encode to the same records; a chunk of laz-perf's own encoder is ours byte for byte.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/laz/chunk_codec.h"
#include "js_check.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using Bytes = std::vector<std::uint8_t>;

int recordLength(int format, int extra_bytes) {
  return 30 + (format == 7 ? 6 : format == 8 ? 8 : 0) + extra_bytes;
}

std::vector<LazItem> itemsOf(int format, int extra_bytes) {
  return LazParameters::forPointFormat(format, extra_bytes).items;
}

template <typename T>
void put(Bytes& record, std::size_t at, T value) {
  std::memcpy(record.data() + at, &value, sizeof value);
}

// Records shaped like a multi-channel airborne scan, with the awkward cases mixed in: pulses of
// 1-15 returns (and out-of-range return numbers), four scanner channels switching in runs,
// interleaved GPS time sequences with jumps, classes / flags / user data / point source / scan
// angle that change now and then, repeated points, and extreme coordinates and values.
class ScanGenerator {
 public:
  ScanGenerator(int format, int extra_bytes, unsigned seed)
      : format_(format), extra_bytes_(extra_bytes), random_(seed) {}

  Bytes records(std::size_t count) {
    Bytes all;
    while (all.size() < count * length()) appendPulse(all);
    all.resize(count * length());
    return all;
  }

  std::size_t length() const {
    return static_cast<std::size_t>(recordLength(format_, extra_bytes_));
  }

 private:
  int uniform(int low, int high) { return std::uniform_int_distribution<int>(low, high)(random_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(random_); }

  void appendPulse(Bytes& all) {
    if (--channel_run_ <= 0) {
      channel_ = static_cast<std::uint8_t>(uniform(0, 3));
      channel_run_ = uniform(1, 40);
    }
    double& time = times_[chance(0.1) ? uniform(0, 3) : channel_];
    time += chance(0.02) ? uniform(1, 5000) * 17.3 : 2.5e-6 * uniform(1, 3);
    const int returns = chance(0.03) ? uniform(6, 15) : uniform(1, 4);
    if (chance(0.05)) scan_angle_ = static_cast<std::int16_t>(uniform(-32768, 32767));
    scan_angle_ = static_cast<std::int16_t>(scan_angle_ + uniform(-3, 3));
    if (chance(0.01)) point_source_ = static_cast<std::uint16_t>(uniform(0, 65535));
    for (int r = 1; r <= returns; ++r) {
      Bytes record(length());
      moveCoordinates();
      put(record, 0, x_);
      put(record, 4, y_);
      put(record, 8, z_);
      put(record, 12, static_cast<std::uint16_t>(chance(0.02) ? 65535 : uniform(0, 4000)));
      const int number = chance(0.01) ? uniform(0, 15) : r;
      record[14] = static_cast<std::uint8_t>((chance(0.01) ? 0 : returns) << 4 | number);
      if (chance(0.03)) class_flags_ = static_cast<std::uint8_t>(uniform(0, 15));
      if (chance(0.02)) scan_direction_ ^= 1;
      record[15] = static_cast<std::uint8_t>(class_flags_ | channel_ << 4 | scan_direction_ << 6 |
                                             (r == returns && chance(0.1) ? 0x80 : 0));
      record[16] = static_cast<std::uint8_t>(r == returns ? (chance(0.3) ? 2 : 6) : 5);
      if (chance(0.005)) record[16] = 255;
      if (chance(0.02)) user_data_ = static_cast<std::uint8_t>(uniform(0, 255));
      record[17] = user_data_;
      put(record, 18, scan_angle_);
      put(record, 20, point_source_);
      put(record, 22, time);
      appendColourAndExtras(record, r);
      all.insert(all.end(), record.begin(), record.end());
      if (chance(0.03)) all.insert(all.end(), record.begin(), record.end());  // a repeat
    }
  }

  void moveCoordinates() {
    if (chance(0.005)) {
      const std::int32_t extremes[] = {std::numeric_limits<std::int32_t>::min(),
                                       std::numeric_limits<std::int32_t>::max(), 0, -1};
      x_ = extremes[uniform(0, 3)];
      y_ = extremes[uniform(0, 3)];
      z_ = extremes[uniform(0, 3)];
      return;
    }
    x_ = static_cast<std::int32_t>(static_cast<std::uint32_t>(x_) + uniform(-300, 700));
    y_ = static_cast<std::int32_t>(static_cast<std::uint32_t>(y_) + uniform(-50, 50));
    z_ = static_cast<std::int32_t>(static_cast<std::uint32_t>(z_) + uniform(-2000, 2000));
  }

  void appendColourAndExtras(Bytes& record, int r) {
    std::size_t at = 30;
    if (format_ >= 7) {
      if (chance(0.2)) {
        for (auto& c : rgb_) c = static_cast<std::uint16_t>(c + uniform(-300, 300));
      }
      if (chance(0.05)) rgb_[1] = rgb_[2] = rgb_[0];  // grey
      if (chance(0.02)) rgb_ = {65535, 0, static_cast<std::uint16_t>(uniform(0, 255))};
      for (std::uint16_t c : rgb_) {
        put(record, at, c);
        at += 2;
      }
    }
    if (format_ == 8) {
      if (chance(0.3)) nir_ = static_cast<std::uint16_t>(nir_ + uniform(-600, 600));
      put(record, at, nir_);
      at += 2;
    }
    for (int e = 0; e < extra_bytes_; ++e, ++at) {
      // A constant byte (its layer is left out), a counter, a return number, noise.
      switch (e % 4) {
        case 0:
          record[at] = 42;
          break;
        case 1:
          record[at] = static_cast<std::uint8_t>(++counter_);
          break;
        case 2:
          record[at] = static_cast<std::uint8_t>(r);
          break;
        default:
          record[at] = static_cast<std::uint8_t>(uniform(0, 255));
          break;
      }
    }
  }

  int format_, extra_bytes_;
  std::mt19937 random_;
  std::uint8_t channel_ = 0;
  int channel_run_ = 0;
  double times_[4] = {1.0e8, 2.0e8, 3.5e8, 4.0e5};
  std::int32_t x_ = 1000000, y_ = -2000000, z_ = 300;
  std::int16_t scan_angle_ = 0;
  std::uint16_t point_source_ = 7;
  std::uint8_t class_flags_ = 0, scan_direction_ = 0, user_data_ = 0;
  std::array<std::uint16_t, 3> rgb_{12000, 30000, 50000};
  std::uint16_t nir_ = 20000;
  std::uint8_t counter_ = 0;
};

Bytes encodeChunk(const std::vector<LazItem>& items, const Bytes& records, std::size_t length) {
  auto encoder = makeLayeredChunkEncoder(items);
  for (std::size_t at = 0; at < records.size(); at += length) encoder->add(records.data() + at);
  return encoder->finish();
}

Bytes decodeChunk(const std::vector<LazItem>& items, const Bytes& chunk, std::uint32_t points,
                  std::size_t length) {
  auto decoder = makeLayeredChunkDecoder(items, chunk.data(), chunk.data() + chunk.size(), points);
  Bytes records(points * length);
  for (std::uint32_t i = 0; i < points; ++i) decoder->next(records.data() + i * length);
  return records;
}

// The index of the first record where two runs of records differ, or -1.
long firstDifference(const Bytes& a, const Bytes& b, std::size_t length) {
  if (a.size() != b.size()) return -2;
  for (std::size_t at = 0; at < a.size(); at += length)
    if (std::memcmp(a.data() + at, b.data() + at, length) != 0)
      return static_cast<long>(at / length);
  return -1;
}

// The layer sizes a chunk's header lists (`layers` of them).
std::vector<std::uint32_t> layerSizes(const Bytes& chunk, std::size_t length, std::size_t layers) {
  std::vector<std::uint32_t> sizes(layers);
  std::memcpy(sizes.data(), chunk.data() + length + 4, 4 * layers);
  return sizes;
}

struct Layout {
  int format;
  int extra_bytes;
};

std::string layoutName(const ::testing::TestParamInfo<Layout>& info) {
  return "Format" + std::to_string(info.param.format) + "Extra" +
         std::to_string(info.param.extra_bytes);
}

class LazLayeredCodecLayouts : public ::testing::TestWithParam<Layout> {};

TEST_P(LazLayeredCodecLayouts, RoundTripsVariedRecords) {
  const auto [format, extra] = GetParam();
  ScanGenerator scan(format, extra, 11u + static_cast<unsigned>(format * 10 + extra));
  for (std::size_t count : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{5000}}) {
    SCOPED_TRACE(count);
    const Bytes records = scan.records(count);
    const auto items = itemsOf(format, extra);
    const Bytes chunk = encodeChunk(items, records, scan.length());
    EXPECT_EQ(
        firstDifference(decodeChunk(items, chunk, static_cast<std::uint32_t>(count), scan.length()),
                        records, scan.length()),
        -1);
    std::uint32_t stored_count = 0;
    std::memcpy(&stored_count, chunk.data() + scan.length(), 4);
    EXPECT_EQ(stored_count, count);
  }
}

TEST_P(LazLayeredCodecLayouts, LazPerfDecodesOurChunksToTheSameRecords) {
  const auto [format, extra] = GetParam();
  ScanGenerator scan(format, extra, 97u + static_cast<unsigned>(format * 10 + extra));
  testing::TempDir dir;
  for (std::size_t count : {std::size_t{1}, std::size_t{2}, std::size_t{4000}}) {
    SCOPED_TRACE(count);
    const Bytes records = scan.records(count);
    const Bytes chunk = encodeChunk(itemsOf(format, extra), records, scan.length());
    const auto chunk_path = dir / ("chunk" + std::to_string(count) + ".bin");
    const auto out_path = dir / ("records" + std::to_string(count) + ".bin");
    std::ofstream(chunk_path, std::ios::binary)
        .write(reinterpret_cast<const char*>(chunk.data()),
               static_cast<std::streamsize>(chunk.size()));
    const nlohmann::json result = testing::runJsCheck(
        "decode_laz_chunk.mjs", {std::to_string(format), std::to_string(scan.length()),
                                 std::to_string(count), chunk_path.string(), out_path.string()});
    EXPECT_EQ(result["points"], count);
    const std::string decoded = testing::readFile(out_path);
    EXPECT_EQ(firstDifference(Bytes(decoded.begin(), decoded.end()), records, scan.length()), -1);
  }
}

INSTANTIATE_TEST_SUITE_P(All, LazLayeredCodecLayouts,
                         ::testing::Values(Layout{6, 0}, Layout{6, 3}, Layout{7, 0}, Layout{7, 5},
                                           Layout{8, 0}, Layout{8, 4}),
                         layoutName);

TEST(LazLayeredCodec, LeavesOutTheLayersOfFieldsThatNeverChange) {
  // Format 8 with two extra bytes; only X, the GPS time and the second extra byte vary. (A
  // colour that is not grey keeps its layer even when constant: its symbol says so each point.)
  const std::size_t length = static_cast<std::size_t>(recordLength(8, 2));
  Bytes records;
  for (int i = 0; i < 100; ++i) {
    Bytes record(length, 0);
    put(record, 0, static_cast<std::int32_t>(i * 10));
    put(record, 8, std::int32_t{77});
    record[14] = 0x11;  // return 1 of 1
    record[15] = 0x20;  // channel 2
    record[16] = 2;
    put(record, 22, 1000.0 + i);
    for (std::size_t c = 0; c < 3; ++c) put(record, 30 + 2 * c, std::uint16_t{500});  // grey
    record[length - 1] = static_cast<std::uint8_t>(i);
    records.insert(records.end(), record.begin(), record.end());
  }
  const auto items = itemsOf(8, 2);
  const Bytes chunk = encodeChunk(items, records, length);
  const std::vector<std::uint32_t> sizes = layerSizes(chunk, length, 9 + 2 + 2);
  // returns/XY and Z always; then classification ... point source stay out; GPS time in.
  EXPECT_GT(sizes[0], 0u);
  EXPECT_GT(sizes[1], 0u);
  for (int l = 2; l <= 7; ++l) EXPECT_EQ(sizes[l], 0u) << "layer " << l;
  EXPECT_GT(sizes[8], 0u);
  EXPECT_EQ(sizes[9], 0u);   // RGB
  EXPECT_EQ(sizes[10], 0u);  // NIR
  EXPECT_EQ(sizes[11], 0u);  // the constant extra byte
  EXPECT_GT(sizes[12], 0u);  // the counting one
  EXPECT_EQ(firstDifference(decodeChunk(items, chunk, 100, length), records, length), -1);
}

TEST(LazLayeredCodec, ChannelsThatAlternateEveryPointRoundTrip) {
  // Every point in another channel, RGB and extra bytes following: each context is made from
  // another channel's last point.
  const std::size_t length = static_cast<std::size_t>(recordLength(7, 1));
  ScanGenerator scan(7, 1, 5);
  Bytes records = scan.records(600);
  for (std::size_t i = 0; i < 600; ++i) {
    std::uint8_t& flags = records[i * length + 15];
    flags = static_cast<std::uint8_t>((flags & ~0x30) | ((i * 7 / 3) % 4) << 4);
  }
  const auto items = itemsOf(7, 1);
  const Bytes chunk = encodeChunk(items, records, length);
  EXPECT_EQ(firstDifference(decodeChunk(items, chunk, 600, length), records, length), -1);
}

TEST(LazLayeredCodec, IdenticalPointsCompressToAlmostNothing) {
  const std::size_t length = static_cast<std::size_t>(recordLength(6, 0));
  const Bytes one = ScanGenerator(6, 0, 3).records(1);
  Bytes records;
  for (int i = 0; i < 3000; ++i) records.insert(records.end(), one.begin(), one.end());
  const auto items = itemsOf(6, 0);
  const Bytes chunk = encodeChunk(items, records, length);
  EXPECT_LT(chunk.size(), records.size() / 200);
  EXPECT_EQ(firstDifference(decodeChunk(items, chunk, 3000, length), records, length), -1);
}

TEST(LazLayeredCodec, GpsTimesOfEveryKindRoundTrip) {
  // Regular steps, their multiples and negatives, jumps beyond 32 bits, returns to earlier
  // sequences, NaN and infinities: every branch of the GPS time coder.
  const std::size_t length = static_cast<std::size_t>(recordLength(6, 0));
  std::mt19937 random(8);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double special[] = {nan, std::numeric_limits<double>::infinity(), -1.0e300, 5.0e-324};
  std::vector<double> starts = {1.0e5, 3.0e8, -2.0e7, 1.0e-3};
  Bytes records;
  double time = starts[0];
  for (int i = 0; i < 4000; ++i) {
    const int kind = std::uniform_int_distribution<int>(0, 99)(random);
    if (kind < 50)
      time += 1e-5;
    else if (kind < 60)
      time += 1e-5 * std::uniform_int_distribution<int>(2, 700)(random);
    else if (kind < 66)
      time -= 1e-5 * std::uniform_int_distribution<int>(1, 30)(random);
    else if (kind < 74)
      time = starts[static_cast<std::size_t>(kind % 4)] += 0.5;
    else if (kind < 76)
      time = special[kind % 4];
    else if (kind < 80)
      time += 1e3;
    Bytes record(length, 0);
    record[14] = 0x11;
    put(record, 22, time);
    records.insert(records.end(), record.begin(), record.end());
  }
  const auto items = itemsOf(6, 0);
  const Bytes chunk = encodeChunk(items, records, length);
  EXPECT_EQ(firstDifference(decodeChunk(items, chunk, 4000, length), records, length), -1);
}

TEST(LazLayeredCodec, NegativeZeroGpsTimeAfterZeroDecodesAsZeroAsInLaszip) {
  // LASzip compares GPS times as doubles: -0.0 after +0.0 is no change, so it reads back +0.0.
  const std::size_t length = static_cast<std::size_t>(recordLength(6, 0));
  Bytes records(2 * length, 0);
  records[14] = records[length + 14] = 0x11;
  put(records, length + 22, -0.0);
  const auto items = itemsOf(6, 0);
  const Bytes decoded = decodeChunk(items, encodeChunk(items, records, length), 2, length);
  double second = 1;
  std::memcpy(&second, decoded.data() + length + 22, 8);
  EXPECT_FALSE(std::signbit(second));
}

// --- a chunk of laz-perf's own encoder ---

// Format 8 records with two extra bytes for the laz-perf fixture below, from a generator of our
// own: std's distributions differ between standard libraries, the fixture's records must not.
Bytes fixtureRecords() {
  std::uint64_t state = 0x9E3779B97F4A7C15u;
  const auto next = [&state](std::uint32_t bound) {
    state = state * 6364136223846793005u + 1442695040888963407u;
    return static_cast<std::uint32_t>(state >> 33) % bound;
  };
  const std::size_t length = static_cast<std::size_t>(recordLength(8, 2));
  Bytes all;
  std::int32_t x = 100000, y = 200000, z = 3000;
  double time = 5.0e5;
  std::uint16_t red = 1000, nir = 400;
  std::uint8_t class_flags = 0, user_data = 0;
  std::int16_t scan_angle = -100;
  for (std::uint32_t i = 0; i < 90; ++i) {
    Bytes r(length, 0);
    const std::uint32_t returns = 1 + next(3);
    x += static_cast<std::int32_t>(next(400)) - 150;
    y += static_cast<std::int32_t>(next(40)) - 20;
    z += static_cast<std::int32_t>(next(300)) - 150;
    time += next(12) == 0 ? 1.0e4 * (1 + next(9)) : 1.0e-5 * (1 + next(2));
    if (next(8) == 0) class_flags = static_cast<std::uint8_t>(next(16));
    if (next(10) == 0) user_data = static_cast<std::uint8_t>(next(256));
    if (next(3) == 0) scan_angle = static_cast<std::int16_t>(scan_angle + next(7) - 3);
    if (next(4) == 0) red = static_cast<std::uint16_t>(red + next(600) - 300);
    if (next(3) == 0) nir = static_cast<std::uint16_t>(nir + next(100));
    put(r, 0, x);
    put(r, 4, y);
    put(r, 8, z);
    put(r, 12, static_cast<std::uint16_t>(next(3000)));
    r[14] = static_cast<std::uint8_t>(returns << 4 | (1 + i % returns));
    r[15] = static_cast<std::uint8_t>(class_flags | ((i / 6 + next(2)) % 4) << 4 | next(2) << 6);
    r[16] = static_cast<std::uint8_t>(next(5) == 0 ? next(32) : 2);
    r[17] = user_data;
    put(r, 18, scan_angle);
    put(r, 20, static_cast<std::uint16_t>(i < 45 ? 11 : 12));
    put(r, 22, time);
    put(r, 30, red);
    put(r, 32, static_cast<std::uint16_t>(next(2) == 0 ? red : red + 256));
    put(r, 34, static_cast<std::uint16_t>(red / 2));
    put(r, 36, nir);
    r[38] = 9;
    r[39] = static_cast<std::uint8_t>(next(256));
    all.insert(all.end(), r.begin(), r.end());
  }
  return all;
}

// laz-perf's point_compressor_8 (built from its C++ sources, outside this project) on
// fixtureRecords(), in hex.
constexpr const char* kLazPerfChunkHex =
    "20870100490d03006b0b0000250a215002489cff0b002d3e050080841e41e803e803f401ba0109b75a0000006b01"
    "00008b0000005d00000046000000a0000000200000005d000000060000005d0100001b0100006300000000000000"
    "5d000000228a75733d85e6ec80b3f25c2f696d720b1021c38e20a76bfa540cefbcc25b639d952adb8c14b1c050a8"
    "32938f4a4bfeb6e2bb24b0aac126ef8a198a83b46a9123382f71b0840a9ac0280100ee54646e641091f9a76e2a3f"
    "f5180075979fbeffd499ef628398edf60133b6998ea2069c4b4578372f48799fcf55e30151a0876ae2f4b8ec2171"
    "2164023c8cfacfdbd5aa682118b99a57a7b3329851ab36e3c973c862333d0621224354a23c30a82f9528a1d88708"
    "2a4c748fbad387b0bec7f56d8ec00aea7eaea839db40eb1c1e644266618ce7d5909f306491bf537b8bffd0080ead"
    "b3d40ab5d128eda3aa95a16e98ac9150526b53758b806289a7946cfa43a56e8f5154bf197f4ff7e288e91216c123"
    "762fe2450ca08d7f1f85f736f87d856e522381ded8711b8aa7608be944d9a788d7a73e66c1f1ceb81724c9c76ab2"
    "928f38b7c9cedbbb398343369171499922300cf0bd5b0be6f35466dc11c2411af895179f44319bc541a600000034"
    "81255c7b9ef9c0385022f48fcad2864a042cb3ff48cd4daab7c9e0049cad8e92279da292e79c00d4f985f8b9e103"
    "0010aca33460b89103c9ac0dcb79a38a8c8f5b2fba76fb7d353c1c63f83df8f65772a51e326118918c1a299b8fa3"
    "8387ce276a4cbedd22937dcf96409cd3548b3eeb1b336722afade158a0afe650f8f3fd579c0f2c54b77252000000"
    "02020915fcf6810101010101010e00fa800101810101011b00f40101010101030100010101011900f50101010f06"
    "f9fe0101010101011300f801010101010101010301000101010c00fb950af6fc0101010101010101010100ff0000"
    "0040ffd71a9218638e38d44f2cf1d113d55e86fa4525114534d45114934544da502451512b64ac40c21010830830"
    "441010628a488617e0006189e59e7a289a59a8966a26000000877f5efe7f1ca68d4c335a7a419600f82ecd78f6d7"
    "6f4632a1dbd789139a8563732814fad37ffd3c3819df4d464b67da751e539f33e33b1bd9a19ae5005563ebe16d9d"
    "5d0cdc5d7b286bb5514129b2b260a3c4824d1446af9acecd56c5008c36449ac314b13fd846df5bc4537bee752e90"
    "c4f7475f8b8e378f520d9107e3983936f0d5bc9d9d571adc79c4ab68d0c284dbfac53e8033101ac6c87477ee0000"
    "001e3e7ceadeee1b2708fab77cde39252d30b6689f624aff6cd007a99ca500000048482424242424a10fd19a1a1a"
    "64643f3f3f3fb3b345455f5f5f121238b8b8b8b8b85ebbe8ba3a3a3a3a696951d1d1d15555939393939393939393"
    "9393939393b8b8a626262636362e2e2e2e2e2e2e2e2e2e2e2e2e2e2e2e2dd200000007c1510000001e7d991da637"
    "ba95fefdf7e94b7ce3c836cd3ed5010dbaca3c585d7a86c5669d085b5f29f8b46f22b4e6c40447a9a350fd226fd5"
    "7b272b4436a5416ee694c6dbb9586715242d525ed7b57819e22856dfb3ceaa1f60a578537b414fb1324fb6853c97"
    "90554403b9b6550b4f2e8c4f0656c7575bf8b1d58c50dee98bad61afc80fe09e733405b5cc4713d66c367603513e"
    "8387898439708d2129a6103a3cb3da4d617712f0a07aa0cf86e8338e073a0dab07df2b00b8f516246affd6f191c9"
    "9025d79a599cac85c7a92f522bfc48524ee9b14631b73b77f93bb165f4a228af789432c8cdb6dcb3e65402eedb38"
    "56c9c39e543b65daa79097a226ed426821ddd930305ced68aa3d50a6038613d3f8ee2ee21fe4382ba824471bfacb"
    "619a4425fc947d4fd373b478856cd5908c8cef9a07de65df92fb8d1e343ee5acd3c7727cf791f3cc9462aa194e93"
    "75aa2d01da991fa34bca23d5877d0af5e5fd000000ffb9830122000102ef5800580c8ffee8dfe00bbff743803f00"
    "647fc081743803f006e8d0039ffc0bfd3fe00fa015c0ffc01fbf8700803c80007f2502000f01ff9003fc9408003c"
    "03fe048ffffa7fe002c0001fedbf802940402048ff817c4ffc03dbfee9a800200c8ff8103ff5ff00027f80c08176"
    "dc029406adb8052dfdf010090008156b800a6bef8080485d2700edffaa4e01db749c03b4060480191ff2006400ff"
    "f2010087000091fffebc0802a407fe0480191ff2007ff9008043800040810204091ff55e40063bc1ff801fffc8ff"
    "8177b80027febecff8049c8ffbf5a02013a0323fe040900303fc17f804e800048ff8102048018175a00043ffbf30"
    "0804680c80191ff2007fb600806500004801ffe1fe0111fe00800000d5bfe04d38b012533688c5c05a6c728c5ec8"
    "4a0666bfb22c3be01511a695b1fbec66c6d1c653fbfb347290792a0336dc7ea0fd5db819d73d35af092948378165"
    "8a16c86489030d065af4b807419c75ce3ecaf25bfd6a6bbb85f928a063e4ad18da0000b2aeedbedca797319e3256"
    "f089d4d99da16e07d489509170404701a6d6e77471738902b3bb22df254c752cec733155a5065c4dfbd1b3cf5559"
    "eb9dc0e1a1555b68ecafe49745d187ce0329c1478d5174fbebc71e887001fc7a61000000";

Bytes fromHex(const std::string& hex) {
  Bytes bytes;
  for (std::size_t at = 0; at + 1 < hex.size(); at += 2)
    bytes.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(at, 2), nullptr, 16)));
  return bytes;
}

TEST(LazLayeredCodec, MatchesAChunkOfLazPerfsOwnEncoderByteForByte) {
  const Bytes records = fixtureRecords();
  const std::size_t length = static_cast<std::size_t>(recordLength(8, 2));
  const Bytes lazperf_chunk = fromHex(kLazPerfChunkHex);
  const auto items = itemsOf(8, 2);
  EXPECT_EQ(encodeChunk(items, records, length), lazperf_chunk);
  EXPECT_EQ(firstDifference(decodeChunk(items, lazperf_chunk, 90, length), records, length), -1);
}

// --- corrupt chunks ---

class LazLayeredCodecCorrupt : public ::testing::Test {
 protected:
  static constexpr std::uint32_t kPoints = 500;
  LazLayeredCodecCorrupt()
      : items_(itemsOf(8, 3)), length_(static_cast<std::size_t>(recordLength(8, 3))) {
    records_ = ScanGenerator(8, 3, 21).records(kPoints);
    chunk_ = encodeChunk(items_, records_, length_);
  }

  // Decodes all points of `chunk`; returns whether it threw aerial_lift::Error (anything else
  // thrown fails the test).
  bool throwsError(const Bytes& chunk, std::uint32_t points = kPoints) {
    try {
      decodeChunk(items_, chunk, points, length_);
      return false;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("LAZ"), std::string::npos) << e.what();
      return true;
    }
  }

  std::vector<LazItem> items_;
  std::size_t length_;
  Bytes records_, chunk_;
};

TEST_F(LazLayeredCodecCorrupt, TruncatedChunksThrow) {
  for (std::size_t keep : {std::size_t{0}, std::size_t{10}, length_, length_ + 4, length_ + 30,
                           length_ + 4 + 4 * 15, chunk_.size() / 2, chunk_.size() - 1}) {
    SCOPED_TRACE(keep);
    EXPECT_TRUE(throwsError(Bytes(chunk_.begin(), chunk_.begin() + static_cast<long>(keep))));
  }
}

TEST_F(LazLayeredCodecCorrupt, ACountThatDisagreesWithTheChunkTableThrows) {
  EXPECT_TRUE(throwsError(chunk_, kPoints - 1));
  EXPECT_TRUE(throwsError(chunk_, kPoints + 1));
  Bytes zero = chunk_;
  std::memset(zero.data() + length_, 0, 4);
  EXPECT_TRUE(throwsError(zero, 0));
}

TEST_F(LazLayeredCodecCorrupt, WrongLayerSizesThrow) {
  const std::size_t layers = 9 + 1 + 1 + 3;
  for (std::size_t l = 0; l < layers; ++l) {
    SCOPED_TRACE(l);
    std::uint32_t size = 0;
    std::uint8_t* at = nullptr;
    Bytes longer = chunk_;
    at = longer.data() + length_ + 4 + 4 * l;
    std::memcpy(&size, at, 4);
    size += 1000;  // past the end
    std::memcpy(at, &size, 4);
    EXPECT_TRUE(throwsError(longer));
  }
  // The returns/XY layer shortened (its end then falls inside the data): decoding runs out.
  Bytes shorter = chunk_;
  std::uint32_t size = 0;
  std::memcpy(&size, shorter.data() + length_ + 4, 4);
  size /= 2;
  std::memcpy(shorter.data() + length_ + 4, &size, 4);
  EXPECT_TRUE(throwsError(shorter));
  // Or emptied.
  std::memset(shorter.data() + length_ + 4, 0, 4);
  EXPECT_TRUE(throwsError(shorter));
}

TEST_F(LazLayeredCodecCorrupt, GarbageNeverCrashes) {
  std::mt19937 random(4);
  std::uniform_int_distribution<int> byte(0, 255);
  // Garbage through and through: the header cannot be right.
  Bytes garbage(chunk_.size());
  for (auto& b : garbage) b = static_cast<std::uint8_t>(byte(random));
  EXPECT_TRUE(throwsError(garbage));
  // Garbage in the layers behind a valid header: an Error or wrong records, never a crash.
  const std::size_t data = length_ + 4 + 4 * 14;
  for (int trial = 0; trial < 40; ++trial) {
    Bytes chunk = chunk_;
    for (std::size_t at = data; at < chunk.size(); ++at)
      if (trial % 2 == 0 || std::bernoulli_distribution(0.05)(random))
        chunk[at] = static_cast<std::uint8_t>(byte(random));
    throwsError(chunk);
  }
}

TEST_F(LazLayeredCodecCorrupt, AskingForMoreRecordsThanTheChunkHoldsThrows) {
  auto decoder =
      makeLayeredChunkDecoder(items_, chunk_.data(), chunk_.data() + chunk_.size(), kPoints);
  Bytes record(length_);
  for (std::uint32_t i = 0; i < kPoints; ++i) decoder->next(record.data());
  EXPECT_THROW(decoder->next(record.data()), Error);
}

TEST(LazLayeredCodec, RejectsItemsOtherThanTheLayeredOnes) {
  const auto rejects = [](std::vector<LazItem> items) {
    EXPECT_THROW(makeLayeredChunkEncoder(items), Error);
    const Bytes chunk(100, 0);
    EXPECT_THROW(makeLayeredChunkDecoder(items, chunk.data(), chunk.data() + chunk.size(), 1),
                 Error);
  };
  rejects({});
  rejects({{LazItemType::Point10, 20, 2}});
  rejects({{LazItemType::Point14, 30, 2}});
  rejects({{LazItemType::Point14, 30, 4}});
  rejects({{LazItemType::Rgb14, 6, 3}, {LazItemType::Point14, 30, 3}});
  rejects({{LazItemType::Point14, 30, 3}, {LazItemType::WavePacket14, 29, 3}});
  rejects({{LazItemType::Point14, 30, 3}, {LazItemType::Byte14, 0, 3}});
}

}  // namespace
}  // namespace aerial_lift
