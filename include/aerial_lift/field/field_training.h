#pragma once
// The training stages as the `train` command runs them: geometry, then semantic, then instance,
// each resumable. A stage that is done is never repeated; a stage that was interrupted (even by
// kill -9) continues from its last checkpoint, written atomically every few hundred iterations
// and at the end of the stage.

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "aerial_lift/field/instance_trainer.h"

namespace aerial_lift {

class Scene;
class Run;

struct TrainOptions {
  int iterations = 0;               // 0: the stage's configured count, scaled to the scene's training pixels
  double time_budget_seconds = 0;   // 0: none; otherwise the stage ends (done) when it is spent
  int checkpoint_interval = 500;
  bool depth_prior = true;
  std::string semantic_labels = "raw";  // raw | fused | gt
  std::string instance_labels = "sam";  // sam | gt | a RUN/labels folder of `group` (e.g. groups)
  InstanceMethod instance_method = InstanceMethod::Contrastive;
  int cluster_min_size = 30;        // fewest pixels of a building prototype (HDBSCAN min_cluster_size)
  int cluster_samples = 60000;      // building pixels of the training views (per segment) that find them
  // Optional overrides in the tiny-cuda-nn style: {"geometry": {"field": {...}, "training": {...}},
  // "semantic": {...}, "instance": {...}}.
  nlohmann::json config = nlohmann::json::object();
};

// The stages' default iteration counts were chosen on the `small` preset (52 training photos of
// 320 x 240). A scene with fewer training pixels needs proportionally fewer iterations (the same
// passes over each pixel), down to `fewest`; a larger one keeps the default (the time budget, not a
// longer schedule, bounds its cost).
constexpr double kReferenceTrainingPixels = 52.0 * 320.0 * 240.0;
int scaledIterations(double training_pixels, int configured, int fewest);

// `options` with the inputs a stage once begun was trained on (its depth prior; labels; method) in
// place of those whose command-line option `given` says was not given ("--semantic-labels", ...).
TrainOptions withRecordedInputs(const Run& run, const std::string& stage, TrainOptions options,
                                const std::function<bool(const std::string& option)>& given);

// Each stage resumes or skips when done; a stage once begun keeps the inputs it was trained on
// (depth prior; semantic labels; instance labels, the semantic labels of its building mask and its
// method): other ones in `options` are an Error naming the option (a new run trains them).
void trainGeometry(const Scene& scene, Run& run, const TrainOptions& options);
void trainSemantic(const Scene& scene, Run& run, const TrainOptions& options);
void trainInstance(const Scene& scene, Run& run, const TrainOptions& options);

}  // namespace aerial_lift
