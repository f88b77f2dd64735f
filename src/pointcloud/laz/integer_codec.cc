// LAZ's integer compressor, written from the LAZ format description (see the header).
#include "aerial_lift/pointcloud/laz/integer_codec.h"

#include <limits>

namespace aerial_lift {
namespace {

constexpr std::uint32_t kModelledBits = 8;  // the high bits of a corrector that get a model

}  // namespace

LazIntegerCodec::LazIntegerCodec(std::uint32_t bits, std::uint32_t contexts) : contexts_(contexts) {
  if (bits > 0 && bits < 32) {
    corrector_bits_ = bits;
    corrector_range_ = 1u << bits;
    corrector_min_ = -static_cast<std::int32_t>(corrector_range_ / 2);
    corrector_max_ = corrector_min_ + static_cast<std::int32_t>(corrector_range_ - 1);
  } else {
    corrector_bits_ = 32;
    corrector_range_ = 0;
    corrector_min_ = std::numeric_limits<std::int32_t>::min();
    corrector_max_ = std::numeric_limits<std::int32_t>::max();
  }
}

void LazIntegerCodec::makeModels() {
  if (!k_models_.empty()) return;
  k_models_.assign(contexts_, LazSymbolModel(corrector_bits_ + 1));
  corrector_models_.reserve(corrector_bits_);
  for (std::uint32_t i = 1; i <= corrector_bits_; ++i)
    corrector_models_.emplace_back(1u << (i <= kModelledBits ? i : kModelledBits));
}

void LazIntegerCodec::encode(LazEncoder& encoder, std::int32_t prediction, std::int32_t value,
                             std::uint32_t context) {
  makeModels();
  // Wrapping arithmetic: the corrector is folded into [corrector_min_, corrector_max_].
  auto corrector = static_cast<std::int32_t>(static_cast<std::uint32_t>(value) -
                                             static_cast<std::uint32_t>(prediction));
  if (corrector < corrector_min_)
    corrector = static_cast<std::int32_t>(static_cast<std::uint32_t>(corrector) + corrector_range_);
  else if (corrector > corrector_max_)
    corrector = static_cast<std::int32_t>(static_cast<std::uint32_t>(corrector) - corrector_range_);
  encodeCorrector(encoder, corrector, k_models_[context]);
}

void LazIntegerCodec::encodeCorrector(LazEncoder& encoder, std::int32_t c, LazSymbolModel& k_model) {
  // k: the tightest interval [-(2^k - 1), 2^k] that holds c.
  std::uint32_t magnitude = c <= 0 ? 0u - static_cast<std::uint32_t>(c) : static_cast<std::uint32_t>(c) - 1;
  for (k_ = 0; magnitude; ++k_) magnitude >>= 1;
  encoder.encodeSymbol(k_model, k_);
  if (k_ == 0) {
    encoder.encodeBit(corrector_0_, static_cast<std::uint32_t>(c));
    return;
  }
  if (k_ == 32) return;  // c is INT32_MIN: k says it all
  // Into [0, 2^k - 1]: negatives shift up by 2^k - 1, positives down by 1.
  std::uint32_t position = c < 0 ? static_cast<std::uint32_t>(c) + ((1u << k_) - 1)
                                 : static_cast<std::uint32_t>(c) - 1;
  if (k_ <= kModelledBits) {
    encoder.encodeSymbol(corrector_models_[k_ - 1], position);
  } else {
    const std::uint32_t low_bits = k_ - kModelledBits;
    encoder.encodeSymbol(corrector_models_[k_ - 1], position >> low_bits);
    encoder.writeBits(low_bits, position & ((1u << low_bits) - 1));
  }
}

std::int32_t LazIntegerCodec::decode(LazDecoder& decoder, std::int32_t prediction,
                                     std::uint32_t context) {
  makeModels();
  std::uint32_t value = static_cast<std::uint32_t>(prediction) +
                        static_cast<std::uint32_t>(decodeCorrector(decoder, k_models_[context]));
  if (corrector_range_ != 0) {
    if (static_cast<std::int32_t>(value) < 0)
      value += corrector_range_;
    else if (value >= corrector_range_)
      value -= corrector_range_;
  }
  return static_cast<std::int32_t>(value);
}

std::int32_t LazIntegerCodec::decodeCorrector(LazDecoder& decoder, LazSymbolModel& k_model) {
  k_ = decoder.decodeSymbol(k_model);
  if (k_ == 0) return static_cast<std::int32_t>(decoder.decodeBit(corrector_0_));
  if (k_ == 32) return corrector_min_;
  std::uint32_t position;
  if (k_ <= kModelledBits) {
    position = decoder.decodeSymbol(corrector_models_[k_ - 1]);
  } else {
    const std::uint32_t low_bits = k_ - kModelledBits;
    position = decoder.decodeSymbol(corrector_models_[k_ - 1]) << low_bits;
    position |= decoder.readBits(low_bits);
  }
  // Back from [0, 2^k - 1]: the upper half is positive (+1), the lower half negative.
  if (position >= (1u << (k_ - 1))) return static_cast<std::int32_t>(position + 1);
  return static_cast<std::int32_t>(position - ((1u << k_) - 1));
}

}  // namespace aerial_lift
