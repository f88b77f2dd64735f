#include "aerial_lift/field/semantic_trainer.h"

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/weighted_samples.h"

namespace aerial_lift {

nlohmann::json LabelTrainingConfig::toJson() const {
  return {{"iterations", iterations},
          {"rays_per_batch", rays_per_batch},
          {"learning_rate", learning_rate},
          {"final_learning_rate", final_learning_rate}};
}

LabelTrainingConfig LabelTrainingConfig::fromJson(const nlohmann::json& json, const LabelTrainingConfig& defaults) {
  LabelTrainingConfig c = defaults;
  c.iterations = json.value("iterations", c.iterations);
  c.rays_per_batch = json.value("rays_per_batch", c.rays_per_batch);
  c.learning_rate = json.value("learning_rate", c.learning_rate);
  c.final_learning_rate = json.value("final_learning_rate", c.final_learning_rate);
  return c;
}

SemanticTrainer::SemanticTrainer(const TrainingPixels& pixels, const SceneBox& box, const RadianceField& geometry,
                                 const OccupancyGrid& occupancy, const MarchingConfig& marching, LabelField& head,
                                 const LabelTrainingConfig& config, std::uint64_t seed)
    : pixels_(pixels),
      box_(box),
      geometry_(geometry),
      occupancy_(occupancy),
      marching_(marching),
      head_(head),
      config_(config),
      optimizer_(head),
      random_(seed) {
  for (std::size_t k = 0; k < pixels.size(); ++k)
    if (pixels[k].label != 0 && pixels[k].label < head.outputs()) labelled_.push_back(static_cast<std::uint32_t>(k));
  if (labelled_.empty()) throw Error("no labelled pixels to train the semantic field on");
}

LabelStepStatistics SemanticTrainer::step() {
  LabelStepStatistics stats;
  const std::size_t n = config_.rays_per_batch;
  std::uniform_int_distribution<std::size_t> any(0, labelled_.size() - 1);
  std::vector<std::uint32_t> chosen(n);
  std::vector<Ray> rays(n);
  for (std::size_t r = 0; r < n; ++r) {
    chosen[r] = labelled_[any(random_)];
    rays[r] = pixels_.ray(pixels_[chosen[r]], box_);
  }
  WeightedSamples samples;
  weightedSamples(geometry_, occupancy_, box_, marching_, rays, kMinimumSampleWeight, samples);
  Eigen::MatrixXf input, logits;
  Mlp::Cache cache;
  head_.forward(samples.positions.data(), samples.geometry, input, logits, &cache);

  const int classes = head_.outputs();
  Eigen::MatrixXf d_logits = Eigen::MatrixXf::Zero(classes, logits.cols());
  struct Sums {
    double loss = 0;
    std::size_t correct = 0;
  };
  tbb::combinable<Sums> sums;
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t r) {
    const std::uint32_t begin = samples.ray_begin[r], end = samples.ray_begin[r + 1];
    const Eigen::VectorXf rendered = compositeAlongRay(samples, logits, r);
    const Eigen::VectorXf p = (rendered.array() - rendered.maxCoeff()).exp();
    const Eigen::VectorXf probability = p / p.sum();
    const int label = pixels_[chosen[r]].label;
    Sums& s = sums.local();
    s.loss -= std::log(std::max(probability[label], 1e-12f));
    Eigen::Index best;
    probability.maxCoeff(&best);
    s.correct += best == label;
    Eigen::VectorXf d_rendered = probability;
    d_rendered[label] -= 1.0f;
    d_rendered /= static_cast<float>(n);
    for (std::uint32_t k = begin; k < end; ++k) d_logits.col(k) = samples.weights[k] * d_rendered;
  });
  Sums total;
  sums.combine_each([&](const Sums& s) {
    total.loss += s.loss;
    total.correct += s.correct;
  });
  head_.backward(samples.positions.data(), input, cache, d_logits, optimizer_.networkGradient(),
                 optimizer_.gridGradient());
  optimizer_.step(decayedLearningRate(config_.learning_rate, config_.final_learning_rate, iteration_,
                                      config_.iterations));
  ++iteration_;
  stats.loss = static_cast<float>(total.loss / n);
  stats.accuracy = static_cast<float>(double(total.correct) / n);
  stats.rays = n;
  stats.samples = samples.size();
  return stats;
}

void SemanticTrainer::save(Checkpoint& checkpoint) const {
  optimizer_.save(checkpoint, "semantic");
  checkpoint.meta()["iteration"] = iteration_;
  std::ostringstream state;
  state << random_;
  checkpoint.meta()["random"] = state.str();
}

void SemanticTrainer::restore(const Checkpoint& checkpoint) {
  optimizer_.restore(checkpoint, "semantic");
  iteration_ = checkpoint.meta().at("iteration").get<int>();
  std::istringstream state(checkpoint.meta().at("random").get<std::string>());
  state >> random_;
}

}  // namespace aerial_lift
