#include "aerial_lift/lift/run_query.h"

#include <algorithm>
#include <filesystem>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/core/scratch_path.h"
#include "aerial_lift/densify/field_dense_cloud.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/lift/building_point_subset.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/pointcloud/ply_writer.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kChunkPoints = std::size_t{1} << 16;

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
  PointQuery labelled(fields, scene.trainViews(), *source);
  const BuildingCleanupStatistics cleanup = writeLabelledCloud(scene, run, labelled, cleanup_options);
  recordQuery(run, labelled.statistics(), cleanup, source_name);
  return labelled.statistics();
}

BuildingCleanupStatistics writeLabelledCloud(const Scene& scene, Run& run, PointSource& labelled,
                                             const BuildingCleanupOptions& cleanup_options) {
  const fs::path out = labelledPointsPath(run);
  const ScratchPath as_labelled(out.parent_path() / "labelled.unclean.ply");
  BuildingPointSubset buildings(scene.classes().building());
  {
    PlyPointWriter writer = labelledPointsWriter(as_labelled.path(), labelled.count(), labelled.hasNormals(), labelled.hasColors());
    PointChunk chunk;
    for (std::uint64_t first = 0; labelled.read(kChunkPoints, chunk); first += chunk.size()) {
      buildings.collect(chunk, first);
      writer.write(chunk);
    }
    writer.commit();
  }
  // Building ids: the official footprints' where the run has them, else the field's, cleaned.
  BuildingCleanupStatistics cleanup;
  if (const auto footprints = recordedFootprints(run)) {
    const AppliedFootprints applied =
        applyFootprints(*footprints, runCoverage(run), {scene.georeference(), scene.classes()}, buildings.points());
    for (std::size_t count : applied.assignment.points_per_footprint) cleanup.buildings += count > 0;
  } else {
    cleanup = cleanBuildingIds(buildings.points(), scene.classes().building(), cleanup_options);
  }
  PlyReader reader(as_labelled.path());
  PlyPointWriter writer = labelledPointsWriter(out, reader.count(), reader.hasNormals(), reader.hasColors());
  PointChunk chunk;
  for (std::uint64_t first = 0; reader.read(kChunkPoints, chunk); first += chunk.size()) {
    buildings.applyTo(chunk, first);
    writer.write(chunk);
  }
  writer.commit();
  return cleanup;
}

void recordQuery(Run& run, const QueryStatistics& statistics, const BuildingCleanupStatistics& cleanup,
                 const std::string& source_name, const nlohmann::json& extra) {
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
                           {"roofs_split", cleanup.roofs_split},
                           {"roofs_joined", cleanup.roofs_joined},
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
  PlyPointWriter writer =
      labelledPointsWriter(labelledPointsPath(run), source->count(), source->hasNormals(), source->hasColors());
  PointChunk chunk;
  std::uint64_t points = 0;
  while (source->read(kChunkPoints, chunk)) {
    chunk.classes.assign(chunk.size(), static_cast<std::uint8_t>(scene.classes().unlabelled()));
    chunk.building_ids.assign(chunk.size(), 0);
    chunk.confidences.assign(chunk.size(), 0);
    writer.write(chunk);
    points += chunk.size();
  }
  writer.commit();
  run.stage("query") = {{"status", "done"}, {"points", points}, {"labels", "none"}, {"source", source_name}};
  run.save();
  Progress::message("query", std::to_string(points) + " points kept with their colours, unlabelled (no semantic field)");
  return points;
}

}  // namespace aerial_lift
