// aerial_lift group SCENE --run RUN [--method plan|views] [--tau 0.5] [--min-height 10]:
// geometry-guided filtering of nested SAM masks and cross-view instance grouping.

#include <memory>

#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/fusion/instance_grouping.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct GroupCommandOptions {
  std::string scene, run;
  std::string method = "plan";
  GroupingOptions grouping;
};

void setupGroup(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<GroupCommandOptions>();
  CLI::App* command = app.add_subcommand("group", "Filter nested SAM masks by geometry and group masks across views");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder with a trained geometry stage")->required();
  command->add_option("--method", o->method,
                      "plan: one vote per view for each pair of neighbouring ground-plan cells, ids the same in every "
                      "view; views: Aerial Lifting's Algorithm 1, per view from its neighbours")
      ->check(CLI::IsMember({"plan", "views"}));
  command->add_option("--tau", o->grouping.tau, "views: intersection over the smaller area that merges masks")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--cell", o->grouping.plan.cell_m, "plan: cell side in metres (0: twice a pixel's ground size, at least 0.5 m)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--min-share", o->grouping.plan.min_share,
                      "plan: share of the views that must see the border of two cores inside one mask to join them")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--min-area", o->grouping.plan.min_area_m2, "plan: smallest ground area (m2) of a group")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--core-share", o->grouping.plan.core_share,
                      "plan: the same share for two neighbouring cells to be one core")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--min-height", o->grouping.min_height, "Altitude spread (m) below which nested masks are dropped");
  command->add_flag("!--no-filter", o->grouping.filter, "Skip the geometry-guided filtering");
  command->add_flag("!--no-cross-view", o->grouping.cross_view, "Skip the cross-view grouping");
  command->add_option("--neighbours", o->grouping.max_neighbours, "Overlapping views used per view")
      ->check(CLI::PositiveNumber);
  command->add_option("--semantic-labels", o->grouping.semantic_labels, "Labels that say which pixels are buildings")
      ->check(CLI::IsMember({"fused", "raw", "gt"}));
  command->add_option("--output", o->grouping.output, "Name of the RUN/labels folder written");
  command->callback([o] {
    const Scene scene = Scene::open(o->scene, {false});
    Run run = Run::open(o->run);
    const RunLock lock(run.folder());
    o->grouping.method = groupingMethodFromName(o->method);
    groupInstanceLabels(scene, run, o->grouping);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(group, setupGroup);

}  // namespace aerial_lift::cli
