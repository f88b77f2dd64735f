// aerial_lift densify SCENE --run RUN [--voxel M]: the dense cloud of the trained radiance field (for
// scenes without MVS, or to compare with it), RUN/points/field_dense.ply.

#include <memory>

#include "aerial_lift/densify/field_dense_cloud.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct DensifyOptions {
  std::string scene, run;
  FieldCloudOptions cloud;
};

void setupDensify(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<DensifyOptions>();
  CLI::App* command = app.add_subcommand("densify", "Dense cloud from the trained radiance field's depth, fused across the training views");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder with a trained geometry stage")->required();
  command->add_option("--voxel", o->cloud.fusion.voxel_m, "Thinning voxel (m)")->check(CLI::PositiveNumber);
  command->add_option("--min-views", o->cloud.fusion.min_consistent, "Other views that must agree on a point (1 to 8, of the 8 nearest)")
      ->check(CLI::Range(1, 8));
  command->callback([o] {
    const Scene scene = Scene::open(o->scene, {false});
    Run run = Run::open(o->run);
    const RunLock lock(run.folder());
    densifyRun(scene, run, o->cloud);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(densify, setupDensify);

}  // namespace aerial_lift::cli
