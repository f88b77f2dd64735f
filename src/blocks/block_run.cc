#include "aerial_lift/blocks/block_run.h"

#include <chrono>
#include <nlohmann/json.hpp>

#include "aerial_lift/blocks/block_labels.h"
#include "aerial_lift/blocks/seam_join.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/lift/run_query.h"
#include "aerial_lift/pointcloud/box_filter.h"
#include "aerial_lift/pointcloud/memory_point_source.h"

namespace aerial_lift {
namespace fs = std::filesystem;

fs::path blockRunFolder(const Run& run, int block_id) { return run.folder() / "blocks" / std::to_string(block_id); }

Scene blockScene(const Scene& scene, const Block& block) {
  std::vector<std::string> names = block.photos;
  names.insert(names.end(), block.test_photos.begin(), block.test_photos.end());
  return scene.withViews(names);
}

Run openBlockRun(const Run& run, const Scene& block_scene, const BlockPlan& plan, const Block& block) {
  const nlohmann::json record = {{"id", block.id}, {"of", plan.blocks.size()}, {"clip_pixels", plan.blocks.size() > 1}};
  return Run::openOrCreateBlock(blockRunFolder(run, block.id), block_scene, run.seed() + std::uint64_t(block.id),
                                block.box, record);
}

fs::path blockLabelsPath(const Run& block_run) { return block_run.folder() / "points" / "labels.bin"; }

QueryStatistics queryBlock(const Scene& block_scene, Run& block_run, const Block& block) {
  const TrainedFields fields = TrainedFields::load(block_run);
  auto cloud = block_scene.openDensePoints();
  BoxFilter in_box(*cloud, Eigen::AlignedBox3d(block.box.min, block.box.max));
  PointQuery query(fields, block_scene.trainViews(), in_box);
  BlockLabels labels;
  PointChunk chunk;
  while (query.read(std::size_t{1} << 16, chunk)) {
    labels.classes.insert(labels.classes.end(), chunk.classes.begin(), chunk.classes.end());
    labels.building_ids.insert(labels.building_ids.end(), chunk.building_ids.begin(), chunk.building_ids.end());
    labels.confidences.insert(labels.confidences.end(), chunk.confidences.begin(), chunk.confidences.end());
  }
  labels.indices = in_box.indices();
  writeBlockLabels(blockLabelsPath(block_run), labels);
  const QueryStatistics& statistics = query.statistics();
  block_run.stage("block") = {{"status", "done"},
                              {"points", statistics.points},
                              {"labelled", statistics.labelled},
                              {"unseen", statistics.unseen},
                              {"off_surface", statistics.off_surface},
                              {"seconds", statistics.seconds}};
  block_run.save();
  return statistics;
}

BlockStatus blockStatus(const Run& run, int block_id) {
  const fs::path folder = blockRunFolder(run, block_id);
  if (!fs::exists(folder / "run.json")) return {false, "not started"};
  const Run block = Run::open(folder);
  if (block.stageDone("block")) return {true, "done"};
  if (const nlohmann::json& failure = block.record("failure"); failure.is_string())
    return {false, "failed: " + failure.get<std::string>()};
  for (const auto& [name, record] : block.stages().items())
    if (record.value("status", "") == "running") {
      const int checkpoint = record.value("iteration", 0);
      return {false, "interrupted in " + name + (checkpoint > 0 ? " (resumes from iteration " + std::to_string(checkpoint) + ")"
                                                                : " (before its first checkpoint)")};
    }
  return {false, "interrupted between stages"};
}

void recordBlockFailure(const Run& run, int block_id, const std::string& message) {
  const fs::path folder = blockRunFolder(run, block_id);
  if (!fs::exists(folder / "run.json")) return;  // failed before its run existed: nothing to keep
  Run block = Run::open(folder);
  block.setRecord("failure", message);
  block.save();
}

BlockJoinStatistics joinBlocks(const Scene& scene, Run& run, const BlockPlan& plan) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<BlockLabels> labels;
  for (const Block& block : plan.blocks) {
    const BlockStatus status = blockStatus(run, block.id);
    if (!status.done) throw fileError(blockRunFolder(run, block.id), "block " + std::to_string(block.id) + " is not done (" + status.text + ")");
    labels.push_back(readBlockLabels(blockLabelsPath(Run::open(blockRunFolder(run, block.id)))));
  }
  auto cloud = scene.openDensePoints();
  PointChunk points = readAllPoints(*cloud);
  JoinedLabels joined = joinBlockLabels(plan, labels, points.positions);
  points.classes = std::move(joined.classes);
  points.building_ids = std::move(joined.building_ids);
  points.confidences = std::move(joined.confidences);
  BlockJoinStatistics statistics;
  statistics.building_pieces = joined.statistics.pieces;
  statistics.buildings = joined.statistics.buildings;
  statistics.query.points = points.size();
  for (std::uint8_t c : points.classes) statistics.query.labelled += c != 0;
  statistics.query.off_surface = statistics.query.points - statistics.query.labelled;
  statistics.query.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Progress::message("join", std::to_string(plan.blocks.size()) + " blocks: " + std::to_string(joined.statistics.pieces) +
                                " building pieces joined into " + std::to_string(joined.statistics.buildings) +
                                " buildings (" + std::to_string(joined.statistics.matches) + " matches in the margins)");
  MemoryPointSource joined_points(std::move(points));
  const BuildingCleanupStatistics cleanup = writeLabelledCloud(scene, run, joined_points);
  recordQuery(run, statistics.query, cleanup, scene.inventory().dense_path.string(),
              {{"blocks", plan.blocks.size()},
               {"building_pieces", joined.statistics.pieces},
               {"joined_buildings", joined.statistics.buildings},
               {"margin_matches", joined.statistics.matches}});
  return statistics;
}

}  // namespace aerial_lift
