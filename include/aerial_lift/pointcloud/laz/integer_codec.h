#pragma once
// LAZ's integer compressor: a value coded as its corrector from a prediction, the corrector's bit
// length k through an adaptive model (one per context), then its position within the k-bit
// interval (modelled up to 8 bits, raw beyond). Both directions share the models and k, which the
// point compressors use as a context for the next value.

#include <cstdint>
#include <memory>
#include <vector>

#include "aerial_lift/pointcloud/laz/arithmetic_coder.h"

namespace aerial_lift {

class LazIntegerCodec {
 public:
  // Values of `bits` bits (1..32; 32: the whole int32 range), `contexts` independent k models.
  explicit LazIntegerCodec(std::uint32_t bits = 16, std::uint32_t contexts = 1);

  void encode(LazEncoder& encoder, std::int32_t prediction, std::int32_t value,
              std::uint32_t context);
  std::int32_t decode(LazDecoder& decoder, std::int32_t prediction, std::uint32_t context);

  // The bit length of the last corrector.
  std::uint32_t k() const { return k_; }

 private:
  void encodeCorrector(LazEncoder& encoder, std::int32_t corrector, LazSymbolModel& k_model);
  std::int32_t decodeCorrector(LazDecoder& decoder, LazSymbolModel& k_model);
  // The models are made at first use, as LASzip's.
  void makeModels();

  std::uint32_t corrector_bits_;
  std::uint32_t corrector_range_;  // 0 for 32 bits
  std::int32_t corrector_min_;
  std::int32_t corrector_max_;
  std::uint32_t contexts_;
  std::uint32_t k_ = 0;
  std::vector<LazSymbolModel> k_models_;        // one per context
  LazBitModel corrector_0_;                     // k = 0: the corrector is 0 or 1
  std::vector<LazSymbolModel> corrector_models_;  // k = 1..bits
};

}  // namespace aerial_lift
