// aerial_lift query SCENE --run RUN [--points FILE] [--footprints FILE --footprint-id FIELD]: labels
// the dense MVS points from the fields (building ids from official footprints where given).

#include <memory>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/run_lock.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/lift/run_query.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct QueryOptions {
  std::string scene, run, points, footprints, footprint_id;
  bool forget_footprints = false;
  BuildingCleanupOptions cleanup;
};

void setupQuery(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<QueryOptions>();
  CLI::App* command = app.add_subcommand("query", "Label the dense MVS points with class, building id and confidence");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder with trained semantic (and instance) fields")->required();
  command->add_option("--points", o->points, "Another cloud to label (.ply, .las or .laz, in the model frame)");
  command->add_option("--min-building-points", o->cleanup.min_building_points, "Smaller pieces are fragments");
  command->add_option("--cluster-tolerance", o->cleanup.cluster_tolerance, "Metres between points of one building piece");
  command->add_flag("!--no-roof-splits", o->cleanup.split_roof_steps,
                    "Keep an id whole where its roof steps (split by default: terrace houses sharing an id)");
  command->add_option("--roof-split-step", o->cleanup.roofs.split_step_m,
                      "Height step (m) within an id's roof that splits it")
      ->check(CLI::PositiveNumber);
  command->add_flag("--roof-joins", o->cleanup.join_continuous_roofs,
                    "Join ids whose roofs run on into each other without a step (ridges SAM cut)");
  command->add_option("--roof-join-step", o->cleanup.roofs.height_tolerance_m,
                      "Height difference (m) of two roofs where they meet below which --roof-joins joins them")
      ->check(CLI::PositiveNumber);
  command->add_option("--footprints", o->footprints,
                      "Official footprints (GPKG, GeoJSON, Shapefile, \"PG:...\"): building ids per footprint, recorded for analyse");
  command->add_option("--footprint-id", o->footprint_id, "Field of --footprints whose value every building export carries");
  command->add_flag("--no-footprints", o->forget_footprints, "Forget the run's footprints: building ids from the field");
  command->callback([o] {
    if (o->footprints.empty() != o->footprint_id.empty()) throw Error("query: --footprints and --footprint-id go together");
    if (o->forget_footprints && !o->footprints.empty()) throw Error("query: --footprints and --no-footprints exclude each other");
    const Scene scene = Scene::open(o->scene, {false});
    Run run = Run::open(o->run);
    const RunLock lock(run.folder());
    if (o->forget_footprints) recordFootprints(run, std::nullopt);
    if (!o->footprints.empty()) {
      const FootprintSource footprints{o->footprints, o->footprint_id};
      readRunFootprints(footprints, runCoverage(run), {scene.georeference(), scene.classes()});  // before the field query
      recordFootprints(run, footprints);
    }
    queryRun(scene, run, o->points, o->cleanup);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(query, setupQuery);

}  // namespace aerial_lift::cli
