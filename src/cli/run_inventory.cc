#include "run_inventory.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "aerial_lift/analytics/inventory_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/run_footprints.h"
#include "aerial_lift/lift/run_frame.h"

namespace aerial_lift::cli {
namespace fs = std::filesystem;

BuildingInventory analyseRun(Run& run, const RunFrame& frame, const BuildingAnalysisOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PointChunk points = readLabelledPoints(labelledPointsPath(run));
  nlohmann::json record = {{"status", "done"}, {"min_points", options.min_points},
                           {"min_footprint_points", options.min_footprint_points}};
  GivenFootprints given;
  if (const auto footprints = recordedFootprints(run)) {
    AppliedFootprints applied = applyFootprints(*footprints, runCoverage(run), frame, points);
    writeLabelledPoints(labelledPointsPath(run), points);
    given = std::move(applied.given);
    record["footprints"] = {{"source", footprints->source},
                            {"id_field", footprints->id_field},
                            {"layer", applied.read.layer},
                            {"crs", applied.read.crs},
                            {"read", applied.read.footprints.size()},
                            {"without_polygon", applied.read.without_polygon},
                            {"without_id", applied.read.without_id},
                            {"invalid", applied.read.invalid},
                            {"over_the_data", given.size()},
                            {"cut_by_the_edge", applied.clipped},
                            {"building_points_in_none", applied.assignment.outside}};
  }
  BuildingInventory inventory = analyseBuildings(points, frame.classes, frame.georeference, options, given);
  fs::create_directories(run.inventoryPath().parent_path());
  writeInventory(run.inventoryPath(), inventory);
  std::size_t with_lod22 = 0;
  for (const Building& b : inventory.buildings) with_lod22 += b.lod22 ? 1 : 0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Progress::message("analyse", std::to_string(inventory.buildings.size()) + " buildings (" +
                                   std::to_string(with_lod22) + " with LoD2.2 roofs) in " +
                                   std::to_string(seconds) + " s");
  if (!inventory.skipped.empty()) {
    constexpr std::size_t kShown = 5;  // the whole list is in the inventory and the report
    std::string list;
    for (std::size_t k = 0; k < std::min(kShown, inventory.skipped.size()); ++k)
      list += (k ? "; " : "") + inventory.skipped[k].footprint_id + " (" + inventory.skipped[k].reason + ")";
    if (inventory.skipped.size() > kShown) list += "; and " + std::to_string(inventory.skipped.size() - kShown) + " more";
    Progress::message("analyse", std::to_string(inventory.skipped.size()) + " footprints gave no building: " + list);
  }
  record["buildings"] = inventory.buildings.size();
  record["lod22"] = with_lod22;
  record["skipped_footprints"] = inventory.skipped.size();
  record["seconds"] = seconds;
  run.stage("analyse") = record;
  run.save();
  return inventory;
}

BuildingInventory runInventory(Run& run, const RunFrame& frame) {
  const fs::path inventory = run.inventoryPath();
  const fs::path points = labelledPointsPath(run);
  const bool fresh = fs::exists(inventory) && run.stageDone("analyse") && isCurrentInventory(inventory) &&
                     (!fs::exists(points) || fs::last_write_time(points) <= fs::last_write_time(inventory));
  return fresh ? readInventory(inventory) : analyseRun(run, frame);
}

}  // namespace aerial_lift::cli
