// The LAZ range coder and its adaptive models, written from the LAZ format description (see the
// header): the constants and update rules below are the format's, so that streams interoperate.
#include "aerial_lift/pointcloud/laz/arithmetic_coder.h"

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

constexpr std::uint32_t kMinLength = 0x01000000u;  // renormalise below this interval length
constexpr std::uint32_t kBitLengthShift = 13;       // bit models: probabilities of 1 << 13
constexpr std::uint32_t kBitMaxCount = 1u << kBitLengthShift;
constexpr std::uint32_t kSymbolLengthShift = 15;  // symbol models: distributions of 1 << 15
constexpr std::uint32_t kSymbolMaxCount = 1u << kSymbolLengthShift;
constexpr std::uint32_t kMaxSymbols = 1u << 11;

}  // namespace

void LazBitModel::update() {
  if ((bit_count += update_cycle) > kBitMaxCount) {
    bit_count = (bit_count + 1) >> 1;
    bit_0_count = (bit_0_count + 1) >> 1;
    if (bit_0_count == bit_count) ++bit_count;
  }
  const std::uint32_t scale = 0x80000000u / bit_count;
  bit_0_prob = (bit_0_count * scale) >> (31 - kBitLengthShift);
  update_cycle = (5 * update_cycle) >> 2;
  if (update_cycle > 64) update_cycle = 64;
  bits_until_update = update_cycle;
}

LazSymbolModel::LazSymbolModel(std::uint32_t symbols) {
  if (symbols < 2 || symbols > kMaxSymbols)
    throw Error("LAZ symbol model of " + std::to_string(symbols) + " symbols (2-2048)");
  distribution_.assign(symbols, 0);
  counts_.assign(symbols, 1);
  update_cycle_ = symbols;
  update();
  symbols_until_update_ = update_cycle_ = (symbols + 6) >> 1;
}

void LazSymbolModel::update() {
  if ((total_count_ += update_cycle_) > kSymbolMaxCount) {
    total_count_ = 0;
    for (std::uint32_t& count : counts_) total_count_ += (count = (count + 1) >> 1);
  }
  const std::uint32_t scale = 0x80000000u / total_count_;
  std::uint32_t sum = 0;
  for (std::size_t k = 0; k < counts_.size(); ++k) {
    distribution_[k] = (scale * sum) >> (31 - kSymbolLengthShift);
    sum += counts_[k];
  }
  update_cycle_ = (5 * update_cycle_) >> 2;
  const std::uint32_t max_cycle = (symbols() + 6) << 3;
  if (update_cycle_ > max_cycle) update_cycle_ = max_cycle;
  symbols_until_update_ = update_cycle_;
}

// --- encoder ---

void LazEncoder::add(std::uint32_t increment) {
  const std::uint32_t before = base_;
  base_ += increment;
  if (base_ < before) propagateCarry();
}

void LazEncoder::propagateCarry() {
  // The interval never leaves [0, 1): a carry always stops inside the bytes written so far.
  std::size_t at = bytes_.size();
  while (at > 0 && bytes_[at - 1] == 0xFF) bytes_[--at] = 0;
  if (at > 0) ++bytes_[at - 1];
}

void LazEncoder::renormalise() {
  do {
    bytes_.push_back(static_cast<std::uint8_t>(base_ >> 24));
    base_ <<= 8;
  } while ((length_ <<= 8) < kMinLength);
}

void LazEncoder::encodeBit(LazBitModel& model, std::uint32_t bit) {
  used_ = true;
  const std::uint32_t x = model.bit_0_prob * (length_ >> kBitLengthShift);
  if (bit == 0) {
    length_ = x;
    ++model.bit_0_count;
  } else {
    add(x);
    length_ -= x;
  }
  if (length_ < kMinLength) renormalise();
  if (--model.bits_until_update == 0) model.update();
}

void LazEncoder::encodeSymbol(LazSymbolModel& model, std::uint32_t symbol) {
  used_ = true;
  const std::uint32_t last = model.symbols() - 1;
  std::uint32_t x;
  if (symbol == last) {
    x = model.distribution_[symbol] * (length_ >> kSymbolLengthShift);
    add(x);
    length_ -= x;
  } else {
    length_ >>= kSymbolLengthShift;
    x = model.distribution_[symbol] * length_;
    add(x);
    length_ = model.distribution_[symbol + 1] * length_ - x;
  }
  if (length_ < kMinLength) renormalise();
  model.count(symbol);
}

void LazEncoder::writeBits(std::uint32_t bits, std::uint32_t value) {
  used_ = true;
  if (bits > 19) {
    writeShort(static_cast<std::uint16_t>(value & 0xFFFF));
    value >>= 16;
    bits -= 16;
  }
  length_ >>= bits;
  add(value * length_);
  if (length_ < kMinLength) renormalise();
}

void LazEncoder::writeShort(std::uint16_t value) {
  used_ = true;
  length_ >>= 16;
  add(static_cast<std::uint32_t>(value) * length_);
  if (length_ < kMinLength) renormalise();
}

void LazEncoder::writeInt(std::uint32_t value) {
  writeShort(static_cast<std::uint16_t>(value & 0xFFFF));
  writeShort(static_cast<std::uint16_t>(value >> 16));
}

void LazEncoder::writeInt64(std::uint64_t value) {
  writeInt(static_cast<std::uint32_t>(value & 0xFFFFFFFFu));
  writeInt(static_cast<std::uint32_t>(value >> 32));
}

void LazEncoder::done() {
  // One or two more bytes pin the final value inside the interval; then zeros, so that the
  // decoder's four-byte look-ahead stays inside the stream.
  const bool another_byte = length_ > 2 * kMinLength;
  if (another_byte) {
    add(kMinLength);
    length_ = kMinLength >> 1;
  } else {
    add(kMinLength >> 1);
    length_ = kMinLength >> 9;
  }
  renormalise();
  bytes_.push_back(0);
  bytes_.push_back(0);
  if (another_byte) bytes_.push_back(0);
}

// --- decoder ---

LazDecoder::LazDecoder(const std::uint8_t* begin, const std::uint8_t* end) : next_(begin), end_(end) {
  for (int i = 0; i < 4; ++i) value_ = (value_ << 8) | nextByte();
}

void LazDecoder::renormalise() {
  do {
    value_ = (value_ << 8) | nextByte();
  } while ((length_ <<= 8) < kMinLength);
}

std::uint32_t LazDecoder::decodeBit(LazBitModel& model) {
  const std::uint32_t x = model.bit_0_prob * (length_ >> kBitLengthShift);
  const std::uint32_t bit = value_ >= x;
  if (bit == 0) {
    length_ = x;
    ++model.bit_0_count;
  } else {
    value_ -= x;
    length_ -= x;
  }
  if (length_ < kMinLength) renormalise();
  if (--model.bits_until_update == 0) model.update();
  return bit;
}

std::uint32_t LazDecoder::decodeSymbol(LazSymbolModel& model) {
  // Bisection for the last symbol whose scaled cumulative count does not exceed the value.
  const std::uint32_t* distribution = model.distribution_.data();
  std::uint32_t upper = length_;
  length_ >>= kSymbolLengthShift;
  std::uint32_t symbol = 0, lower = 0, n = model.symbols();
  std::uint32_t k = n >> 1;
  do {
    const std::uint32_t z = length_ * distribution[k];
    if (z > value_) {
      n = k;
      upper = z;
    } else {
      symbol = k;
      lower = z;
    }
  } while ((k = (symbol + n) >> 1) != symbol);
  value_ -= lower;
  length_ = upper - lower;
  if (length_ < kMinLength) renormalise();
  model.count(symbol);
  return symbol;
}

std::uint32_t LazDecoder::readBits(std::uint32_t bits) {
  if (bits > 19) {
    const std::uint32_t low = readShort();
    const std::uint32_t high = readBits(bits - 16);
    return (high << 16) | low;
  }
  const std::uint32_t value = value_ / (length_ >>= bits);
  value_ -= length_ * value;
  if (length_ < kMinLength) renormalise();
  return value;
}

std::uint16_t LazDecoder::readShort() { return static_cast<std::uint16_t>(readBits(16)); }

std::uint32_t LazDecoder::readInt() {
  const std::uint32_t low = readShort();
  const std::uint32_t high = readShort();
  return (high << 16) | low;
}

std::uint64_t LazDecoder::readInt64() {
  const std::uint64_t low = readInt();
  const std::uint64_t high = readInt();
  return (high << 32) | low;
}

}  // namespace aerial_lift
