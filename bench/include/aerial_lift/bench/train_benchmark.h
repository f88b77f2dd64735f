#pragma once
// `aerial_lift bench train`: trains the radiance field with the reference configuration
// (DESIGN.md §7) on a scene and measures samples/s, rays/s, time per iteration and its parts, peak
// memory, the training time until the test views reach a target PSNR (on a fixed subsample of
// their pixels, measured outside the training time), and the step split by phase (train_phases.h).

#include <filesystem>
#include <nlohmann/json.hpp>

namespace aerial_lift {

struct TrainBenchmarkOptions {
  std::filesystem::path scene;
  int iterations = 3000;
  double seconds = 900;        // training time limit
  int evaluate_every = 250;    // iterations between test PSNR measurements
  double target_psnr = 25.0;
  bool depth_prior = true;
};

nlohmann::json runTrainBenchmark(const TrainBenchmarkOptions& options);

}  // namespace aerial_lift
