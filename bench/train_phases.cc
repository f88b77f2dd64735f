#include "aerial_lift/bench/train_phases.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "aerial_lift/field/adam.h"
#include "aerial_lift/field/geometry_trainer.h"
#include "aerial_lift/field/radiance_field.h"
#include "aerial_lift/field/ray_marcher.h"
#include "aerial_lift/field/training_pixels.h"
#include "aerial_lift/field/volume_rendering.h"

namespace aerial_lift {
namespace {

// Mean seconds of `repeats` calls of `body`.
template <typename Body>
double timed(int repeats, const Body& body) {
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < repeats; ++k) body();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
}

}  // namespace

nlohmann::json timeGeometryPhases(const TrainingPixels& pixels, const SceneBox& box, RadianceField& field,
                                  const OccupancyGrid& occupancy, const GeometryTrainingConfig& config, int repeats) {
  std::mt19937_64 random(7);
  std::vector<std::uint32_t> chosen;
  std::vector<Ray> rays;
  RaySamples samples;
  // As many rays as the trainer takes for its samples per batch at the field's current samples per ray.
  std::size_t ray_count = 4096;
  const double sampling = timed(repeats, [&] {
    pixels.sample(ray_count, random, chosen);
    rays.resize(ray_count);
    for (std::size_t r = 0; r < ray_count; ++r) rays[r] = pixels.ray(pixels[chosen[r]], box);
    marchRays(rays, box, occupancy, config.marching, true, random(), samples);
    ray_count = std::clamp<std::size_t>(config.samples_per_batch * ray_count / std::max<std::size_t>(1, samples.size()),
                                        256, config.max_rays_per_batch);
  });
  const std::size_t n = samples.size();
  RadianceField::Geometry geometry;
  geometry.encoded.resize(field.grid().outputDims(), static_cast<Eigen::Index>(n));
  const double encoding_forward = timed(repeats, [&] { field.grid().forward(samples.positions.data(), n, geometry.encoded.data()); });
  Mlp::Cache density_cache, colour_cache;
  Eigen::MatrixXf colour_input, rgb;
  const Eigen::MatrixXf code = field.appearanceCode(-1);  // with appearance codes, the mean for every sample
  const double mlp_forward = timed(repeats, [&] {
    field.densityNetwork().forward(geometry.encoded, geometry.features, &density_cache);
    geometry.sigma.resize(n);
    for (std::size_t i = 0; i < n; ++i) geometry.sigma[i] = field.density(geometry.features(0, static_cast<Eigen::Index>(i)));
    field.evaluateColour(geometry.features, samples.directions.data(), code, colour_input, rgb, &colour_cache);
  });
  std::vector<float> d_sigma(n);
  Eigen::MatrixXf d_rgb(3, static_cast<Eigen::Index>(n));
  const float inverse_rays = 1.0f / static_cast<float>(samples.rayCount());
  const double compositing = timed(repeats, [&] {
    tbb::parallel_for(std::size_t(0), samples.rayCount(), [&](std::size_t r) {
      const std::uint32_t begin = samples.ray_begin[r];
      const std::size_t count = samples.ray_begin[r + 1] - begin;
      const auto& pixel = pixels[chosen[r]];
      const RenderedRay out = renderRay(count, geometry.sigma.data() + begin, rgb.data() + 3 * begin, samples.t.data() + begin,
                                        samples.delta.data() + begin, field.backgroundColour(), rays[r].t_far);
      const Eigen::Vector3f target(pixel.rgb[0] / 255.0f, pixel.rgb[1] / 255.0f, pixel.rgb[2] / 255.0f);
      renderRayBackward(count, geometry.sigma.data() + begin, rgb.data() + 3 * begin, samples.t.data() + begin,
                        samples.delta.data() + begin, out, (2.0f / 3.0f) * inverse_rays * (out.rgb - target), 0.0f,
                        d_sigma.data() + begin, d_rgb.data() + 3 * begin);
    });
  });
  std::vector<float> density_gradient(field.densityNetwork().parameterCount()), colour_gradient(field.colourNetwork().parameterCount());
  Eigen::MatrixXf d_colour_input, d_encoded;
  const double mlp_backward = timed(repeats, [&] {
    const Eigen::MatrixXf d_logits = (d_rgb.array() * rgb.array() * (1.0f - rgb.array())).matrix();
    field.colourNetwork().backward(colour_input, colour_cache, d_logits, colour_gradient, &d_colour_input);
    Eigen::MatrixXf d_features = d_colour_input.topRows(field.config().geometry_features);
    for (std::size_t k = 0; k < n; ++k) d_features(0, static_cast<Eigen::Index>(k)) += d_sigma[k] * geometry.sigma[k];
    field.densityNetwork().backward(geometry.encoded, density_cache, d_features, density_gradient, &d_encoded);
  });
  // The grid's gradient is consumed by Adam: each repeat scatters, then steps (timed apart).
  SparseGridGradient gradient = field.grid().makeGradient();
  Adam grid_adam({}, field.grid().parameterCount()), density_adam({}, density_gradient.size()), colour_adam({}, colour_gradient.size());
  double encoding_backward = 0, adam = 0;
  for (int k = 0; k < repeats; ++k) {
    encoding_backward += timed(1, [&] { field.grid().backward(samples.positions.data(), n, d_encoded.data(), gradient); });
    adam += timed(1, [&] {
      grid_adam.step(field.grid().parameters(), gradient, 1e-6f);
      density_adam.step(field.densityNetwork().parameters(), density_gradient, 1e-6f);
      colour_adam.step(field.colourNetwork().parameters(), colour_gradient, 1e-6f);
    });
  }
  encoding_backward /= repeats;
  adam /= repeats;
  const double step = sampling + encoding_forward + mlp_forward + compositing + mlp_backward + encoding_backward + adam;
  return {{"samples", n},
          {"rays", samples.rayCount()},
          {"repeats", repeats},
          {"samples_per_second", n / step},
          {"seconds",
           {{"sampling", sampling},
            {"encoding_forward", encoding_forward},
            {"mlp_forward", mlp_forward},
            {"compositing", compositing},
            {"mlp_backward", mlp_backward},
            {"encoding_backward", encoding_backward},
            {"adam", adam}}}};
}

}  // namespace aerial_lift
