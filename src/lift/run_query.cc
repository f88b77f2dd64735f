#include "aerial_lift/lift/run_query.h"

#include <algorithm>
#include <filesystem>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/densify/field_dense_cloud.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

namespace {

// The cloud to label: the one asked for, the scene's dense cloud, else the field's (densify).
std::string cloudToLabel(const Scene& scene, const Run& run, const std::string& points_file) {
  if (!points_file.empty()) return points_file;
  if (scene.hasDensePoints() || !std::filesystem::exists(fieldDenseCloudPath(run))) return scene.inventory().dense_path.string();
  return fieldDenseCloudPath(run).string();
}

std::unique_ptr<PointSource> openCloud(const Scene& scene, const std::string& name) {
  return name.empty() ? scene.openDensePoints() : scene.openPointFile(name);
}

}  // namespace

QueryStatistics queryRun(const Scene& scene, Run& run, const std::string& points_file,
                         const BuildingCleanupOptions& cleanup_options) {
  const TrainedFields fields = TrainedFields::load(run);
  const std::string source_name = cloudToLabel(scene, run, points_file);
  auto source = openCloud(scene, source_name);
  QueryStatistics statistics;
  PointChunk labelled = queryPoints(fields, scene.trainViews(), *source, statistics);
  writeQueryResult(scene, run, labelled, statistics, source_name, cleanup_options);
  return statistics;
}

void writeQueryResult(const Scene& scene, Run& run, PointChunk& labelled, const QueryStatistics& statistics,
                      const std::string& source_name, const BuildingCleanupOptions& cleanup_options,
                      const nlohmann::json& extra) {
  // Building ids: the official footprints' where the run has them, else the field's, cleaned.
  BuildingCleanupStatistics cleanup;
  if (const auto footprints = recordedFootprints(run)) {
    const AppliedFootprints applied =
        applyFootprints(*footprints, runCoverage(run), {scene.georeference(), scene.classes()}, labelled);
    for (std::size_t count : applied.assignment.points_per_footprint) cleanup.buildings += count > 0;
  } else {
    cleanup = cleanBuildingIds(labelled, scene.classes().building(), cleanup_options);
  }
  writeLabelledPoints(labelledPointsPath(run), labelled);
  Progress::message("query", std::to_string(statistics.labelled) + " of " + std::to_string(statistics.points) +
                                 " points labelled (" + std::to_string(statistics.unseen) + " unseen, " +
                                 std::to_string(statistics.off_surface) + " off the surface), " +
                                 std::to_string(cleanup.buildings) + " buildings; " +
                                 std::to_string(statistics.points / std::max(1e-9, statistics.seconds)) +
                                 " points/s");
  nlohmann::json record = {{"status", "done"},
                           {"points", statistics.points},
                           {"labelled", statistics.labelled},
                           {"unseen", statistics.unseen},
                           {"off_surface", statistics.off_surface},
                           {"buildings", cleanup.buildings},
                           {"pieces_split_off", cleanup.pieces_split_off},
                           {"fragments_attached", cleanup.fragments_attached},
                           {"fragments_dropped", cleanup.fragments_dropped},
                           {"source", source_name},
                           {"seconds", statistics.seconds}};
  record.update(extra);
  run.stage("query") = record;
  run.save();
}

std::uint64_t writeUnlabelledCloud(const Scene& scene, Run& run) {
  const std::string source_name = cloudToLabel(scene, run, "");
  auto source = openCloud(scene, source_name);
  PointChunk points = readAllPoints(*source);
  points.classes.assign(points.size(), static_cast<std::uint8_t>(scene.classes().unlabelled()));
  points.building_ids.assign(points.size(), 0);
  points.confidences.assign(points.size(), 0);
  writeLabelledPoints(labelledPointsPath(run), points);
  run.stage("query") = {{"status", "done"}, {"points", points.size()}, {"labels", "none"}, {"source", source_name}};
  run.save();
  Progress::message("query", std::to_string(points.size()) + " points kept with their colours, unlabelled (no semantic field)");
  return points.size();
}

}  // namespace aerial_lift
