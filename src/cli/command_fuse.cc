// aerial_lift fuse SCENE --run RUN [--segmenter CMD] [--altitude-offset 0.3|80m] [--no-object-vote]:
// scale-adaptive semantic label fusion, then the cross-view vote on cars and trees.

#include <filesystem>
#include <memory>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/fusion/semantic_fusion.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"
#include "self_path.h"

namespace aerial_lift::cli {
namespace {

struct FuseCommandOptions {
  std::string scene, run, altitude_offset = "0.3";
  FusionOptions fusion;
};

// "0.3" (a fraction of the scene's extent) or "80m" (metres).
void parseAltitudeOffset(const std::string& text, FusionOptions& options) {
  std::string number = text;
  options.altitude_offset_in_metres = !number.empty() && number.back() == 'm';
  if (options.altitude_offset_in_metres) number.pop_back();
  try {
    std::size_t used = 0;
    options.altitude_offset = std::stod(number, &used);
    if (used != number.size() || options.altitude_offset <= 0) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw Error("--altitude-offset \"" + text + "\" must be a positive fraction (0.3) or metres (80m)");
  }
}

void setupFuse(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<FuseCommandOptions>();
  CLI::App* command = app.add_subcommand("fuse", "Scale-adaptive semantic label fusion through far views");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder with a trained geometry stage")->required();
  command->add_option("--segmenter", o->fusion.segmenter,
                      "Command segmenting {in} into {out} (default for synthetic scenes: aerial_lift synth-segment)");
  command->add_option("--altitude-offset", o->altitude_offset,
                      "How far far views move back: a fraction of the scene's extent (0.3) or metres (80m)");
  command->add_option("--labels", o->fusion.labels, "Labels to fix")->check(CLI::IsMember({"raw", "gt"}));
  command->add_option("--batch", o->fusion.batch_views, "Far views per segmenter call")->check(CLI::PositiveNumber);
  command->add_flag("!--no-object-vote", o->fusion.vote.enabled,
                    "Skip the cross-view vote on cars and trees through the SAM masks");
  command->add_option("--car-vote-share", o->fusion.vote.car_share,
                      "Share of the other views' votes that makes a SAM mask a car (default 0.15)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--tree-vote-share", o->fusion.vote.tree_share,
                      "Share of the other views' votes that makes a SAM mask a tree (default 0.4)")
      ->check(CLI::Range(0.0, 1.0));
  command->callback([o] {
    parseAltitudeOffset(o->altitude_offset, o->fusion);
    const Scene scene = Scene::open(o->scene, {false});
    if (o->fusion.segmenter.empty()) o->fusion.segmenter = syntheticSegmenter(o->scene);
    Run run = Run::open(o->run);
    const RunLock lock(run.folder());
    fuseSemanticLabels(scene, run, o->fusion);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(fuse, setupFuse);

}  // namespace aerial_lift::cli
