#pragma once
// The semantic stage: with the geometry frozen, trains a LabelField whose outputs are class logits,
// rendered as Semantic-NeRF does (sum of w_i * logits_i, then softmax) and supervised with
// cross-entropy against the 2-D labels (class 0, unlabelled, is ignored).

#include <random>

#include "aerial_lift/field/label_field_optimizer.h"
#include "aerial_lift/field/occupancy_grid.h"
#include "aerial_lift/field/radiance_field.h"
#include "aerial_lift/field/training_pixels.h"

namespace aerial_lift {

struct LabelTrainingConfig {
  int iterations = 1500;
  std::size_t rays_per_batch = 4096;
  float learning_rate = 1e-2f;
  float final_learning_rate = 1e-3f;

  nlohmann::json toJson() const;
  static LabelTrainingConfig fromJson(const nlohmann::json& json, const LabelTrainingConfig& defaults);
};

struct LabelStepStatistics {
  float loss = 0.0f;
  float accuracy = 0.0f;  // of the rendered argmax on the batch
  std::size_t rays = 0;
  std::size_t samples = 0;
};

class SemanticTrainer {
 public:
  SemanticTrainer(const TrainingPixels& pixels, const SceneBox& box, const RadianceField& geometry,
                  const OccupancyGrid& occupancy, const MarchingConfig& marching, LabelField& head,
                  const LabelTrainingConfig& config, std::uint64_t seed);

  LabelStepStatistics step();
  int iteration() const { return iteration_; }
  void save(Checkpoint& checkpoint) const;
  void restore(const Checkpoint& checkpoint);

 private:
  const TrainingPixels& pixels_;
  SceneBox box_;
  const RadianceField& geometry_;
  const OccupancyGrid& occupancy_;
  MarchingConfig marching_;
  LabelField& head_;
  LabelTrainingConfig config_;
  LabelFieldOptimizer optimizer_;
  std::vector<std::uint32_t> labelled_;  // pixels with a label other than 0
  std::mt19937_64 random_;
  int iteration_ = 0;
};

}  // namespace aerial_lift
