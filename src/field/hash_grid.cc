// Multiresolution hash encoding, written by hand: tiny-cuda-nn (its reference implementation) is a
// CUDA library and no CPU implementation is packaged for Debian.

#include "aerial_lift/field/hash_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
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

void HashGridEncoding::forward(const float* positions, std::size_t n, float* features) const {
  const int F = config_.features_per_level;
  const int dims = outputDims();
  // Blocks of samples in parallel, levels one after another inside a block: every thread reads
  // all tables, each writes only its own samples' columns.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const auto& range) {
    Corners c;
    for (int l = 0; l < config_.levels; ++l) {
      const Level& level = levels_[l];
      for (std::size_t i = range.begin(); i < range.end(); ++i) {
        corners(level, positions + 3 * i, c);
        float* out = features + std::size_t(dims) * i + l * F;
        for (int f = 0; f < F; ++f) out[f] = 0.0f;
        for (int k = 0; k < 8; ++k) {
          const float* p = parameters_.data() + std::size_t(c.entry[k]) * F;
          for (int f = 0; f < F; ++f) out[f] += c.weight[k] * p[f];
        }
      }
    }
  });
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
