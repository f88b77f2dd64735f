#pragma once
// `aerial_lift bench train`: trains the radiance field with the reference configuration
// (DESIGN.md §7; or, with appearance codes, the field `train` and `demo` train by default) on a
// scene and measures samples/s, rays/s, time per iteration and its parts, peak memory, the
// training time until the test views reach a target PSNR (the mean of the views' PSNRs, as `eval`
// reports it, on every second row and column; measured outside the training time), and the step
// split by phase (train_phases.h).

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
  // The training views' appearance codes (the default field); the test PSNR renders with their
  // mean code, as `eval` does. Off: the reference configuration, which has none.
  bool appearance_codes = false;
  // Overrides of the field and its training, in the form of `train --config` (its "geometry" object's
  // "field" and "training"; the other stages' are not used).
  nlohmann::json config = nlohmann::json::object();
};

nlohmann::json runTrainBenchmark(const TrainBenchmarkOptions& options);

}  // namespace aerial_lift
