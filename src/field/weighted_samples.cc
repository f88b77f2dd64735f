#include "aerial_lift/field/weighted_samples.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace aerial_lift {

namespace {

// Rays stop once less than this much light would get past their samples (instant-ngp's inference
// marching): the samples beyond would carry weights below it, under every weight floor used.
constexpr float kTerminationTransmittance = 1e-4f;
// Samples evaluated per ray and round: few first (most rays meet the surface early), more later.
constexpr std::uint32_t kFirstRound = 8, kLargestRound = 64;

}  // namespace

void weightedSamples(const RadianceField& field, const OccupancyGrid& occupancy, const SceneBox& box,
                     const MarchingConfig& marching, const std::vector<Ray>& rays, float min_weight,
                     WeightedSamples& out) {
  RaySamples samples;
  marchRays(rays, box, occupancy, marching, false, 0, samples);
  const std::size_t n = rays.size();
  // The densities are evaluated in rounds, a few samples of every ray still visible at a time.
  std::vector<float> transmittance(n, 1.0f);
  std::vector<std::uint32_t> cursor(samples.ray_begin.begin(), samples.ray_begin.end() - 1);
  std::vector<std::uint32_t> active;
  for (std::uint32_t r = 0; r < n; ++r)
    if (samples.ray_begin[r + 1] > samples.ray_begin[r]) active.push_back(r);
  // Per marched sample: where its features are (round, column) if it is kept, and its weight. Flat
  // arrays rather than a list per ray, which cost as much in the allocator as the marching itself.
  constexpr std::uint16_t kNotKept = 0xFFFF;  // rounds grow to 64 samples: 65 534 rounds reach 4 M per ray
  const std::size_t marched = samples.size();
  std::vector<std::uint16_t> kept_round(marched, kNotKept);
  std::vector<std::uint32_t> kept_column(marched);
  std::vector<float> kept_weight(marched);
  std::vector<Eigen::MatrixXf> round_features;
  for (std::uint32_t round = kFirstRound; !active.empty(); round = std::min(kLargestRound, 2 * round)) {
    std::vector<std::uint32_t> round_begin(active.size() + 1, 0), indices;
    for (std::size_t a = 0; a < active.size(); ++a) {
      const std::uint32_t r = active[a];
      const std::uint32_t end = std::min(samples.ray_begin[r + 1], cursor[r] + round);
      for (std::uint32_t s = cursor[r]; s < end; ++s) indices.push_back(s);
      round_begin[a + 1] = static_cast<std::uint32_t>(indices.size());
    }
    std::vector<float> positions(3 * indices.size());
    for (std::size_t k = 0; k < indices.size(); ++k)
      for (int c = 0; c < 3; ++c) positions[3 * k + c] = samples.positions[3 * indices[k] + c];
    RadianceField::Geometry geometry;
    field.evaluateGeometry(positions.data(), indices.size(), geometry, nullptr);
    const std::size_t this_round = round_features.size();
    tbb::parallel_for(std::size_t(0), active.size(), [&](std::size_t a) {
      const std::uint32_t r = active[a];
      float& t = transmittance[r];
      for (std::uint32_t k = round_begin[a]; k < round_begin[a + 1]; ++k) {
        const std::uint32_t s = indices[k];
        const float alpha = 1.0f - std::exp(-geometry.sigma[k] * samples.delta[s]);
        const float weight = t * alpha;
        t *= 1.0f - alpha;
        if (weight > min_weight) {
          kept_weight[s] = weight;
          kept_column[s] = k;
          kept_round[s] = static_cast<std::uint16_t>(this_round);
        }
      }
      cursor[r] += round_begin[a + 1] - round_begin[a];
    });
    round_features.push_back(std::move(geometry.features));
    std::vector<std::uint32_t> still;
    for (std::uint32_t r : active)
      if (cursor[r] < samples.ray_begin[r + 1] && transmittance[r] >= kTerminationTransmittance) still.push_back(r);
    active.swap(still);
  }

  out.opacity.resize(n);
  out.ray_begin.assign(n + 1, 0);
  for (std::size_t r = 0; r < n; ++r) {
    out.opacity[r] = 1.0f - transmittance[r];
    std::uint32_t kept = 0;
    for (std::uint32_t s = samples.ray_begin[r]; s < cursor[r]; ++s) kept += kept_round[s] != kNotKept;
    out.ray_begin[r + 1] = out.ray_begin[r] + kept;
  }
  const std::size_t total = out.ray_begin[n];
  out.positions.resize(3 * total);
  out.weights.resize(total);
  out.t.resize(total);
  out.directions.resize(3 * total);
  out.geometry.resize(field.config().geometry_features, static_cast<Eigen::Index>(total));
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t r) {
    std::uint32_t k = out.ray_begin[r];
    for (std::uint32_t s = samples.ray_begin[r]; s < cursor[r]; ++s) {
      if (kept_round[s] == kNotKept) continue;
      for (int a = 0; a < 3; ++a) {
        out.positions[3 * k + a] = samples.positions[3 * s + a];
        out.directions[3 * k + a] = samples.directions[3 * s + a];
      }
      out.weights[k] = kept_weight[s];
      out.t[k] = samples.t[s];
      out.geometry.col(static_cast<Eigen::Index>(k)) = round_features[kept_round[s]].col(kept_column[s]);
      ++k;
    }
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
