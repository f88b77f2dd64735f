#include "aerial_lift/lift/run_query.h"

#include <algorithm>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

QueryStatistics queryRun(const Scene& scene, Run& run, const std::string& points_file,
                         const BuildingCleanupOptions& cleanup_options) {
  const TrainedFields fields = TrainedFields::load(run);
  auto source = points_file.empty() ? scene.openDensePoints() : scene.openPointFile(points_file);
  QueryStatistics statistics;
  PointChunk labelled = queryPoints(fields, scene.trainViews(), *source, statistics);
  BuildingCleanupStatistics cleanup = cleanBuildingIds(labelled, fields.building_class, cleanup_options);
  if (const auto footprints = recordedFootprints(run)) {
    const AppliedFootprints applied =
        applyFootprints(*footprints, runCoverage(run), {scene.georeference(), scene.classes()}, labelled);
    cleanup.buildings = static_cast<int>(applied.given.size());
  }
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
                        {"source", points_file.empty() ? scene.inventory().dense_path.string() : points_file},
                        {"seconds", statistics.seconds}};
  run.save();
  return statistics;
}

}  // namespace aerial_lift
