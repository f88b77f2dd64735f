#include "aerial_lift/field/geometry_trainer.h"

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aerial_lift/field/column_blocks.h"
#include "aerial_lift/field/volume_rendering.h"

namespace aerial_lift {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

template <typename T>
void gatherRows(const std::vector<T>& from, int width, const std::vector<std::uint32_t>& rows, std::vector<T>& to) {
  to.resize(rows.size() * width);
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (int j = 0; j < width; ++j) to[k * width + j] = from[std::size_t(rows[k]) * width + j];
}

constexpr std::size_t kSeedPoints = 400000;

}  // namespace

nlohmann::json GeometryTrainingConfig::toJson() const {
  return {{"iterations", iterations},
          {"samples_per_batch", samples_per_batch},
          {"max_rays_per_batch", max_rays_per_batch},
          {"learning_rate", learning_rate},
          {"final_learning_rate", final_learning_rate},
          {"depth_prior", depth_prior},
          {"depth_weight", depth_weight},
          {"occupancy", {{"resolution", occupancy.resolution}, {"decay", occupancy.decay},
                         {"threshold", occupancy.threshold}, {"update_interval", occupancy.update_interval},
                         {"warmup_iterations", occupancy.warmup_iterations}}},
          {"marching", {{"min_step", marching.min_step}, {"max_step", marching.max_step},
                        {"coarse_factor", marching.coarse_factor}, {"depth_band", marching.depth_band},
                        {"max_samples_per_ray", marching.max_samples_per_ray}}}};
}

GeometryTrainingConfig GeometryTrainingConfig::fromJson(const nlohmann::json& json) {
  GeometryTrainingConfig c;
  c.iterations = json.value("iterations", c.iterations);
  c.samples_per_batch = json.value("samples_per_batch", c.samples_per_batch);
  c.max_rays_per_batch = json.value("max_rays_per_batch", c.max_rays_per_batch);
  c.learning_rate = json.value("learning_rate", c.learning_rate);
  c.final_learning_rate = json.value("final_learning_rate", c.final_learning_rate);
  c.depth_prior = json.value("depth_prior", c.depth_prior);
  c.depth_weight = json.value("depth_weight", c.depth_weight);
  if (json.contains("occupancy")) {
    const auto& o = json["occupancy"];
    c.occupancy.resolution = o.value("resolution", c.occupancy.resolution);
    c.occupancy.decay = o.value("decay", c.occupancy.decay);
    c.occupancy.threshold = o.value("threshold", c.occupancy.threshold);
    c.occupancy.update_interval = o.value("update_interval", c.occupancy.update_interval);
    c.occupancy.warmup_iterations = o.value("warmup_iterations", c.occupancy.warmup_iterations);
  }
  if (json.contains("marching")) {
    const auto& m = json["marching"];
    c.marching.min_step = m.value("min_step", c.marching.min_step);
    c.marching.max_step = m.value("max_step", c.marching.max_step);
    c.marching.coarse_factor = m.value("coarse_factor", c.marching.coarse_factor);
    c.marching.depth_band = m.value("depth_band", c.marching.depth_band);
    c.marching.max_samples_per_ray = m.value("max_samples_per_ray", c.marching.max_samples_per_ray);
  }
  return c;
}

GeometryTrainer::GeometryTrainer(const TrainingPixels& pixels, const SceneBox& box, RadianceField& field,
                                 OccupancyGrid& occupancy, const GeometryTrainingConfig& config, std::uint64_t seed)
    : pixels_(pixels),
      box_(box),
      field_(field),
      config_(config),
      occupancy_(occupancy),
      grid_adam_({}, field.grid().parameterCount()),
      density_adam_({}, field.densityNetwork().parameterCount()),
      colour_adam_({}, field.colourNetwork().parameterCount()),
      background_adam_({}, 3),
      appearance_adam_({}, field.appearanceCodes().size()),
      grid_gradient_(field.grid().makeGradient()),
      density_gradient_(field.densityNetwork().parameterCount(), 0.0f),
      colour_gradient_(field.colourNetwork().parameterCount(), 0.0f),
      background_gradient_(3, 0.0f),
      appearance_gradient_(field.appearanceCodes().size(), 0.0f),
      random_(seed) {
  seedOccupancy();
}

void GeometryTrainer::seedOccupancy() {
  if (!config_.depth_prior || !pixels_.hasDenseDepth()) {
    occupancy_.markAllOccupied();
    return;
  }
  // Cells around the MVS surface start occupied; the rest must be found by the field itself (the few
  // points of sparse depth would leave most of the surface out: then every cell starts occupied).
  std::vector<Eigen::Vector3f> points;
  const std::size_t stride = std::max<std::size_t>(1, pixels_.size() / kSeedPoints);
  for (std::size_t k = 0; k < pixels_.size(); k += stride) {
    const auto& pixel = pixels_[k];
    if (pixel.depth_z <= 0) continue;
    const Ray ray = pixels_.ray(pixel, box_);
    points.push_back(box_.normalize(ray.origin + ray.direction * ray.guide_t));
  }
  occupancy_.seed(points, box_.extent(), 0.5 * config_.marching.depth_band);
}

float GeometryTrainer::learningRate() const {
  const double progress = std::min(1.0, double(iteration_) / std::max(1, config_.iterations));
  return static_cast<float>(config_.learning_rate *
                            std::pow(config_.final_learning_rate / config_.learning_rate, progress));
}

StepStatistics GeometryTrainer::step() {
  StepStatistics stats;
  auto start = Clock::now();

  // Rays and samples.
  const std::size_t ray_count = std::clamp<std::size_t>(
      static_cast<std::size_t>(config_.samples_per_batch / std::max(1.0, samples_per_ray_)), 256,
      config_.max_rays_per_batch);
  std::vector<std::uint32_t> chosen;
  pixels_.sample(ray_count, random_, chosen);
  std::vector<Ray> rays(ray_count);
  for (std::size_t r = 0; r < ray_count; ++r) {
    rays[r] = pixels_.ray(pixels_[chosen[r]], box_);
    if (!config_.depth_prior) rays[r].guide_t = 0.0f;
  }
  RaySamples samples;
  marchRays(rays, box_, occupancy_, config_.marching, true, random_(), samples);
  stats.rays = ray_count;
  stats.samples = samples.size();
  samples_per_ray_ = 0.9 * samples_per_ray_ + 0.1 * std::max(1.0, double(samples.size()) / ray_count);
  stats.march_seconds = secondsSince(start);

  // Geometry of every sample, then only the samples before each ray terminates go on.
  start = Clock::now();
  RadianceField::Geometry all;
  Mlp::Cache all_cache;
  field_.evaluateGeometry(samples.positions.data(), samples.size(), all, &all_cache);
  std::vector<std::uint32_t> live;
  std::vector<std::uint32_t> live_begin(ray_count + 1, 0);
  live.reserve(samples.size());
  for (std::size_t r = 0; r < ray_count; ++r) {
    const std::uint32_t begin = samples.ray_begin[r];
    const std::size_t count = liveSampleCount(samples.ray_begin[r + 1] - begin, all.sigma.data() + begin,
                                              samples.delta.data() + begin);
    for (std::size_t k = 0; k < count; ++k) live.push_back(begin + static_cast<std::uint32_t>(k));
    live_begin[r + 1] = static_cast<std::uint32_t>(live.size());
  }
  stats.live_samples = live.size();
  Eigen::MatrixXf encoded, features;
  Mlp::Cache density_cache;
  std::vector<float> positions, directions, t, delta, sigma;
  if (live.size() == samples.size()) {  // nothing terminated early: keep everything as it is
    encoded.swap(all.encoded);
    features.swap(all.features);
    density_cache.hidden.swap(all_cache.hidden);
    positions.swap(samples.positions);
    directions.swap(samples.directions);
    t.swap(samples.t);
    delta.swap(samples.delta);
    sigma.swap(all.sigma);
  } else {
    density_cache.hidden.resize(1);
    gatherColumns(all.encoded, live, encoded);
    gatherColumns(all.features, live, features);
    gatherColumns(all_cache.hidden[0], live, density_cache.hidden[0]);
    gatherRows(samples.positions, 3, live, positions);
    gatherRows(samples.directions, 3, live, directions);
    gatherRows(samples.t, 1, live, t);
    gatherRows(samples.delta, 1, live, delta);
    gatherRows(all.sigma, 1, live, sigma);
  }

  // Each live sample takes the appearance code of its ray's photo.
  const int appearance_dims = field_.config().appearance_dims;
  Eigen::MatrixXf appearance(appearance_dims, appearance_dims > 0 ? static_cast<Eigen::Index>(live.size()) : 0);
  if (appearance_dims > 0)
    for (std::size_t r = 0; r < ray_count; ++r) {
      const Eigen::VectorXf code = field_.appearanceCode(static_cast<int>(pixels_[chosen[r]].view));
      for (std::uint32_t k = live_begin[r]; k < live_begin[r + 1]; ++k) appearance.col(k) = code;
    }
  Eigen::MatrixXf colour_input, rgb;
  Mlp::Cache colour_cache;
  field_.evaluateColour(features, directions.data(), appearance, colour_input, rgb, &colour_cache);
  stats.forward_seconds = secondsSince(start);

  // Render, loss and its gradient per ray.
  start = Clock::now();
  const std::size_t live_count = live.size();
  std::vector<float> d_sigma(live_count, 0.0f);
  Eigen::MatrixXf d_rgb = Eigen::MatrixXf::Zero(3, static_cast<Eigen::Index>(live_count));
  const Eigen::Vector3f background = field_.backgroundColour();
  const float depth_scale = static_cast<float>(0.5 * box_.longestSide());
  const float inverse_rays = 1.0f / ray_count;
  struct Sums {
    double loss = 0, mse = 0;
    Eigen::Vector3f d_background = Eigen::Vector3f::Zero();
  };
  tbb::combinable<Sums> sums;
  tbb::parallel_for(std::size_t(0), ray_count, [&](std::size_t r) {
    const std::uint32_t begin = live_begin[r];
    const std::size_t count = live_begin[r + 1] - begin;
    const auto& pixel = pixels_[chosen[r]];
    const Eigen::Vector3f target(pixel.rgb[0] / 255.0f, pixel.rgb[1] / 255.0f, pixel.rgb[2] / 255.0f);
    const float t_far = rays[r].t_far;
    const RenderedRay out = renderRay(count, sigma.data() + begin, rgb.data() + 3 * begin, t.data() + begin,
                                      delta.data() + begin, background, t_far);
    const Eigen::Vector3f error = out.rgb - target;
    Sums& s = sums.local();
    const float mse = error.squaredNorm() / 3.0f;
    s.mse += mse;
    s.loss += mse;
    const Eigen::Vector3f d_colour = (2.0f / 3.0f) * inverse_rays * error;
    float d_depth = 0.0f;
    const float prior_t = pixels_.priorT(pixel);
    if (config_.depth_prior && prior_t > 0) {
      const float weight = config_.depth_weight * pixel.depth_weight;
      const float e = (out.depth - prior_t) / depth_scale;
      s.loss += weight * e * e;
      d_depth = 2.0f * weight * e / depth_scale * inverse_rays;
    }
    s.d_background += renderRayBackward(count, sigma.data() + begin, rgb.data() + 3 * begin, t.data() + begin,
                                        delta.data() + begin, out, d_colour, d_depth, d_sigma.data() + begin,
                                        d_rgb.data() + 3 * begin);
  });
  Sums total;
  sums.combine_each([&](const Sums& s) {
    total.loss += s.loss;
    total.mse += s.mse;
    total.d_background += s.d_background;
  });
  stats.loss = static_cast<float>(total.loss / ray_count);
  stats.colour_mse = static_cast<float>(total.mse / ray_count);

  // Back through the sigmoid, the colour network, the density activation, the density network
  // and the grid.
  const auto live_columns = static_cast<Eigen::Index>(live_count);
  const int geometry_features = field_.config().geometry_features;
  Eigen::MatrixXf d_logits(3, live_columns), d_colour_input, d_encoded, d_features(geometry_features, live_columns);
  forEachColumnBlock(live_columns, kColumnBlock, [&](Eigen::Index begin, Eigen::Index count) {
    const auto y = rgb.middleCols(begin, count).array();
    d_logits.middleCols(begin, count) = (d_rgb.middleCols(begin, count).array() * y * (1.0f - y)).matrix();
  });
  field_.colourNetwork().backward(colour_input, colour_cache, d_logits, colour_gradient_, &d_colour_input);
  if (appearance_dims > 0)
    for (std::size_t r = 0; r < ray_count; ++r) {
      if (static_cast<int>(pixels_[chosen[r]].view) >= field_.config().appearance_images) continue;
      float* code_gradient = appearance_gradient_.data() + std::size_t(pixels_[chosen[r]].view) * appearance_dims;
      for (std::uint32_t k = live_begin[r]; k < live_begin[r + 1]; ++k)
        for (int j = 0; j < appearance_dims; ++j) code_gradient[j] += d_colour_input(field_.appearanceInputRow() + j, k);
    }
  // The geometry features' rows of the colour input's gradient, plus the density's through
  // trunc_exp: d(sigma)/d(raw) = sigma (the clamped exponential), as instant-ngp.
  forEachColumnBlock(live_columns, kColumnBlock, [&](Eigen::Index begin, Eigen::Index count) {
    d_features.middleCols(begin, count) = d_colour_input.block(0, begin, geometry_features, count);
    for (Eigen::Index k = begin; k < begin + count; ++k) d_features(0, k) += d_sigma[k] * sigma[k];
  });
  field_.densityNetwork().backward(encoded, density_cache, d_features, density_gradient_, &d_encoded);
  field_.grid().backward(positions.data(), live_count, d_encoded.data(), grid_gradient_);
  for (int k = 0; k < 3; ++k) background_gradient_[k] = total.d_background[k];
  stats.backward_seconds = secondsSince(start);

  start = Clock::now();
  const float lr = learningRate();
  grid_adam_.step(field_.grid().parameters(), grid_gradient_, lr);
  density_adam_.step(field_.densityNetwork().parameters(), density_gradient_, lr);
  colour_adam_.step(field_.colourNetwork().parameters(), colour_gradient_, lr);
  background_adam_.step(field_.background(), background_gradient_, lr);
  if (appearance_dims > 0) {
    appearance_adam_.step(field_.appearanceCodes(), appearance_gradient_, lr);
    std::fill(appearance_gradient_.begin(), appearance_gradient_.end(), 0.0f);
  }
  std::fill(density_gradient_.begin(), density_gradient_.end(), 0.0f);
  std::fill(colour_gradient_.begin(), colour_gradient_.end(), 0.0f);
  ++iteration_;
  occupancy_.maybeUpdate(iteration_,
                         [&](const std::vector<float>& p, std::vector<float>& d) { field_.evaluateDensity(p, d); },
                         random_);
  stats.optimiser_seconds = secondsSince(start);
  return stats;
}

void GeometryTrainer::save(Checkpoint& checkpoint) const {
  checkpoint.put("field.grid", field_.grid().parameters());
  checkpoint.put("field.density", field_.densityNetwork().parameters());
  checkpoint.put("field.colour", field_.colourNetwork().parameters());
  checkpoint.put("field.background", field_.background());
  checkpoint.put("field.appearance", field_.appearanceCodes());
  auto adam = [&](const std::string& name, const Adam& optimiser) {
    checkpoint.put(name + ".m", optimiser.firstMoment());
    checkpoint.put(name + ".v", optimiser.secondMoment());
    checkpoint.meta()["adam_steps"][name] = optimiser.steps();
  };
  adam("adam.grid", grid_adam_);
  adam("adam.density", density_adam_);
  adam("adam.colour", colour_adam_);
  adam("adam.background", background_adam_);
  adam("adam.appearance", appearance_adam_);
  checkpoint.put("occupancy", occupancy_.densities());
  checkpoint.meta()["iteration"] = iteration_;
  checkpoint.meta()["samples_per_ray"] = samples_per_ray_;
  std::ostringstream state;
  state << random_;
  checkpoint.meta()["random"] = state.str();
}

void GeometryTrainer::restore(const Checkpoint& checkpoint) {
  checkpoint.get("field.grid", field_.grid().parameters());
  checkpoint.get("field.density", field_.densityNetwork().parameters());
  checkpoint.get("field.colour", field_.colourNetwork().parameters());
  checkpoint.get("field.background", field_.background());
  if (!field_.appearanceCodes().empty()) checkpoint.get("field.appearance", field_.appearanceCodes());
  auto adam = [&](const std::string& name, Adam& optimiser) {
    checkpoint.get(name + ".m", optimiser.firstMoment());
    checkpoint.get(name + ".v", optimiser.secondMoment());
    optimiser.setSteps(checkpoint.meta().at("adam_steps").at(name).get<std::uint64_t>());
  };
  adam("adam.grid", grid_adam_);
  adam("adam.density", density_adam_);
  adam("adam.colour", colour_adam_);
  adam("adam.background", background_adam_);
  if (!field_.appearanceCodes().empty()) adam("adam.appearance", appearance_adam_);
  checkpoint.get("occupancy", occupancy_.densities());
  occupancy_.rebuildBits();
  iteration_ = checkpoint.meta().at("iteration").get<int>();
  samples_per_ray_ = checkpoint.meta().value("samples_per_ray", samples_per_ray_);
  std::istringstream state(checkpoint.meta().at("random").get<std::string>());
  state >> random_;
}

}  // namespace aerial_lift
