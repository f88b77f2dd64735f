// Multiresolution hash encoding, written by hand: tiny-cuda-nn (its reference implementation) is a
// CUDA library and no CPU implementation is packaged for Debian.

#include "aerial_lift/field/hash_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif
#include <cmath>
#include <random>
#include <stdexcept>

namespace aerial_lift {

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

void SparseGridGradient::clear() {
  tbb::parallel_for(0, levels(), [&](int level) {
    forEachTouched(level, [&](std::uint32_t entry) {
      float* v = values_.data() + std::size_t(entry) * features_;
      for (int f = 0; f < features_; ++f) v[f] = 0.0f;
    });
    std::fill(seen_[level].begin(), seen_[level].end(), 0);
  });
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
// Eight samples at a time for F = 2 (the configuration everyone uses): corner indices and
// trilinear weights computed in AVX2 lanes, features fetched with gathers.
void HashGridEncoding::forwardLevelAvx2(const Level& level, const float* const axes[3], std::size_t n, float* out0,
                                        float* out1, std::size_t& done) const {
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  __m256 scale[3];
  __m256i top[3];
  for (int a = 0; a < 3; ++a) {
    scale[a] = _mm256_set1_ps(static_cast<float>(level.resolution[a]));
    top[a] = _mm256_set1_epi32(level.resolution[a] - 1);
  }
  const __m256i mask = _mm256_set1_epi32(static_cast<int>(level.size - 1));
  const __m256i offset = _mm256_set1_epi32(static_cast<int>(level.offset));
  const __m256i prime_y = _mm256_set1_epi32(static_cast<int>(2654435761u));
  const __m256i prime_z = _mm256_set1_epi32(805459861);
  const __m256i stride_y = _mm256_set1_epi32(level.resolution[0] + 1);
  const __m256i stride_z = _mm256_set1_epi32((level.resolution[0] + 1) * (level.resolution[1] + 1));
  const __m256i unit = _mm256_set1_epi32(1);
  const float* table = parameters_.data();
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    __m256i cell[3];
    __m256 weight[3][2];
    for (int a = 0; a < 3; ++a) {
      const __m256 x = _mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(_mm256_loadu_ps(axes[a] + i), zero), one), scale[a]);
      cell[a] = _mm256_min_epi32(_mm256_cvttps_epi32(x), top[a]);
      weight[a][1] = _mm256_sub_ps(x, _mm256_cvtepi32_ps(cell[a]));
      weight[a][0] = _mm256_sub_ps(one, weight[a][1]);
    }
    __m256i term[3][2];
    term[0][0] = cell[0];
    term[0][1] = _mm256_add_epi32(cell[0], unit);
    if (level.hashed) {
      term[1][0] = _mm256_mullo_epi32(cell[1], prime_y);
      term[1][1] = _mm256_mullo_epi32(_mm256_add_epi32(cell[1], unit), prime_y);
      term[2][0] = _mm256_mullo_epi32(cell[2], prime_z);
      term[2][1] = _mm256_mullo_epi32(_mm256_add_epi32(cell[2], unit), prime_z);
    } else {
      term[1][0] = _mm256_mullo_epi32(cell[1], stride_y);
      term[1][1] = _mm256_add_epi32(term[1][0], stride_y);
      term[2][0] = _mm256_mullo_epi32(cell[2], stride_z);
      term[2][1] = _mm256_add_epi32(term[2][0], stride_z);
    }
    __m256 feature0 = zero, feature1 = zero;
    for (int c = 0; c < 8; ++c) {
      const int bx = c & 1, by = (c >> 1) & 1, bz = (c >> 2) & 1;
      __m256i index = level.hashed ? _mm256_and_si256(_mm256_xor_si256(_mm256_xor_si256(term[0][bx], term[1][by]), term[2][bz]), mask)
                                   : _mm256_add_epi32(_mm256_add_epi32(term[0][bx], term[1][by]), term[2][bz]);
      index = _mm256_slli_epi32(_mm256_add_epi32(index, offset), 1);  // float index of feature 0
      const __m256 w = _mm256_mul_ps(_mm256_mul_ps(weight[0][bx], weight[1][by]), weight[2][bz]);
      feature0 = _mm256_fmadd_ps(w, _mm256_i32gather_ps(table, index, 4), feature0);
      feature1 = _mm256_fmadd_ps(w, _mm256_i32gather_ps(table + 1, index, 4), feature1);
    }
    _mm256_storeu_ps(out0 + i, feature0);
    _mm256_storeu_ps(out1 + i, feature1);
  }
  done = i;
}
#endif

void HashGridEncoding::forward(const float* positions, std::size_t n, float* features) const {
  const int F = config_.features_per_level;
  const int dims = outputDims();
  // One level at a time per thread, so that each level's table stays in cache while all samples
  // are looked up in it; results go to feature-major rows (no two threads share a cache line),
  // then are transposed into the per-sample columns.
  std::vector<float> axes(3 * n), rows(std::size_t(dims) * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) axes[a * n + i] = positions[3 * i + a];
  const float* const axis_rows[3] = {axes.data(), axes.data() + n, axes.data() + 2 * n};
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
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<Eigen::MatrixXf>(features, dims, static_cast<Eigen::Index>(n)) =
      Eigen::Map<const RowMajor>(rows.data(), dims, static_cast<Eigen::Index>(n));
}

void HashGridEncoding::backward(const float* positions, std::size_t n, const float* feature_gradients,
                                SparseGridGradient& gradient) const {
  const int F = config_.features_per_level;
  const int dims = outputDims();
  // One thread per level: each level's gradient entries are written by a single thread.
  tbb::parallel_for(0, config_.levels, [&](int l) {
    const Level& level = levels_[l];
    Corners c;
    float g[8];
    for (std::size_t i = 0; i < n; ++i) {
      const float* dy = feature_gradients + std::size_t(dims) * i + l * F;
      bool zero = true;
      for (int f = 0; f < F; ++f) zero &= dy[f] == 0.0f;
      if (zero) continue;
      corners(level, positions + 3 * i, c);
      for (int k = 0; k < 8; ++k) {
        for (int f = 0; f < F; ++f) g[f] = c.weight[k] * dy[f];
        gradient.add(l, c.entry[k], g);
      }
    }
  });
}

}  // namespace aerial_lift
