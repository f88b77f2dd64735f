#pragma once
// Multiresolution hash encoding (Müller et al., instant-ngp) over the field's normalised box
// [0,1]^3: L levels of F features, each level a dense grid while it fits in 2^T entries and a
// spatial hash (XOR of coordinates times large primes) beyond; trilinear interpolation with its
// analytic gradient. The box is a cuboid, so each axis gets a resolution proportional to its
// extent (StreetSurf): aerial scenes are wide and flat.
//
// Features are written column-major, one column of L*F values per sample, as the MLPs take them.
// Work is split by level (TBB), which keeps each level's table hot in cache and lets the backward
// pass scatter gradients without atomics.

#include <Eigen/Core>
#include <algorithm>
#include <nlohmann/json_fwd.hpp>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aerial_lift {

struct HashGridConfig {
  int levels = 16;
  int features_per_level = 2;
  int log2_table_size = 19;
  int coarsest_resolution = 16;  // along the longest axis of the box
  int finest_resolution = 2048;  // along the longest axis of the box

  // As tiny-cuda-nn's "encoding" object ({"otype": "HashGrid", "n_levels", ...}); keys left out
  // keep the values of `defaults`.
  nlohmann::json toJson() const;
  static HashGridConfig fromJson(const nlohmann::json& json, const HashGridConfig& defaults);
};

// Gradient of the grid's parameters, kept sparse: a bitmap per level marks the entries a batch
// touched, so that the optimiser's step (which also resets the gradient) costs what the batch cost,
// not the table size, and visits the touched entries in memory order.
class SparseGridGradient {
 public:
  void resize(std::size_t parameters, const std::vector<std::size_t>& level_offsets, int features);
  std::vector<float>& values() { return values_; }
  const std::vector<float>& values() const { return values_; }
  int levels() const { return static_cast<int>(seen_.size()); }
  int features() const { return features_; }
  // Adds `g` (features() values) to entry `entry` of `level`; one thread per level at a time.
  void add(int level, std::uint32_t entry, const float* g) {
    const std::uint32_t local = entry - level_offsets_[level];
    seen_[level][local >> 6] |= std::uint64_t{1} << (local & 63);
    float* v = values_.data() + std::size_t(entry) * features_;
    for (int f = 0; f < features_; ++f) v[f] += g[f];
  }
  // The same for features() == 2.
  void addPair(int level, std::uint32_t entry, float g0, float g1) {
    const std::uint32_t local = entry - level_offsets_[level];
    seen_[level][local >> 6] |= std::uint64_t{1} << (local & 63);
    float* v = values_.data() + std::size_t(entry) * 2;
    v[0] += g0;
    v[1] += g1;
  }
  // Calls visit(entry) for every touched entry of `level`, in increasing order.
  template <typename Visit>
  void forEachTouched(int level, const Visit& visit) const {
    const auto& words = seen_[level];
    for (std::size_t w = 0; w < words.size(); ++w)
      for (std::uint64_t bits = words[w]; bits; bits &= bits - 1)
        visit(level_offsets_[level] + static_cast<std::uint32_t>(w * 64 + __builtin_ctzll(bits)));
  }
  // Calls visit(first, count, values of first) for every run of consecutive touched entries of
  // `level`, in increasing order, and forgets them: the values are zeroed after the visit (an
  // optimiser's step and the reset in one pass; runs let it work on contiguous memory).
  template <typename Visit>
  void consumeTouched(int level, const Visit& visit) {
    auto& words = seen_[level];
    for (std::size_t w = 0; w < words.size(); ++w) {
      std::uint64_t bits = words[w];
      while (bits) {
        const int start = __builtin_ctzll(bits);
        const std::uint64_t rest = ~(bits >> start);
        const int length = rest ? __builtin_ctzll(rest) : 64 - start;
        const std::uint32_t first = level_offsets_[level] + static_cast<std::uint32_t>(w * 64 + start);
        float* v = values_.data() + std::size_t(first) * features_;
        visit(first, static_cast<std::uint32_t>(length), static_cast<const float*>(v));
        std::fill(v, v + std::size_t(length) * features_, 0.0f);
        bits = length + start >= 64 ? 0 : bits & (~std::uint64_t{0} << (start + length));
      }
      words[w] = 0;
    }
  }
  std::size_t touchedCount() const;

 private:
  std::vector<float> values_;
  std::vector<std::vector<std::uint64_t>> seen_;  // bitmap per level
  std::vector<std::uint32_t> level_offsets_;
  int features_ = 2;
};

class HashGridEncoding {
 public:
  HashGridEncoding(const HashGridConfig& config, const Eigen::Vector3d& box_extent, std::uint64_t seed);

  const HashGridConfig& config() const { return config_; }
  int outputDims() const { return config_.levels * config_.features_per_level; }
  std::size_t parameterCount() const { return parameters_.size(); }
  std::vector<float>& parameters() { return parameters_; }
  const std::vector<float>& parameters() const { return parameters_; }
  // Grid resolution (cells) of a level along each axis, and whether the level is hashed.
  Eigen::Vector3i resolution(int level) const { return levels_[level].resolution; }
  bool hashed(int level) const { return levels_[level].hashed; }

  // positions: n samples, 3 floats each, in [0,1]^3 (clamped); features: outputDims() x n, sample
  // k's at features + k * column_stride (a stride above outputDims(): the encoding's rows of a
  // larger matrix, such as a network's input).
  void forward(const float* positions, std::size_t n, float* features, std::size_t column_stride) const;
  void forward(const float* positions, std::size_t n, float* features) const {
    forward(positions, n, features, static_cast<std::size_t>(outputDims()));
  }
  // feature_gradients: as forward wrote the features.
  void backward(const float* positions, std::size_t n, const float* feature_gradients, std::size_t column_stride,
                SparseGridGradient& gradient) const;
  void backward(const float* positions, std::size_t n, const float* feature_gradients,
                SparseGridGradient& gradient) const {
    backward(positions, n, feature_gradients, static_cast<std::size_t>(outputDims()), gradient);
  }
  SparseGridGradient makeGradient() const;

 private:
  struct Level {
    Eigen::Vector3i resolution;  // cells per axis
    bool hashed = false;
    std::size_t offset = 0;      // first entry of the level (in entries of F features)
    std::uint32_t size = 0;      // entries in the level
  };
  struct Corners {
    std::uint32_t entry[8];
    float weight[8];
  };
  void corners(const Level& level, const float* position, Corners& out) const;
#if defined(__AVX2__) && defined(__FMA__)
  // Writes features 0 and 1 of samples [0, done) of `level` (F = 2); the caller finishes the rest.
  void forwardLevelAvx2(const Level& level, const float* const axes[3], std::size_t n, float* out0, float* out1,
                        std::size_t& done) const;
  // Scatters the gradients (dy0, dy1: features 0 and 1) of samples [0, done) of level `l` (F = 2).
  void backwardLevelAvx2(int l, const float* const axes[3], std::size_t n, const float* dy0, const float* dy1,
                         SparseGridGradient& gradient, std::size_t& done) const;
#endif

  HashGridConfig config_;
  std::vector<Level> levels_;
  std::vector<float> parameters_;
};

}  // namespace aerial_lift
