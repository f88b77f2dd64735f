#pragma once
// The field stages of `process` on a scene whose photos carry their labels: geometry; with
// semantic labels, label fusion (given a segmenter for the far views) and the semantic field; with
// SAM masks too, instance grouping and the instance field. The same chain runs over the whole
// scene or over one block of it (its run folder, its photos).

#include <string>

#include "aerial_lift/field/field_training.h"
#include "stage_clock.h"

namespace aerial_lift {
class Scene;
class Run;
}  // namespace aerial_lift

namespace aerial_lift::cli {

struct FieldStageOptions {
  TrainOptions train;      // iterations, time budget (semantic_labels and instance_labels are set here)
  std::string segmenter;   // the far views' segmenter; empty: the semantic field learns the photos' own labels
  bool semantic = false;   // the photos have semantic labels
  bool instances = false;  // ... and SAM masks
};

void runFieldStages(const Scene& scene, Run& run, const FieldStageOptions& options, StageClock& clock);

}  // namespace aerial_lift::cli
