// aerial_lift query SCENE --run RUN [--points FILE] [--footprints FILE --footprint-id FIELD]: labels
// the dense MVS points from the fields (building ids from official footprints where given).

#include <memory>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_query.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct QueryOptions {
  std::string scene, run, points, footprints, footprint_id;
  BuildingCleanupOptions cleanup;
};

void setupQuery(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<QueryOptions>();
  CLI::App* command = app.add_subcommand("query", "Label the dense MVS points with class, building id and confidence");
  command->add_option("scene", o->scene, "Scene folder")->required();
  command->add_option("--run", o->run, "Run folder with trained semantic (and instance) fields")->required();
  command->add_option("--points", o->points, "Another cloud to label (.ply or .las, in the model frame)");
  command->add_option("--min-building-points", o->cleanup.min_building_points, "Smaller pieces are fragments");
  command->add_option("--cluster-tolerance", o->cleanup.cluster_tolerance, "Metres between points of one building piece");
  command->add_option("--footprints", o->footprints,
                      "Official footprints (GPKG, GeoJSON, Shapefile, \"PG:...\"): building ids per footprint, recorded for analyse");
  command->add_option("--footprint-id", o->footprint_id, "Field of --footprints whose value every export carries");
  command->callback([o] {
    if (o->footprints.empty() != o->footprint_id.empty()) throw Error("query: --footprints and --footprint-id go together");
    const Scene scene = Scene::open(o->scene, {false});
    Run run = Run::open(o->run);
    if (!o->footprints.empty()) recordFootprints(run, FootprintSource{o->footprints, o->footprint_id});
    queryRun(scene, run, o->points, o->cleanup);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(query, setupQuery);

}  // namespace aerial_lift::cli
