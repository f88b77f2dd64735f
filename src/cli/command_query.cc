// aerial_lift query SCENE --run RUN [--points FILE]: labels the dense MVS points from the fields.

#include <memory>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/lift/building_id_cleanup.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/point_query.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct QueryOptions {
  std::string scene, run, points;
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
  command->callback([o] {
    const Scene scene = Scene::open(o->scene, {false});
    Run run = Run::open(o->run);
    const TrainedFields fields = TrainedFields::load(run);
    auto source = o->points.empty() ? scene.openDensePoints() : scene.openPointFile(o->points);
    QueryStatistics statistics;
    PointChunk labelled = queryPoints(fields, scene.trainViews(), *source, statistics);
    const BuildingCleanupStatistics cleanup = cleanBuildingIds(labelled, fields.building_class, o->cleanup);
    writeLabelledPoints(labelledPointsPath(run), labelled);
    Progress::message("query", std::to_string(statistics.labelled) + " of " + std::to_string(statistics.points) +
                                   " points labelled (" + std::to_string(statistics.unseen) + " unseen, " +
                                   std::to_string(statistics.off_surface) + " off the surface), " +
                                   std::to_string(cleanup.buildings) + " buildings; " +
                                   std::to_string(statistics.points / std::max(1e-9, statistics.seconds)) +
                                   " points/s");
    run.stage("query") = {{"status", "done"},
                          {"points", statistics.points},
                          {"labelled", statistics.labelled},
                          {"unseen", statistics.unseen},
                          {"off_surface", statistics.off_surface},
                          {"buildings", cleanup.buildings},
                          {"pieces_split_off", cleanup.pieces_split_off},
                          {"fragments_attached", cleanup.fragments_attached},
                          {"fragments_dropped", cleanup.fragments_dropped},
                          {"source", o->points.empty() ? scene.inventory().dense_path.string() : o->points},
                          {"seconds", statistics.seconds}};
    run.save();
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(query, setupQuery);

}  // namespace aerial_lift::cli
