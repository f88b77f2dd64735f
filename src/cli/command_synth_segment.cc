// aerial_lift synth-segment --scene SCENE IN OUT: the synthetic segmenter of the segmenter
// protocol (DESIGN.md §4) — true classes ray-traced from IN/cameras.json with the scene's label
// noise, written as OUT/<stem>.png.

#include "aerial_lift/synth/synth_segmenter.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct SynthSegmentOptions {
  std::string scene;
  std::string in;
  std::string out;
};

void setupSynthSegmentCommand(CLI::App& app, const GlobalOptions&) {
  auto options = std::make_shared<SynthSegmentOptions>();
  CLI::App* command = app.add_subcommand(
      "synth-segment", "Synthetic segmenter: noisy class maps of a synthetic scene for the cameras in IN/cameras.json");
  command->add_option("--scene", options->scene, "Synthetic scene folder (with gt/city.json)")->required();
  command->add_option("in", options->in, "Folder with cameras.json (its images are not read)")->required();
  command->add_option("out", options->out, "Folder for the <stem>.png class-id maps")->required();
  command->callback([options] { runSyntheticSegmenter(options->scene, options->in, options->out); });
}

}  // namespace

AERIAL_LIFT_COMMAND(synth_segment, setupSynthSegmentCommand);

}  // namespace aerial_lift::cli
