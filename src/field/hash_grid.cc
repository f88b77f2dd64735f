// Multiresolution hash encoding, written by hand: tiny-cuda-nn (its reference implementation) is a
// CUDA library and no CPU implementation is packaged for Debian.

#include "aerial_lift/field/hash_grid.h"

#include "aerial_lift/field/column_blocks.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

namespace aerial_lift {

nlohmann::json HashGridConfig::toJson() const {
  return {{"otype", "HashGrid"},
          {"n_levels", levels},
          {"n_features_per_level", features_per_level},
          {"log2_hashmap_size", log2_table_size},
          {"base_resolution", coarsest_resolution},
          {"finest_resolution", finest_resolution}};
}

HashGridConfig HashGridConfig::fromJson(const nlohmann::json& json, const HashGridConfig& defaults) {
  HashGridConfig config = defaults;
  config.levels = json.value("n_levels", config.levels);
  config.features_per_level = json.value("n_features_per_level", config.features_per_level);
  config.log2_table_size = json.value("log2_hashmap_size", config.log2_table_size);
  config.coarsest_resolution = json.value("base_resolution", config.coarsest_resolution);
  config.finest_resolution = json.value("finest_resolution", config.finest_resolution);
  return config;
}

void SparseGridGradient::resize(std::size_t parameters, const std::vector<std::size_t>& level_offsets,
                                int features) {
  values_.assign(parameters, 0.0f);
  features_ = features;
  const int levels = static_cast<int>(level_offsets.size()) - 1;
  level_offsets_.assign(level_offsets.begin(), level_offsets.end());
  seen_.assign(levels, {});
  for (int l = 0; l < levels; ++l) seen_[l].assign((level_offsets[l + 1] - level_offsets[l] + 63) / 64, 0);
}

std::size_t SparseGridGradient::touchedCount() const {
  std::size_t count = 0;
  for (const auto& words : seen_)
    for (std::uint64_t w : words) count += __builtin_popcountll(w);
  return count;
}

HashGridEncoding::HashGridEncoding(const HashGridConfig& config, const Eigen::Vector3d& box_extent,
                                   std::uint64_t seed)
    : config_(config) {
  if (config.levels < 1 || config.features_per_level < 1 || config.log2_table_size < 4 ||
      config.log2_table_size > 26 || config.coarsest_resolution < 1 ||
      config.finest_resolution < config.coarsest_resolution || config.features_per_level > 8)
    throw std::invalid_argument("invalid hash grid configuration");
  const double longest = box_extent.maxCoeff();
  const double growth =
      config.levels > 1 ? std::exp((std::log(double(config.finest_resolution)) -
                                    std::log(double(config.coarsest_resolution))) /
                                   (config.levels - 1))
                        : 1.0;
  const std::uint64_t table = std::uint64_t{1} << config.log2_table_size;
  std::size_t offset = 0;
  for (int l = 0; l < config.levels; ++l) {
    Level level;
    const double along_longest = config.coarsest_resolution * std::pow(growth, l);
    std::uint64_t dense = 1;
    for (int a = 0; a < 3; ++a) {
      level.resolution[a] = std::max(1, static_cast<int>(std::floor(along_longest * box_extent[a] / longest)));
      dense *= std::uint64_t(level.resolution[a] + 1);
    }
    level.hashed = dense > table;
    level.size = static_cast<std::uint32_t>(level.hashed ? table : (dense + 7) / 8 * 8);
    level.offset = offset;
    offset += level.size;
    levels_.push_back(level);
  }
  parameters_.resize(offset * config.features_per_level);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<float> uniform(-1e-4f, 1e-4f);
  for (float& p : parameters_) p = uniform(random);
}

SparseGridGradient HashGridEncoding::makeGradient() const {
  std::vector<std::size_t> offsets;
  for (const Level& l : levels_) offsets.push_back(l.offset);
  offsets.push_back(levels_.back().offset + levels_.back().size);
  SparseGridGradient gradient;
  gradient.resize(parameters_.size(), offsets, config_.features_per_level);
  return gradient;
}

inline void HashGridEncoding::corners(const Level& level, const float* position, Corners& out) const {
  int cell[3];
  float frac[3];
  for (int a = 0; a < 3; ++a) {
    const float x = std::clamp(position[a], 0.0f, 1.0f) * level.resolution[a];
    const int i = std::min(static_cast<int>(x), level.resolution[a] - 1);
    cell[a] = i;
    frac[a] = x - i;
  }
  // Per-axis terms of the index for the lower and upper corner, combined 8 ways below.
  std::uint32_t ix[2], iy[2], iz[2];
  if (level.hashed) {
    ix[0] = cell[0], ix[1] = cell[0] + 1;
    iy[0] = cell[1] * 2654435761u, iy[1] = (cell[1] + 1) * 2654435761u;
    iz[0] = cell[2] * 805459861u, iz[1] = (cell[2] + 1) * 805459861u;
  } else {
    const std::uint32_t sx = level.resolution[0] + 1, sxy = sx * (level.resolution[1] + 1);
    ix[0] = cell[0], ix[1] = cell[0] + 1;
    iy[0] = cell[1] * sx, iy[1] = (cell[1] + 1) * sx;
    iz[0] = cell[2] * sxy, iz[1] = (cell[2] + 1) * sxy;
  }
  const float wx[2] = {1 - frac[0], frac[0]}, wy[2] = {1 - frac[1], frac[1]}, wz[2] = {1 - frac[2], frac[2]};
  const std::uint32_t offset = static_cast<std::uint32_t>(level.offset), mask = level.size - 1;
  for (int c = 0; c < 8; ++c) {
    const int bx = c & 1, by = (c >> 1) & 1, bz = (c >> 2) & 1;
    const std::uint32_t index =
        level.hashed ? ((ix[bx] ^ iy[by] ^ iz[bz]) & mask) : (ix[bx] + iy[by] + iz[bz]);
    out.entry[c] = offset + index;
    out.weight[c] = wx[bx] * wy[by] * wz[bz];
  }
}

#if defined(__AVX2__) && defined(__FMA__)
namespace {

// The constants of one level in AVX2 lanes, and the corners of eight samples at a time: entry
// (level offset included) and trilinear weight of each of the 8 corners, one sample per lane.
struct LevelLanes {
  __m256 scale[3];
  __m256i top[3];
  __m256i mask, offset, stride_y, stride_z;
  bool hashed;

  LevelLanes(const Eigen::Vector3i& resolution, bool is_hashed, std::size_t level_offset, std::uint32_t size)
      : hashed(is_hashed) {
    for (int a = 0; a < 3; ++a) {
      scale[a] = _mm256_set1_ps(static_cast<float>(resolution[a]));
      top[a] = _mm256_set1_epi32(resolution[a] - 1);
    }
    mask = _mm256_set1_epi32(static_cast<int>(size - 1));
    offset = _mm256_set1_epi32(static_cast<int>(level_offset));
    stride_y = _mm256_set1_epi32(hashed ? static_cast<int>(2654435761u) : resolution[0] + 1);
    stride_z = _mm256_set1_epi32(hashed ? 805459861 : (resolution[0] + 1) * (resolution[1] + 1));
  }

  struct Corners {
    __m256i entry[8];
    __m256 weight[8];
  };

  void corners(const float* const axes[3], std::size_t i, Corners& out) const {
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
    const __m256i unit = _mm256_set1_epi32(1);
    __m256i cell[3];
    __m256 weight[3][2];
    for (int a = 0; a < 3; ++a) {
      const __m256 x = _mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(_mm256_loadu_ps(axes[a] + i), zero), one), scale[a]);
      cell[a] = _mm256_min_epi32(_mm256_cvttps_epi32(x), top[a]);
      weight[a][1] = _mm256_sub_ps(x, _mm256_cvtepi32_ps(cell[a]));
      weight[a][0] = _mm256_sub_ps(one, weight[a][1]);
    }
    // Per-axis terms of the index for the lower and upper corner: x + y*py + z*pz, hashed with XOR.
    __m256i term[3][2];
    term[0][0] = cell[0];
    term[0][1] = _mm256_add_epi32(cell[0], unit);
    term[1][0] = _mm256_mullo_epi32(cell[1], stride_y);
    term[1][1] = _mm256_add_epi32(term[1][0], stride_y);
    term[2][0] = _mm256_mullo_epi32(cell[2], stride_z);
    term[2][1] = _mm256_add_epi32(term[2][0], stride_z);
    for (int c = 0; c < 8; ++c) {
      const int bx = c & 1, by = (c >> 1) & 1, bz = (c >> 2) & 1;
      const __m256i index =
          hashed ? _mm256_and_si256(_mm256_xor_si256(_mm256_xor_si256(term[0][bx], term[1][by]), term[2][bz]), mask)
                 : _mm256_add_epi32(_mm256_add_epi32(term[0][bx], term[1][by]), term[2][bz]);
      out.entry[c] = _mm256_add_epi32(index, offset);
      out.weight[c] = _mm256_mul_ps(_mm256_mul_ps(weight[0][bx], weight[1][by]), weight[2][bz]);
    }
  }
};

// The corners of batch after batch of eight samples, computed a few batches ahead of their use
// and, for a table that does not fit in cache (the hashed levels, read at random), with their
// entries' cache lines asked for then (F = 2: an entry is 8 bytes).
class CornerPipeline {
 public:
  static constexpr std::size_t kAhead = 3;

  CornerPipeline(const LevelLanes& lanes, const float* const axes[3], std::size_t batches, const float* table)
      : lanes_(lanes), axes_(axes), batches_(batches), table_(table) {
    for (std::size_t b = 0; b < std::min(kAhead, batches); ++b) prepare(b);
  }
  // The corners of batch b (batches are taken in order).
  const LevelLanes::Corners& next(std::size_t b) {
    if (b + kAhead < batches_) prepare(b + kAhead);
    return ring_[b % (kAhead + 1)];
  }

 private:
  void prepare(std::size_t b) {
    LevelLanes::Corners& corners = ring_[b % (kAhead + 1)];
    lanes_.corners(axes_, 8 * b, corners);
    if (!table_) return;
    alignas(32) std::uint32_t entries[8];
    for (int c = 0; c < 8; ++c) {
      _mm256_store_si256(reinterpret_cast<__m256i*>(entries), corners.entry[c]);
      for (int j = 0; j < 8; ++j) _mm_prefetch(reinterpret_cast<const char*>(table_ + std::size_t(entries[j]) * 2), _MM_HINT_T0);
    }
  }

  const LevelLanes& lanes_;
  const float* const* axes_;
  std::size_t batches_;
  const float* table_;
  LevelLanes::Corners ring_[kAhead + 1];
};

}  // namespace

// Eight samples at a time for F = 2 (the configuration everyone uses): corners in AVX2 lanes, both
// features of an entry fetched by one 64-bit gather (four samples per gather), the entries of the
// batches ahead prefetched while these are read.
void HashGridEncoding::forwardLevelAvx2(const Level& level, const float* const axes[3], std::size_t n, float* out0,
                                        float* out1, std::size_t& done) const {
  const LevelLanes lanes(level.resolution, level.hashed, level.offset, level.size);
  const long long* pairs = reinterpret_cast<const long long*>(parameters_.data());  // (f0, f1) per entry
  const std::size_t batches = n / 8;
  CornerPipeline pipeline(lanes, axes, batches, level.hashed ? parameters_.data() : nullptr);
  for (std::size_t b = 0; b < batches; ++b) {
    const std::size_t i = 8 * b;
    const LevelLanes::Corners& current = pipeline.next(b);
    // Lanes (f0, f1) of samples 0-3 and 4-7, interleaved.
    __m256 low = _mm256_setzero_ps(), high = _mm256_setzero_ps();
    for (int c = 0; c < 8; ++c) {
      const __m256 entries_low = _mm256_castsi256_ps(
          _mm256_i32gather_epi64(pairs, _mm256_castsi256_si128(current.entry[c]), 8));
      const __m256 entries_high = _mm256_castsi256_ps(
          _mm256_i32gather_epi64(pairs, _mm256_extracti128_si256(current.entry[c], 1), 8));
      // Weights of samples 0-3 and 4-7, each repeated for its two features.
      const __m256 w = current.weight[c];
      const __m256 w_low = _mm256_permutevar8x32_ps(w, _mm256_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3));
      const __m256 w_high = _mm256_permutevar8x32_ps(w, _mm256_setr_epi32(4, 4, 5, 5, 6, 6, 7, 7));
      low = _mm256_fmadd_ps(w_low, entries_low, low);
      high = _mm256_fmadd_ps(w_high, entries_high, high);
    }
    // Deinterleave: f0 of the 8 samples, then f1.
    const __m256i even = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
    const __m256 a = _mm256_permutevar8x32_ps(low, even), h = _mm256_permutevar8x32_ps(high, even);
    _mm256_storeu_ps(out0 + i, _mm256_permute2f128_ps(a, h, 0x20));
    _mm256_storeu_ps(out1 + i, _mm256_permute2f128_ps(a, h, 0x31));
  }
  done = 8 * batches;
}

// Eight samples at a time for F = 2: corners in AVX2 lanes, then the scatter (no AVX2 scatter
// exists) of the samples with a gradient, the entries of the batches ahead prefetched meanwhile.
void HashGridEncoding::backwardLevelAvx2(int l, const float* const axes[3], std::size_t n, const float* dy0,
                                         const float* dy1, SparseGridGradient& gradient, std::size_t& done) const {
  const Level& level = levels_[l];
  const LevelLanes lanes(level.resolution, level.hashed, level.offset, level.size);
  const std::size_t batches = n / 8;
  CornerPipeline pipeline(lanes, axes, batches, level.hashed ? gradient.values().data() : nullptr);
  alignas(32) std::uint32_t entries[8];
  alignas(32) float g0[8], g1[8];
  for (std::size_t b = 0; b < batches; ++b) {
    const std::size_t i = 8 * b;
    const LevelLanes::Corners& current = pipeline.next(b);
    const __m256 d0 = _mm256_loadu_ps(dy0 + i), d1 = _mm256_loadu_ps(dy1 + i);
    const __m256 zero = _mm256_setzero_ps();
    // Samples whose features got no gradient touch nothing (as the scalar path).
    const int live = _mm256_movemask_ps(_mm256_or_ps(_mm256_cmp_ps(d0, zero, _CMP_NEQ_UQ),
                                                     _mm256_cmp_ps(d1, zero, _CMP_NEQ_UQ)));
    if (live) {
      for (int c = 0; c < 8; ++c) {
        _mm256_store_si256(reinterpret_cast<__m256i*>(entries), current.entry[c]);
        _mm256_store_ps(g0, _mm256_mul_ps(current.weight[c], d0));
        _mm256_store_ps(g1, _mm256_mul_ps(current.weight[c], d1));
        for (int bits = live; bits; bits &= bits - 1) {
          const int j = __builtin_ctz(bits);
          gradient.addPair(l, entries[j], g0[j], g1[j]);
        }
      }
    }
  }
  done = 8 * batches;
}
#endif

namespace {
using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The three coordinates of n samples (x y z per sample) as three rows.
RowMajor splitAxes(const float* positions, std::size_t n) {
  RowMajor axes(3, static_cast<Eigen::Index>(n));
  copyColumns(axes, Eigen::Map<const Eigen::MatrixXf>(positions, 3, static_cast<Eigen::Index>(n)));
  return axes;
}
}  // namespace

void HashGridEncoding::forward(const float* positions, std::size_t n, float* features, std::size_t column_stride) const {
  const int F = config_.features_per_level;
  const int dims = outputDims();
  // One level at a time per thread, so that each level's table stays in cache while all samples
  // are looked up in it; results go to feature-major rows (no two threads share a cache line),
  // then are transposed into the per-sample columns.
  const RowMajor axes = splitAxes(positions, n);
  RowMajor rows(dims, static_cast<Eigen::Index>(n));
  const float* const axis_rows[3] = {axes.row(0).data(), axes.row(1).data(), axes.row(2).data()};
  tbb::parallel_for(0, config_.levels, [&](int l) {
    const Level& level = levels_[l];
    float* out = rows.data() + std::size_t(l) * F * n;
    std::size_t done = 0;
#if defined(__AVX2__) && defined(__FMA__)
    if (F == 2) forwardLevelAvx2(level, axis_rows, n, out, out + n, done);
#endif
    Corners c;
    for (std::size_t i = done; i < n; ++i) {
      const float p[3] = {axis_rows[0][i], axis_rows[1][i], axis_rows[2][i]};
      corners(level, p, c);
      for (int f = 0; f < F; ++f) out[f * n + i] = 0.0f;
      for (int k = 0; k < 8; ++k) {
        const float* entry = parameters_.data() + std::size_t(c.entry[k]) * F;
        for (int f = 0; f < F; ++f) out[f * n + i] += c.weight[k] * entry[f];
      }
    }
  });
  Eigen::Map<Eigen::MatrixXf, 0, Eigen::OuterStride<>> columns(features, dims, static_cast<Eigen::Index>(n),
                                                              Eigen::OuterStride<>(static_cast<Eigen::Index>(column_stride)));
  copyColumns(columns, rows);
}

void HashGridEncoding::backward(const float* positions, std::size_t n, const float* feature_gradients,
                                std::size_t column_stride, SparseGridGradient& gradient) const {
  const int F = config_.features_per_level;
  const int dims = outputDims();
  // The gradients as feature-major rows, so that each level reads only its own.
  const RowMajor axes = splitAxes(positions, n);
  RowMajor rows(dims, static_cast<Eigen::Index>(n));
  copyColumns(rows, Eigen::Map<const Eigen::MatrixXf, 0, Eigen::OuterStride<>>(
                         feature_gradients, dims, static_cast<Eigen::Index>(n),
                         Eigen::OuterStride<>(static_cast<Eigen::Index>(column_stride))));
  const float* const axis_rows[3] = {axes.row(0).data(), axes.row(1).data(), axes.row(2).data()};
  // One thread per level: each level's gradient entries are written by a single thread.
  tbb::parallel_for(0, config_.levels, [&](int l) {
    const Level& level = levels_[l];
    const float* dy = rows.data() + std::size_t(l) * F * n;
    std::size_t done = 0;
#if defined(__AVX2__) && defined(__FMA__)
    if (F == 2) backwardLevelAvx2(l, axis_rows, n, dy, dy + n, gradient, done);
#endif
    Corners c;
    float g[8];
    for (std::size_t i = done; i < n; ++i) {
      bool zero = true;
      for (int f = 0; f < F; ++f) zero &= dy[f * n + i] == 0.0f;
      if (zero) continue;
      const float p[3] = {axis_rows[0][i], axis_rows[1][i], axis_rows[2][i]};
      corners(level, p, c);
      for (int k = 0; k < 8; ++k) {
        for (int f = 0; f < F; ++f) g[f] = c.weight[k] * dy[f * n + i];
        gradient.add(l, c.entry[k], g);
      }
    }
  });
}

}  // namespace aerial_lift
