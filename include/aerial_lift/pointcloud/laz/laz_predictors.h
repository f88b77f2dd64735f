#pragma once
// What LAZ's point compressors of both families (pointwise, formats 0-3; layered, formats 6-8)
// predict with: 32-bit arithmetic that wraps as the format's does, LASzip's running "median" of
// five coordinate differences, the rounding of the GPS-time multiplier, and tables of models made
// at first use. Internal to the LAZ codec; reproduced exactly, since a decoder's predictions must
// be the encoder's.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

#include "aerial_lift/pointcloud/laz/arithmetic_coder.h"

namespace aerial_lift {

// Coordinates are coded as differences that wrap (the decoder wraps them back).
inline std::int32_t wrappingDifference(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) - static_cast<std::uint32_t>(b));
}
inline std::int32_t wrappingSum(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(b));
}
inline std::int32_t wrappingProduct(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) * static_cast<std::uint32_t>(b));
}

// LASzip's rounding of the ratio of two GPS-time differences (add or subtract a half in float,
// truncate). Out of the int32 range it gives INT32_MIN, as the x86 conversion LASzip relies on.
inline std::int32_t roundRatio(float ratio) {
  const float shifted = ratio >= 0 ? ratio + 0.5f : ratio - 0.5f;
  if (!(shifted > -2147483649.0f && shifted < 2147483648.0f))
    return std::numeric_limits<std::int32_t>::min();
  return static_cast<std::int32_t>(shifted);
}

// LASzip's running "median" of five coordinate differences: five sorted values into which each
// new one is inserted, pushing out the largest or (alternately, when a value lands at or beyond
// the middle) the smallest. It is the format's predictor, not a true median of the last five.
class Median5 {
 public:
  std::int32_t get() const { return values_[2]; }

  void add(std::int32_t v) {
    const std::int32_t middle = values_[2];
    if (drop_largest_) {
      std::size_t at = 4;
      for (; at > 0 && values_[at - 1] > v; --at) values_[at] = values_[at - 1];
      values_[at] = v;
      drop_largest_ = v < middle;
    } else {
      std::size_t at = 0;
      for (; at < 4 && values_[at + 1] < v; ++at) values_[at] = values_[at + 1];
      values_[at] = v;
      drop_largest_ = !(middle < v);
    }
  }

 private:
  std::array<std::int32_t, 5> values_{};
  bool drop_largest_ = true;
};

// A table of N symbol models indexed by a context, each made at first use (as LASzip does; a
// fresh model is the same whenever it is made).
template <std::size_t N>
class LazyModels {
 public:
  explicit LazyModels(std::uint32_t symbols) : symbols_(symbols) {}
  LazSymbolModel& operator[](std::size_t i) {
    if (!models_[i]) models_[i].emplace(symbols_);
    return *models_[i];
  }

 private:
  std::uint32_t symbols_;
  std::array<std::optional<LazSymbolModel>, N> models_;
};

}  // namespace aerial_lift
