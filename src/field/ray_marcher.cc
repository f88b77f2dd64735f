#include "aerial_lift/field/ray_marcher.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace aerial_lift {
namespace {

// Distance along the ray to the exit of the occupancy cell containing `p` (normalised coordinates;
// `d` is the direction in normalised units per metre).
float cellExit(const float* p, const float* d, const Eigen::Vector3i& resolution) {
  float exit = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12f) continue;
    const float cell = std::floor(p[a] * resolution[a]);
    const float boundary = (d[a] > 0 ? cell + 1 : cell) / resolution[a];
    exit = std::min(exit, (boundary - p[a]) / d[a]);
  }
  return std::max(exit, 0.0f);
}

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Appends the ray's samples to ts and deltas.
void marchOne(const Ray& ray, const SceneBox& box, const OccupancyGrid& grid, const MarchingConfig& config,
              float offset, std::vector<float>& ts, std::vector<float>& deltas) {
  const std::size_t first = ts.size();
  const Eigen::Vector3f origin = box.normalize(ray.origin);
  const Eigen::Vector3f direction = (ray.direction.cwiseQuotient(box.extent())).cast<float>();
  const bool band = ray.guide_t > 0;
  const float band_low = ray.guide_t - config.depth_band, band_high = ray.guide_t + config.depth_band;
  auto stepAt = [&](float t) {
    float step = std::clamp(t * ray.cone, config.min_step, config.max_step);
    if (band && (t < band_low || t > band_high)) step *= config.coarse_factor;
    return step;
  };
  float t = ray.t_near + offset * stepAt(ray.t_near);
  const float epsilon = 1e-4f;
  while (t < ray.t_far && static_cast<int>(ts.size() - first) < config.max_samples_per_ray) {
    float p[3];
    for (int a = 0; a < 3; ++a) p[a] = origin[a] + t * direction[a];
    if (!grid.occupied(p)) {
      t += cellExit(p, direction.data(), grid.resolution()) + epsilon;
      continue;
    }
    const float step = stepAt(t);
    ts.push_back(t);
    deltas.push_back(step);
    t += step;
  }
}

}  // namespace

bool clipRay(const SceneBox& box, Ray& ray) {
  double t_near, t_far;
  if (!box.clip(ray.origin, ray.direction, t_near, t_far)) return false;
  ray.t_near = static_cast<float>(t_near);
  ray.t_far = static_cast<float>(t_far);
  return true;
}

void marchRays(const std::vector<Ray>& rays, const SceneBox& box, const OccupancyGrid& grid,
               const MarchingConfig& config, bool jitter, std::uint64_t seed, RaySamples& samples) {
  // Rays are marched in blocks, each into buffers of its own: a few allocations per block rather
  // than a growing vector per ray (those spent a tenth of a rendering's time in the allocator).
  constexpr std::size_t kBlockRays = 64;
  struct Block {
    std::vector<float> ts, deltas;
    std::vector<std::uint32_t> counts;
  };
  const std::size_t n = rays.size();
  std::vector<Block> blocks((n + kBlockRays - 1) / kBlockRays);
  tbb::parallel_for(std::size_t(0), blocks.size(), [&](std::size_t b) {
    Block& block = blocks[b];
    for (std::size_t r = b * kBlockRays; r < std::min(n, (b + 1) * kBlockRays); ++r) {
      const Ray& ray = rays[r];
      const std::size_t before = block.ts.size();
      if (ray.t_far > ray.t_near) {
        const float offset = jitter ? (mix(seed ^ mix(r)) >> 40) / float(1 << 24) : 0.5f;
        marchOne(ray, box, grid, config, offset, block.ts, block.deltas);
      }
      block.counts.push_back(static_cast<std::uint32_t>(block.ts.size() - before));
    }
  });
  samples.ray_begin.assign(n + 1, 0);
  for (std::size_t r = 0; r < n; ++r)
    samples.ray_begin[r + 1] = samples.ray_begin[r] + blocks[r / kBlockRays].counts[r % kBlockRays];
  const std::size_t total = samples.ray_begin[n];
  samples.t.resize(total);
  samples.delta.resize(total);
  samples.positions.resize(3 * total);
  samples.directions.resize(3 * total);
  tbb::parallel_for(std::size_t(0), blocks.size(), [&](std::size_t b) {
    const Block& block = blocks[b];
    std::size_t k = 0;  // the sample's place in its block's buffers
    for (std::size_t r = b * kBlockRays; r < std::min(n, (b + 1) * kBlockRays); ++r) {
      const Ray& ray = rays[r];
      const Eigen::Vector3f origin = box.normalize(ray.origin);
      const Eigen::Vector3f direction = (ray.direction.cwiseQuotient(box.extent())).cast<float>();
      const Eigen::Vector3f unit = ray.direction.cast<float>();
      for (std::uint32_t s = samples.ray_begin[r]; s < samples.ray_begin[r + 1]; ++s, ++k) {
        samples.t[s] = block.ts[k];
        samples.delta[s] = block.deltas[k];
        for (int a = 0; a < 3; ++a) {
          samples.positions[3 * s + a] = std::clamp(origin[a] + block.ts[k] * direction[a], 0.0f, 1.0f);
          samples.directions[3 * s + a] = unit[a];
        }
      }
    }
  });
}

}  // namespace aerial_lift
