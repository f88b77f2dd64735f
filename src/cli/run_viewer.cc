#include "run_viewer.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/lift/labelled_points.h"
#include "aerial_lift/lift/raw_point_labels.h"
#include "aerial_lift/lift/run_frame.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/scene.h"
#include "run_inventory.h"

namespace aerial_lift::cli {
namespace fs = std::filesystem;
namespace {

std::vector<ViewerCamera> surveyCameras(const Scene& scene) {
  std::vector<ViewerCamera> cameras;
  for (const View& view : scene.views())
    cameras.push_back({view.name, view.center, view.rotation, view.camera->fx(), view.camera->fy(), view.width(),
                       view.height()});
  return cameras;
}

}  // namespace

ViewerSummary writeRunViewer(Run& run, const RunFrame& frame, const fs::path& folder, const Crs& crs) {
  const fs::path labelled = labelledPointsPath(run);
  if (!fs::exists(labelled)) throw fileError(labelled, "not found: run query first");
  const BuildingInventory inventory = runInventory(run, frame);
  const BuildingExportContext context{inventory, frame.georeference, crs, run.name(), nlohmann::json::object(), ""};
  ViewerInput input;
  input.open_points = [labelled] { return std::make_unique<PlyReader>(labelled); };
  input.buildings = &context;
  input.classes = &frame.classes;
  input.title = run.name();
  if (run.hasScene()) {
    const Scene scene = Scene::open(run.sceneFolder(), {false});
    input.cameras = surveyCameras(scene);
    if (scene.inventory().semantic_labels > 0) {
      PlyReader points(labelled);
      input.raw_classes = rawPointLabels(scene, points);
    }
  }
  return writeViewer(folder, input);
}

}  // namespace aerial_lift::cli
