#include "aerial_lift/field/weighted_samples.h"

#include <tbb/parallel_for.h>

#include "aerial_lift/field/volume_rendering.h"

namespace aerial_lift {

void weightedSamples(const RadianceField& field, const OccupancyGrid& occupancy, const SceneBox& box,
                     const MarchingConfig& marching, const std::vector<Ray>& rays, float min_weight,
                     WeightedSamples& out) {
  RaySamples samples;
  marchRays(rays, box, occupancy, marching, false, 0, samples);
  RadianceField::Geometry geometry;
  field.evaluateGeometry(samples.positions.data(), samples.size(), geometry, nullptr);
  const std::size_t n = rays.size();
  std::vector<float> weights(samples.size(), 0.0f);
  out.opacity.assign(n, 0.0f);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t r) {
    const std::uint32_t begin = samples.ray_begin[r];
    const std::size_t count = samples.ray_begin[r + 1] - begin;
    const float remaining =
        renderingWeights(count, geometry.sigma.data() + begin, samples.delta.data() + begin, weights.data() + begin);
    out.opacity[r] = 1.0f - remaining;
  });
  out.ray_begin.assign(n + 1, 0);
  std::vector<std::uint32_t> kept;
  for (std::size_t r = 0; r < n; ++r) {
    for (std::uint32_t s = samples.ray_begin[r]; s < samples.ray_begin[r + 1]; ++s)
      if (weights[s] > min_weight) kept.push_back(s);
    out.ray_begin[r + 1] = static_cast<std::uint32_t>(kept.size());
  }
  out.positions.resize(3 * kept.size());
  out.weights.resize(kept.size());
  out.t.resize(kept.size());
  out.directions.resize(3 * kept.size());
  out.geometry.resize(geometry.features.rows(), static_cast<Eigen::Index>(kept.size()));
  tbb::parallel_for(std::size_t(0), kept.size(), [&](std::size_t k) {
    const std::uint32_t s = kept[k];
    for (int a = 0; a < 3; ++a) {
      out.positions[3 * k + a] = samples.positions[3 * s + a];
      out.directions[3 * k + a] = samples.directions[3 * s + a];
    }
    out.weights[k] = weights[s];
    out.t[k] = samples.t[s];
    out.geometry.col(static_cast<Eigen::Index>(k)) = geometry.features.col(s);
  });
}

Eigen::VectorXf compositeAlongRay(const WeightedSamples& samples, const Eigen::MatrixXf& per_sample, std::size_t ray) {
  Eigen::VectorXf composite = Eigen::VectorXf::Zero(per_sample.rows());
  for (std::uint32_t s = samples.ray_begin[ray]; s < samples.ray_begin[ray + 1]; ++s)
    composite += samples.weights[s] * per_sample.col(s);
  return composite;
}

Eigen::Vector3f surfacePoint(const WeightedSamples& samples, std::size_t ray) {
  Eigen::Vector3f surface = Eigen::Vector3f::Zero();
  float weight_sum = 0.0f;
  for (std::uint32_t s = samples.ray_begin[ray]; s < samples.ray_begin[ray + 1]; ++s) {
    surface += samples.weights[s] * Eigen::Map<const Eigen::Vector3f>(&samples.positions[3 * s]);
    weight_sum += samples.weights[s];
  }
  return surface / weight_sum;
}

}  // namespace aerial_lift
