#pragma once
// The geometry stage: trains the radiance field (and the training views' appearance codes) on the
// training views' colours with the depth prior — MVS depth, or the sparse depth of the SfM tracks
// where a view has none (L2 on the expected depth, weighted per pixel, lambda_d; switchable off),
// using depth-guided sampling and an occupancy grid seeded from a dense depth surface. One call of
// step() is one iteration: sample rays, march, evaluate, render, backpropagate, Adam, occupancy update.

#include <chrono>
#include <memory>
#include <random>
#include <vector>

#include "aerial_lift/field/adam.h"
#include "aerial_lift/field/checkpoint.h"
#include "aerial_lift/field/occupancy_grid.h"
#include "aerial_lift/field/radiance_field.h"
#include "aerial_lift/field/ray_marcher.h"
#include "aerial_lift/field/training_pixels.h"

namespace aerial_lift {

struct GeometryTrainingConfig {
  int iterations = 6000;
  std::size_t samples_per_batch = 1 << 16;  // the ray count adapts to keep this many samples
  std::size_t max_rays_per_batch = 1 << 14;
  float learning_rate = 1e-2f;
  float final_learning_rate = 1e-3f;  // exponential decay over the stage
  bool depth_prior = true;
  float depth_weight = 1.0f;          // lambda_d, on depth in units of half the box's longest side
  OccupancyGridConfig occupancy;
  MarchingConfig marching;

  nlohmann::json toJson() const;
  static GeometryTrainingConfig fromJson(const nlohmann::json& json);
};

// Figures of one iteration, for progress and benchmarks.
struct StepStatistics {
  float loss = 0.0f;
  float colour_mse = 0.0f;
  std::size_t rays = 0;
  std::size_t samples = 0;       // marched samples
  std::size_t live_samples = 0;  // samples before early termination (they get the full pass)
  double march_seconds = 0, forward_seconds = 0, backward_seconds = 0, optimiser_seconds = 0;
};

class GeometryTrainer {
 public:
  // Trains `field` and maintains `occupancy` (built for this config: makeOccupancyGrid), which it
  // seeds from the MVS depth of the pixels when the depth prior is on.
  GeometryTrainer(const TrainingPixels& pixels, const SceneBox& box, RadianceField& field, OccupancyGrid& occupancy,
                  const GeometryTrainingConfig& config, std::uint64_t seed);

  StepStatistics step();
  int iteration() const { return iteration_; }

  // Trainer state (field parameters, optimiser moments, occupancy, iteration) to and from a checkpoint.
  void save(Checkpoint& checkpoint) const;
  void restore(const Checkpoint& checkpoint);

 private:
  float learningRate() const;
  void seedOccupancy();

  const TrainingPixels& pixels_;
  SceneBox box_;
  RadianceField& field_;
  GeometryTrainingConfig config_;
  OccupancyGrid& occupancy_;
  Adam grid_adam_, density_adam_, colour_adam_, background_adam_, appearance_adam_;
  SparseGridGradient grid_gradient_;
  std::vector<float> density_gradient_, colour_gradient_, background_gradient_, appearance_gradient_;
  std::mt19937_64 random_;
  int iteration_ = 0;
  double samples_per_ray_ = 64.0;  // running mean, sizes the next batch
};

}  // namespace aerial_lift
