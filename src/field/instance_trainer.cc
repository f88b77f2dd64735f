#include "aerial_lift/field/instance_trainer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/assignment_loss.h"
#include "aerial_lift/field/column_blocks.h"
#include "aerial_lift/field/weighted_samples.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

std::string instanceMethodName(InstanceMethod method) {
  return method == InstanceMethod::Contrastive ? "contrastive" : "assignment";
}

InstanceMethod instanceMethodFromName(const std::string& name) {
  if (name == "contrastive") return InstanceMethod::Contrastive;
  if (name == "assignment" || name == "linear-assignment") return InstanceMethod::LinearAssignment;
  throw Error("unknown instance method \"" + name + "\" (use contrastive or assignment)");
}

Eigen::VectorXf comparableInstanceOutput(InstanceMethod method, const float* output, int outputs) {
  const Eigen::Map<const Eigen::VectorXf> value(output, outputs);
  if (method == InstanceMethod::Contrastive) return value;
  const Eigen::VectorXf e = (value.array() - value.maxCoeff()).exp();
  return e / e.sum();
}

nlohmann::json InstanceTrainingConfig::toJson() const {
  return {{"method", instanceMethodName(method)},
          {"iterations", iterations},
          {"views_per_batch", views_per_batch},
          {"pixels_per_view", pixels_per_view},
          {"learning_rate", learning_rate},
          {"final_learning_rate", final_learning_rate},
          {"slow_momentum", slow_momentum},
          {"temperature", contrastive.temperature},
          {"concentration_weight", contrastive.concentration_weight}};
}

InstanceTrainingConfig InstanceTrainingConfig::fromJson(const nlohmann::json& json,
                                                        const InstanceTrainingConfig& defaults) {
  InstanceTrainingConfig c = defaults;
  if (json.contains("method")) c.method = instanceMethodFromName(json["method"].get<std::string>());
  c.iterations = json.value("iterations", c.iterations);
  c.views_per_batch = json.value("views_per_batch", c.views_per_batch);
  c.pixels_per_view = json.value("pixels_per_view", c.pixels_per_view);
  c.learning_rate = json.value("learning_rate", c.learning_rate);
  c.final_learning_rate = json.value("final_learning_rate", c.final_learning_rate);
  c.slow_momentum = json.value("slow_momentum", c.slow_momentum);
  c.contrastive.temperature = json.value("temperature", c.contrastive.temperature);
  c.contrastive.concentration_weight = json.value("concentration_weight", c.contrastive.concentration_weight);
  return c;
}

InstanceTrainer::InstanceTrainer(const InstanceLabels& labels, const SceneBox& box, const RadianceField& geometry,
                                 const OccupancyGrid& occupancy, const MarchingConfig& marching, LabelField& head,
                                 LabelField* slow_head, const InstanceTrainingConfig& config, std::uint64_t seed)
    : box_(box),
      geometry_(geometry),
      occupancy_(occupancy),
      marching_(marching),
      head_(head),
      slow_head_(slow_head),
      config_(config),
      optimizer_(head),
      views_(labels.views),
      consistent_(labels.consistent_across_views),
      random_(seed) {
  if (config.method == InstanceMethod::Contrastive && !slow_head)
    throw Error("the contrastive method needs a slow head");
  for (std::size_t v = 0; v < views_.size(); ++v) {
    view_rays_.push_back(&ray_cache_.get(*views_[v]->camera));
    std::vector<LabelledPixel> pixels;
    const cv::Mat1i& ids = labels.ids[v];
    for (int r = 0; r < ids.rows; ++r)
      for (int c = 0; c < ids.cols; ++c)
        if (ids(r, c) > 0)
          pixels.push_back({static_cast<std::uint32_t>(r * ids.cols + c), static_cast<std::uint32_t>(ids(r, c))});
    if (!pixels.empty()) usable_views_.push_back(v);
    pixels_.push_back(std::move(pixels));
  }
  if (usable_views_.empty()) throw Error("no building pixels with instance labels to train the instance field on");
  if (slow_head_) slow_head_->network().parameters() = head_.network().parameters();
  if (slow_head_) slow_head_->grid().parameters() = head_.grid().parameters();
}

LabelStepStatistics InstanceTrainer::step() {
  // A few views, many pixels of each: segment ids are compared within a view (or the whole batch).
  std::vector<std::size_t> batch_views;
  std::uniform_int_distribution<std::size_t> any_view(0, usable_views_.size() - 1);
  for (int k = 0; k < config_.views_per_batch; ++k) batch_views.push_back(usable_views_[any_view(random_)]);
  std::vector<Ray> rays;
  std::vector<std::uint32_t> segments;
  std::vector<std::size_t> group_begin{0};
  for (std::size_t v : batch_views) {
    const auto& pixels = pixels_[v];
    std::uniform_int_distribution<std::size_t> any(0, pixels.size() - 1);
    for (int k = 0; k < config_.pixels_per_view; ++k) {
      const LabelledPixel& p = pixels[any(random_)];
      rays.push_back(pixelRay(*views_[v], *view_rays_[v], static_cast<int>(p.pixel), box_));
      segments.push_back(p.segment);
    }
    group_begin.push_back(rays.size());
  }
  // Local ids are compared within their view only; consistent ids across the whole batch.
  if (consistent_) group_begin = {0, rays.size()};

  WeightedSamples samples;
  weightedSamples(geometry_, occupancy_, box_, marching_, rays, kMinimumSampleWeight, samples);
  Eigen::MatrixXf input, outputs;
  Mlp::Cache cache;
  head_.forward(samples.positions.data(), samples.geometry, input, outputs, &cache);
  const int dims = head_.outputs();
  const std::size_t n = rays.size();
  const auto ray_count = static_cast<Eigen::Index>(n);
  auto render = [&](const Eigen::MatrixXf& per_sample) {
    Eigen::MatrixXf rendered(dims, ray_count);
    forEachColumnBlock(ray_count, kColumnBlock, [&](Eigen::Index begin, Eigen::Index count) {
      for (Eigen::Index r = begin; r < begin + count; ++r)
        rendered.col(r) = compositeAlongRay(samples, per_sample, static_cast<std::size_t>(r));
    });
    return rendered;
  };
  const Eigen::MatrixXf rendered = render(outputs);
  Eigen::MatrixXf d_rendered = Eigen::MatrixXf::Zero(dims, static_cast<Eigen::Index>(n));
  Eigen::MatrixXf slow_rendered;
  if (config_.method == InstanceMethod::Contrastive) {
    Eigen::MatrixXf slow_input, slow_outputs;
    slow_head_->forward(samples.positions.data(), samples.geometry, slow_input, slow_outputs, nullptr);
    slow_rendered = render(slow_outputs);
  }
  double loss = 0.0;
  const float scale = 1.0f / static_cast<float>(n);
  for (std::size_t g = 0; g + 1 < group_begin.size(); ++g) {
    const Eigen::Index begin = static_cast<Eigen::Index>(group_begin[g]);
    const Eigen::Index count = static_cast<Eigen::Index>(group_begin[g + 1]) - begin;
    const std::vector<std::uint32_t> group_segments(segments.begin() + begin, segments.begin() + begin + count);
    Eigen::MatrixXf group_gradient = Eigen::MatrixXf::Zero(dims, count);
    if (config_.method == InstanceMethod::Contrastive) {
      const ContrastiveLoss l = contrastiveLoss(rendered.middleCols(begin, count), slow_rendered.middleCols(begin, count),
                                                group_segments, config_.contrastive, scale, group_gradient);
      loss += l.contrastive + config_.contrastive.concentration_weight * l.concentration;
    } else {
      loss += assignmentLoss(rendered.middleCols(begin, count), group_segments, scale, group_gradient);
    }
    d_rendered.middleCols(begin, count) += group_gradient;
  }
  Eigen::MatrixXf d_outputs(dims, outputs.cols());
  forEachColumnBlock(ray_count, kColumnBlock, [&](Eigen::Index begin, Eigen::Index count) {
    for (Eigen::Index r = begin; r < begin + count; ++r)
      for (std::uint32_t s = samples.ray_begin[r]; s < samples.ray_begin[r + 1]; ++s)
        d_outputs.col(s) = samples.weights[s] * d_rendered.col(r);
  });
  head_.backward(samples.positions.data(), input, cache, d_outputs, optimizer_.networkGradient(),
                 optimizer_.gridGradient());
  optimizer_.step(decayedLearningRate(config_.learning_rate, config_.final_learning_rate, iteration_,
                                      config_.iterations));
  if (slow_head_) {
    const float m = config_.slow_momentum;
    auto ema = [m](std::vector<float>& slow, const std::vector<float>& fast) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slow.size(), 1 << 16), [&](const auto& range) {
        for (std::size_t k = range.begin(); k < range.end(); ++k) slow[k] = m * slow[k] + (1 - m) * fast[k];
      });
    };
    ema(slow_head_->network().parameters(), head_.network().parameters());
    ema(slow_head_->grid().parameters(), head_.grid().parameters());
  }
  ++iteration_;
  LabelStepStatistics stats;
  stats.loss = static_cast<float>(loss * scale);
  stats.rays = n;
  stats.samples = samples.size();
  return stats;
}

void InstanceTrainer::save(Checkpoint& checkpoint) const {
  optimizer_.save(checkpoint, "instance");
  if (slow_head_) {
    checkpoint.put("instance.slow.grid", slow_head_->grid().parameters());
    checkpoint.put("instance.slow.network", slow_head_->network().parameters());
  }
  checkpoint.meta()["iteration"] = iteration_;
  std::ostringstream state;
  state << random_;
  checkpoint.meta()["random"] = state.str();
}

void InstanceTrainer::restore(const Checkpoint& checkpoint) {
  optimizer_.restore(checkpoint, "instance");
  if (slow_head_) {
    checkpoint.get("instance.slow.grid", slow_head_->grid().parameters());
    checkpoint.get("instance.slow.network", slow_head_->network().parameters());
  }
  iteration_ = checkpoint.meta().at("iteration").get<int>();
  std::istringstream state(checkpoint.meta().at("random").get<std::string>());
  state >> random_;
}

}  // namespace aerial_lift
