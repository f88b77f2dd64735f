// The LAZ primitives: range coder and models, integer compressor, chunk table, LASzip VLR.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/laz/arithmetic_coder.h"
#include "aerial_lift/pointcloud/laz/chunk_table.h"
#include "aerial_lift/pointcloud/laz/integer_codec.h"
#include "aerial_lift/pointcloud/laz/laz_items.h"

namespace aerial_lift {
namespace {

// A mixed sequence of every kind of coding step, with skewed statistics so that the models adapt.
struct Step {
  int kind;  // 0 bit, 1 symbol, 2 raw bits, 3 short, 4 int, 5 int64
  std::uint64_t value;
  std::uint32_t extra;  // the model's size or the raw bit count
};

std::vector<Step> randomSteps(unsigned seed, int count) {
  std::mt19937_64 random(seed);
  std::vector<Step> steps;
  const std::uint32_t sizes[] = {2, 3, 17, 64, 256, 2048};
  for (int i = 0; i < count; ++i) {
    const int kind = static_cast<int>(random() % 6);
    Step step{kind, 0, 0};
    switch (kind) {
      case 0: step.value = random() % 10 == 0; break;  // mostly 0
      case 1:
        step.extra = sizes[random() % 6];
        step.value = (random() % 4 == 0) ? random() % step.extra : 1 % step.extra;
        break;
      case 2:
        step.extra = 1 + static_cast<std::uint32_t>(random() % 32);
        step.value = random() & ((step.extra == 32) ? 0xFFFFFFFFull : ((1ull << step.extra) - 1));
        break;
      case 3: step.value = random() & 0xFFFF; break;
      case 4: step.value = random() & 0xFFFFFFFFull; break;
      default: step.value = random(); break;
    }
    steps.push_back(step);
  }
  return steps;
}

TEST(LazArithmeticCoder, EveryKindOfStepComesBackInOrder) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<Step> steps = randomSteps(seed, 20000);
    LazEncoder encoder;
    LazBitModel bit_model;
    std::vector<LazSymbolModel> symbol_models;
    for (std::uint32_t size : {2u, 3u, 17u, 64u, 256u, 2048u}) symbol_models.emplace_back(size);
    const auto modelOf = [&](std::vector<LazSymbolModel>& models, std::uint32_t size) -> LazSymbolModel& {
      for (auto& model : models)
        if (model.symbols() == size) return model;
      throw std::logic_error("no model");
    };
    for (const Step& s : steps) {
      switch (s.kind) {
        case 0: encoder.encodeBit(bit_model, static_cast<std::uint32_t>(s.value)); break;
        case 1: encoder.encodeSymbol(modelOf(symbol_models, s.extra), static_cast<std::uint32_t>(s.value)); break;
        case 2: encoder.writeBits(s.extra, static_cast<std::uint32_t>(s.value)); break;
        case 3: encoder.writeShort(static_cast<std::uint16_t>(s.value)); break;
        case 4: encoder.writeInt(static_cast<std::uint32_t>(s.value)); break;
        default: encoder.writeInt64(s.value); break;
      }
    }
    encoder.done();
    const std::vector<std::uint8_t>& bytes = encoder.bytes();

    LazDecoder decoder(bytes.data(), bytes.data() + bytes.size());
    LazBitModel bit_model_2;
    std::vector<LazSymbolModel> symbol_models_2;
    for (std::uint32_t size : {2u, 3u, 17u, 64u, 256u, 2048u}) symbol_models_2.emplace_back(size);
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const Step& s = steps[i];
      std::uint64_t got = 0;
      switch (s.kind) {
        case 0: got = decoder.decodeBit(bit_model_2); break;
        case 1: got = decoder.decodeSymbol(modelOf(symbol_models_2, s.extra)); break;
        case 2: got = decoder.readBits(s.extra); break;
        case 3: got = decoder.readShort(); break;
        case 4: got = decoder.readInt(); break;
        default: got = decoder.readInt64(); break;
      }
      ASSERT_EQ(got, s.value) << "seed " << seed << ", step " << i << " of kind " << s.kind;
    }
    EXPECT_EQ(decoder.overrun(), 0u) << "the padding covers the decoder's look-ahead";
  }
}

TEST(LazArithmeticCoder, SkewedSymbolsCompress) {
  // 100 000 symbols of a 256-symbol model, 90 % one value: far fewer than 100 000 bytes.
  std::mt19937 random(7);
  LazEncoder encoder;
  LazSymbolModel model(256);
  for (int i = 0; i < 100000; ++i) encoder.encodeSymbol(model, random() % 10 ? 42 : random() % 256);
  encoder.done();
  EXPECT_LT(encoder.bytes().size(), 25000u);
}

TEST(LazArithmeticCoder, AnEmptyStreamIsStillAValidStream) {
  LazEncoder encoder;
  EXPECT_FALSE(encoder.used());
  encoder.done();
  EXPECT_EQ(encoder.bytes().size(), 4u);  // the final byte and three of padding
}

TEST(LazArithmeticCoder, ReadingPastTheEndCountsTheOverrun) {
  const std::vector<std::uint8_t> bytes{0x12, 0x34};
  LazDecoder decoder(bytes.data(), bytes.data() + bytes.size());
  EXPECT_EQ(decoder.overrun(), 2u);
  decoder.readInt();
  EXPECT_GT(decoder.overrun(), 2u);
}

TEST(LazArithmeticCoder, SymbolModelSizesAreChecked) {
  EXPECT_THROW(LazSymbolModel(1), Error);
  EXPECT_THROW(LazSymbolModel(2049), Error);
}

TEST(LazIntegerCodec, ValuesOfEveryMagnitudeComeBackWithTheSameK) {
  const std::int32_t extremes[] = {0, 1, -1, 2, -2, 255, 256, -256, 65535, -65536, 1 << 20,
                                   std::numeric_limits<std::int32_t>::max(),
                                   std::numeric_limits<std::int32_t>::min()};
  std::mt19937 random(3);
  struct Case {
    std::int32_t prediction, value;
    std::uint32_t context;
  };
  for (std::uint32_t bits : {8u, 16u, 32u}) {
    std::vector<Case> cases;
    const std::int64_t range = bits == 32 ? (std::int64_t{1} << 32) : (std::int64_t{1} << bits);
    for (int i = 0; i < 5000; ++i) {
      std::int32_t prediction, value;
      if (bits == 32) {
        prediction = extremes[random() % 13];
        value = i % 3 ? static_cast<std::int32_t>(random()) : extremes[random() % 13];
      } else {
        prediction = static_cast<std::int32_t>(random() % range);
        value = static_cast<std::int32_t>(i % 2 ? (prediction + random() % 9) % range : random() % range);
      }
      cases.push_back({prediction, value, static_cast<std::uint32_t>(random() % 4)});
    }
    LazIntegerCodec encoding(bits, 4), decoding(bits, 4);
    LazEncoder encoder;
    std::vector<std::uint32_t> ks;
    for (const Case& c : cases) {
      encoding.encode(encoder, c.prediction, c.value, c.context);
      ks.push_back(encoding.k());
    }
    encoder.done();
    LazDecoder decoder(encoder.bytes().data(), encoder.bytes().data() + encoder.bytes().size());
    for (std::size_t i = 0; i < cases.size(); ++i) {
      ASSERT_EQ(decoding.decode(decoder, cases[i].prediction, cases[i].context), cases[i].value)
          << bits << " bits, case " << i;
      ASSERT_EQ(decoding.k(), ks[i]);
    }
  }
}

TEST(LazChunkTable, FixedAndVariableChunksComeBack) {
  std::vector<LazChunk> chunks;
  std::uint64_t offset = 1000, first = 0;
  for (std::uint32_t i = 0; i < 7; ++i) {
    const std::uint32_t points = i < 6 ? 50000 : 1234;
    chunks.push_back({offset, 200000u + i * 977u, points, first});
    offset += chunks.back().bytes;
    first += points;
  }
  for (bool variable : {false, true}) {
    const std::vector<std::uint8_t> table = encodeLazChunkTable(chunks, variable);
    ASSERT_GE(table.size(), 8u);
    EXPECT_EQ(table[4], 7);
    const std::vector<LazChunk> back = decodeLazChunkTable(
        table.data() + 8, table.data() + table.size(), 7, variable, 50000, first, 1000, offset);
    ASSERT_EQ(back.size(), chunks.size());
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      EXPECT_EQ(back[i].offset, chunks[i].offset);
      EXPECT_EQ(back[i].bytes, chunks[i].bytes);
      EXPECT_EQ(back[i].points, chunks[i].points);
      EXPECT_EQ(back[i].first_point, chunks[i].first_point);
    }
    // A table that does not fit the file or the header's count is refused.
    EXPECT_THROW(decodeLazChunkTable(table.data() + 8, table.data() + table.size(), 7, variable,
                                     50000, first + 50000, 1000, offset),
                 Error);
    EXPECT_THROW(decodeLazChunkTable(table.data() + 8, table.data() + table.size(), 7, variable,
                                     50000, first, 1000, offset - 1),
                 Error);
    EXPECT_THROW(decodeLazChunkTable(table.data() + 8, table.data() + 9, 7, variable, 50000, first,
                                     1000, offset),
                 Error);
  }
}

TEST(LazItems, TheVlrOfEachFormatComesBackAndIsChecked) {
  for (int format : {0, 1, 2, 3, 6, 7, 8}) {
    for (int extra : {0, 5}) {
      const LazParameters p = LazParameters::forPointFormat(format, extra);
      int length = 0;
      for (const LazItem& item : p.items) length += item.size;
      const LazParameters back = parseLazVlr(encodeLazVlr(p), format, length);
      EXPECT_EQ(back.compressor, p.compressor);
      EXPECT_EQ(back.chunk_size, 50000u);
      ASSERT_EQ(back.items.size(), p.items.size());
      for (std::size_t i = 0; i < p.items.size(); ++i) {
        EXPECT_EQ(back.items[i].type, p.items[i].type);
        EXPECT_EQ(back.items[i].size, p.items[i].size);
        EXPECT_EQ(back.items[i].version, p.items[i].version);
      }
    }
  }
  const std::vector<std::uint8_t> format_7 = encodeLazVlr(LazParameters::forPointFormat(7, 5));
  const auto messageOf = [](const std::vector<std::uint8_t>& payload, int format, int length) {
    try {
      parseLazVlr(payload, format, length);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(messageOf(format_7, 7, 40).find("the items cover 41 bytes per point"), std::string::npos);
  EXPECT_NE(messageOf(format_7, 1, 41).find("does not fit point format 1"), std::string::npos);
  EXPECT_NE(messageOf({1, 2, 3}, 7, 41).find("payload of 3 bytes"), std::string::npos);
  std::vector<std::uint8_t> waveform = format_7;
  waveform[34] = 13;  // WAVEPACKET14
  EXPECT_NE(messageOf(waveform, 7, 41).find("not supported"), std::string::npos);
  EXPECT_THROW(LazParameters::forPointFormat(4, 0), Error);
}

}  // namespace
}  // namespace aerial_lift
