#include "run_inventory.h"

#include <chrono>
#include <filesystem>

#include "aerial_lift/analytics/inventory_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift::cli {
namespace fs = std::filesystem;

BuildingInventory analyseRun(Run& run, const Scene& scene, const BuildingAnalysisOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const PointChunk points = readLabelledPoints(labelledPointsPath(run));
  BuildingInventory inventory = analyseBuildings(points, scene.classes(), scene.georeference(), options);
  fs::create_directories(run.inventoryPath().parent_path());
  writeInventory(run.inventoryPath(), inventory);
  std::size_t with_lod22 = 0;
  for (const Building& b : inventory.buildings) with_lod22 += b.lod22 ? 1 : 0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Progress::message("analyse", std::to_string(inventory.buildings.size()) + " buildings (" +
                                   std::to_string(with_lod22) + " with LoD2.2 roofs) in " +
                                   std::to_string(seconds) + " s");
  run.stage("analyse") = {{"status", "done"},
                          {"buildings", inventory.buildings.size()},
                          {"lod22", with_lod22},
                          {"min_points", options.min_points},
                          {"seconds", seconds}};
  run.save();
  return inventory;
}

BuildingInventory runInventory(Run& run, const Scene& scene) {
  const fs::path inventory = run.inventoryPath();
  const fs::path points = labelledPointsPath(run);
  const bool fresh = fs::exists(inventory) && run.stageDone("analyse") &&
                     (!fs::exists(points) || fs::last_write_time(points) <= fs::last_write_time(inventory));
  return fresh ? readInventory(inventory) : analyseRun(run, scene);
}

}  // namespace aerial_lift::cli
