#pragma once
// Where along each ray the field is evaluated: steps that grow with distance (cone tracing, as
// instant-ngp), empty occupancy cells skipped, and — where the ray has an MVS depth — fine steps
// within ±depth_band metres of it and coarse steps elsewhere, so that most samples fall near the
// surface (the paper's MVS-guided sampling).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "aerial_lift/field/occupancy_grid.h"
#include "aerial_lift/field/scene_box.h"

namespace aerial_lift {

struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();     // ENU metres
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // ENU, unit length
  float t_near = 0.0f, t_far = 0.0f;  // the part inside the box, metres
  // Where the surface is expected, as a distance along the ray (MVS depth, or the guide interpolated
  // from the SfM points): the marcher samples densely around it; 0 = no guide.
  float guide_t = 0.0f;
  float cone = 0.0f;                  // angular size of the pixel, radians
};

struct MarchingConfig {
  float min_step = 0.25f;     // metres
  float max_step = 4.0f;      // metres
  float coarse_factor = 4.0f;  // step multiplier outside the MVS depth band
  float depth_band = 5.0f;    // metres each side of the MVS depth
  int max_samples_per_ray = 256;
};

// The samples of a batch of rays, ray after ray.
struct RaySamples {
  std::vector<std::uint32_t> ray_begin;  // rays + 1 entries: samples of ray r are [begin[r], begin[r+1])
  std::vector<float> t;                  // metres along the ray
  std::vector<float> delta;              // step length, metres
  std::vector<float> positions;          // normalised box coordinates, 3 per sample
  std::vector<float> directions;         // ray direction of each sample (ENU unit), 3 per sample

  std::size_t rayCount() const { return ray_begin.empty() ? 0 : ray_begin.size() - 1; }
  std::size_t size() const { return t.size(); }
};

// Clips the ray to the box (sets t_near/t_far); false when it misses.
bool clipRay(const SceneBox& box, Ray& ray);

// Samples every ray (in parallel). With `jitter`, the first step of each ray is offset by a random
// fraction (training); without, by half a step (rendering).
void marchRays(const std::vector<Ray>& rays, const SceneBox& box, const OccupancyGrid& grid,
               const MarchingConfig& config, bool jitter, std::uint64_t seed, RaySamples& samples);

}  // namespace aerial_lift
