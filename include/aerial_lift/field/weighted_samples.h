#pragma once
// What the label stages see of the frozen geometry: for each ray, the samples that carry rendering
// weight (w_i above a floor), with their weights, positions and geometry features. Heads are then
// evaluated on these samples only (on the `small` demo's field 15-18 of a ray's 34-50 marched
// samples), which makes the semantic and instance stages cheaper. Densities are evaluated in
// rounds and a ray stops once it is opaque (its transmittance below 1e-4), so the samples hidden
// behind the surface cost nothing.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "aerial_lift/field/occupancy_grid.h"
#include "aerial_lift/field/radiance_field.h"
#include "aerial_lift/field/ray_marcher.h"

namespace aerial_lift {

struct WeightedSamples {
  std::vector<std::uint32_t> ray_begin;  // rays + 1
  std::vector<float> positions;          // 3 per sample, normalised
  std::vector<float> weights;
  std::vector<float> t;                  // metres along the ray
  std::vector<float> directions;         // 3 per sample: its ray's direction (ENU unit)
  Eigen::MatrixXf geometry;              // geometry features, one column per sample
  std::vector<float> opacity;            // per ray, sum of all weights (before the floor)

  std::size_t rayCount() const { return ray_begin.empty() ? 0 : ray_begin.size() - 1; }
  std::size_t size() const { return weights.size(); }
};

constexpr float kMinimumSampleWeight = 1e-3f;

void weightedSamples(const RadianceField& field, const OccupancyGrid& occupancy, const SceneBox& box,
                     const MarchingConfig& marching, const std::vector<Ray>& rays, float min_weight,
                     WeightedSamples& out);

// A per-sample output (one column per sample) composited along ray `ray`: the sum of w_i * output_i.
Eigen::VectorXf compositeAlongRay(const WeightedSamples& samples, const Eigen::MatrixXf& per_sample, std::size_t ray);

// Where ray `ray` meets the surface: its samples' normalised positions averaged by weight (the ray
// must have samples).
Eigen::Vector3f surfacePoint(const WeightedSamples& samples, std::size_t ray);

}  // namespace aerial_lift
