#include "field_stages.h"

#include "aerial_lift/field/run.h"
#include "aerial_lift/fusion/instance_grouping.h"
#include "aerial_lift/fusion/semantic_fusion.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift::cli {

void runFieldStages(const Scene& scene, Run& run, const FieldStageOptions& options, StageClock& clock) {
  TrainOptions train = options.train;
  clock.run("train geometry", run.stageDone("geometry"), [&] { trainGeometry(scene, run, train); });
  if (!options.semantic) return;
  train.semantic_labels = "raw";
  if (!options.segmenter.empty()) {
    clock.run("fuse labels", run.stageDone("fusion"), [&] {
      FusionOptions fusion;
      fusion.segmenter = options.segmenter;
      fuseSemanticLabels(scene, run, fusion);
    });
    train.semantic_labels = "fused";
  }
  clock.run("train semantic (" + train.semantic_labels + " labels)", run.stageDone("semantic"),
            [&] { trainSemantic(scene, run, train); });
  if (!options.instances) return;
  GroupingOptions grouping;
  grouping.semantic_labels = train.semantic_labels;
  clock.run("group instance masks", run.stageDone("group:groups"), [&] { groupInstanceLabels(scene, run, grouping); });
  TrainOptions instance_training = train;
  instance_training.instance_labels = "groups";
  instance_training.semantic_labels = "raw";  // the grouped masks are kept where the photos' labels say building
  clock.run("train instance (grouped)", run.stageDone("instance"), [&] { trainInstance(scene, run, instance_training); });
}

}  // namespace aerial_lift::cli
