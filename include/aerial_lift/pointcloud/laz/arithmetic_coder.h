#pragma once
// The entropy coder of LAZ: a 32-bit range coder (A. Said, "Fast arithmetic coding", HP Labs
// HPL-2004-76) with the adaptive models LASzip defines (a bit model, a model of up to 2 048 symbols,
// each updated periodically). Written by hand from the LAZ format description: Debian 12 packages
// no LAZ library (LASzip, laz-perf), and the bit stream must match theirs exactly.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aerial_lift {

// An adaptive two-symbol model: the probability of 0, re-estimated every few bits.
struct LazBitModel {
  std::uint32_t update_cycle = 4;
  std::uint32_t bits_until_update = 4;
  std::uint32_t bit_0_prob = 1u << 12;  // of 1 << 13
  std::uint32_t bit_0_count = 1;
  std::uint32_t bit_count = 2;

  void update();
};

// An adaptive model of `symbols` symbols (2..2048): counts turned into a cumulative distribution
// every update cycle (growing by 5/4 up to (symbols + 6) * 8 symbols).
class LazSymbolModel {
 public:
  explicit LazSymbolModel(std::uint32_t symbols);

  std::uint32_t symbols() const { return static_cast<std::uint32_t>(counts_.size()); }

 private:
  friend class LazEncoder;
  friend class LazDecoder;
  void update();
  // Called after each coded symbol.
  void count(std::uint32_t symbol) {
    ++counts_[symbol];
    if (--symbols_until_update_ == 0) update();
  }

  std::vector<std::uint32_t> distribution_;  // cumulative, scaled to 1 << 15
  std::vector<std::uint32_t> counts_;
  std::uint32_t total_count_ = 0;
  std::uint32_t update_cycle_ = 0;
  std::uint32_t symbols_until_update_ = 0;
};

// Encodes into a byte vector it owns; done() flushes the final bytes (and the padding the decoder
// reads ahead).
class LazEncoder {
 public:
  void encodeBit(LazBitModel& model, std::uint32_t bit);
  void encodeSymbol(LazSymbolModel& model, std::uint32_t symbol);
  // Raw bits, without a model (1..32).
  void writeBits(std::uint32_t bits, std::uint32_t value);
  void writeShort(std::uint16_t value);
  void writeInt(std::uint32_t value);
  void writeInt64(std::uint64_t value);
  void done();

  // Whether anything was coded since construction.
  bool used() const { return used_; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void add(std::uint32_t increment);
  void propagateCarry();
  void renormalise();

  std::vector<std::uint8_t> bytes_;
  std::uint32_t base_ = 0;
  std::uint32_t length_ = 0xFFFFFFFFu;
  bool used_ = false;
};

// Decodes from a byte range the caller keeps alive. Past its end the stream reads as zeros and
// overrun() counts those bytes: a valid stream overruns by at most a few bytes (the encoder's
// padding covers the look-ahead), so a larger figure means a truncated or corrupt stream.
class LazDecoder {
 public:
  LazDecoder() = default;
  // Reads the four initial bytes.
  LazDecoder(const std::uint8_t* begin, const std::uint8_t* end);

  std::uint32_t decodeBit(LazBitModel& model);
  std::uint32_t decodeSymbol(LazSymbolModel& model);
  std::uint32_t readBits(std::uint32_t bits);
  std::uint16_t readShort();
  std::uint32_t readInt();
  std::uint64_t readInt64();

  std::size_t overrun() const { return overrun_; }

 private:
  std::uint8_t nextByte() {
    if (next_ < end_) return *next_++;
    ++overrun_;
    return 0;
  }
  void renormalise();

  const std::uint8_t* next_ = nullptr;
  const std::uint8_t* end_ = nullptr;
  std::uint32_t value_ = 0;
  std::uint32_t length_ = 0xFFFFFFFFu;
  std::size_t overrun_ = 0;
};

}  // namespace aerial_lift
