// aerial_lift blocks SCENE --run RUN [--block-size M] [--max-photos N] [--margin M] [--json]:
// plans the survey in blocks over the run's field box, writes RUN/blocks.json and shows the plan;
// on a planned run without plan options, shows the plan with each block's state (done, not
// started, interrupted, failed). A plan is not replaced once blocks have started.

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "aerial_lift/blocks/block_plan.h"
#include "aerial_lift/blocks/block_run.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct BlocksOptions {
  std::string scene, run;
  BlockPlanOptions plan;
  std::uint64_t seed = 1;
  bool json = false;
};

void printPlan(const Run& run, const BlockPlan& plan, std::size_t photos) {
  std::printf("%d x %d blocks over %.0f x %.0f m, margin %.1f m, %zu training photos\n", plan.columns, plan.rows,
              plan.field_box.extent().x(), plan.field_box.extent().y(), plan.margin, photos);
  std::printf("  %-6s %-8s %-24s %-24s %-7s %s\n", "block", "col,row", "core x (m, ENU)", "core y (m, ENU)", "photos", "state");
  for (const Block& b : plan.blocks) {
    char column_row[32], x[48], y[48];
    std::snprintf(column_row, sizeof column_row, "%d,%d", b.column, b.row);
    std::snprintf(x, sizeof x, "%.1f .. %.1f", b.core.min.x(), b.core.max.x());
    std::snprintf(y, sizeof y, "%.1f .. %.1f", b.core.min.y(), b.core.max.y());
    std::printf("  %-6d %-8s %-24s %-24s %-7zu %s\n", b.id, column_row, x, y, b.photos.size(),
                blockStatus(run, b.id).text.c_str());
  }
}

void setupBlocks(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<BlocksOptions>();
  CLI::App* command = app.add_subcommand(
      "blocks", "Plan the survey in blocks (a grid over the field box, each with its photos) and write RUN/blocks.json");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder (created with its field box if missing)")->required();
  CLI::Option* block_size = command->add_option("--block-size", o->plan.block_size, "Metres along x and y of a block's core (0: one block)");
  CLI::Option* max_photos = command->add_option("--max-photos", o->plan.max_photos,
                                                "Cut finer until no block has more training photos (0: no limit; down to 50 m blocks)");
  CLI::Option* margin = command->add_option(
      "--margin", o->plan.margin, "Overlap margin in metres on every side of a core (default: a tenth of the core's shorter side)");
  command->add_option("--seed", o->seed, "Random seed of a new run");
  command->add_flag("--json", o->json, "Print the plan as JSON");
  command->callback([o, block_size, max_photos, margin] {
    if (margin->count() > 0 && !(o->plan.margin >= 0)) throw Error("--margin must be 0 or positive metres");
    validateBlockPlanOptions(o->plan);  // before the run is created
    const bool replan = block_size->count() + max_photos->count() + margin->count() > 0;
    const Scene scene = Scene::open(o->scene);
    const Run run = Run::openOrCreate(o->run, scene, o->seed);
    const RunLock lock(run.folder());
    const std::filesystem::path path = blockPlanPath(run.folder());
    if (replan && std::filesystem::exists(run.folder() / "blocks"))
      throw fileError(path, "its blocks have started (" + (run.folder() / "blocks").string() +
                                "): a new plan needs a new --run");
    const bool new_plan = replan || !std::filesystem::exists(path);
    const BlockPlan plan = new_plan ? planBlocks(scene, run.box(), o->plan) : readBlockPlan(path);
    if (new_plan) writeJsonFile(path, plan.toJson());
    for (int id : plan.over_photo_limit)
      Progress::message("blocks", "block " + std::to_string(id) + " keeps " +
                                      std::to_string(plan.blocks[id].photos.size()) + " photos (more than " +
                                      std::to_string(o->plan.max_photos) + "): its photos see more than 50 m blocks");
    if (o->json)
      std::cout << plan.toJson().dump(2) << "\n";
    else
      printPlan(run, plan, scene.trainViews().size());
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(blocks, setupBlocks);

}  // namespace aerial_lift::cli
