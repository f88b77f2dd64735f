#pragma once
// The web viewer of a run (`export --format viewer`, `aerial_lift view`): a static folder any web
// server can host, which works offline (three.js travels inside the executable, viewer_assets.h):
//   index.html, viewer.js, lib/…                 the page and three.js
//   data/manifest.json                           what the page loads (below)
//   data/tiles/<k>.bin                           the labelled points in ground-plan tiles
//   data/buildings.glb                           the building meshes (buildingsGlb), ENU - origin
//   data/inventory.json, data/footprints.json    the inventory rows and footprints by building id
//   data/ground.png                              the points seen from above: the base layer (top_view.h)
// Coordinates are the scene's ENU metres minus manifest.origin_enu (z up). A tile file holds its n
// points as arrays, one after the other: float32 x y z (12n), uint32 building id (4n), uint8 r g b
// (3n), uint8 class (n), uint8 raw class (n, when manifest.points.raw_classes), uint8 confidence
// (n). The points of a tile are in random order, so that its first k points are a uniform sample
// of it: the page draws a prefix of each tile, longer for the tiles nearer the camera, within its
// point budget (its level of detail).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/exporters/building_export_context.h"
#include "aerial_lift/pointcloud/point_source.h"
#include "aerial_lift/scene/class_table.h"

namespace aerial_lift {

// A photo of the survey, drawn as a small frustum.
struct ViewerCamera {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();             // ENU
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();       // ENU -> camera (x right, y down, z ahead)
  double fx = 1.0, fy = 1.0;
  int width = 1, height = 1;
};

struct ViewerInput {
  // Opens the labelled cloud (ENU); called once per pass over it.
  std::function<std::unique_ptr<PointSource>()> open_points;
  const BuildingExportContext* buildings = nullptr;  // required: inventory, georeference; attributes in its crs
  const ClassTable* classes = nullptr;               // required
  std::vector<ViewerCamera> cameras;
  // The class the raw 2-D labels give each point, in the cloud's order; empty when the run has none.
  std::vector<std::uint8_t> raw_classes;
  std::string title;
};

struct ViewerSummary {
  std::uint64_t points = 0;
  std::size_t tiles = 0;
  std::size_t buildings = 0;
};

// Points per tile the grid aims at, and the most tiles it makes (a cloud of over 40 M points gets
// larger tiles).
constexpr std::uint64_t kViewerPointsPerTile = 100000;
constexpr double kViewerMaxTiles = 400;

// The folder is replaced as a whole (writeDirectoryAtomically). Progress on stderr.
ViewerSummary writeViewer(const std::filesystem::path& folder, const ViewerInput& input);

}  // namespace aerial_lift
