#pragma once
// The analytics measured against a synthetic city's ground truth (gt/): the dense points with
// their true classes and building ids, the true buildings of gt/buildings.geojson in ENU, and the
// agreement figures of an inventory with them.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/eval/true_buildings.h"
#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift::testing {

// dense.ply through Scene (ENU, with normals) with the labels of gt/points.ply (same order).
PointChunk truthLabelledPoints(const std::filesystem::path& scene);

// gt/buildings.geojson of the scene (readTrueBuildings).
std::vector<TrueBuilding> truthBuildings(const std::filesystem::path& scene, const Georeference& georeference);

struct CityFigures {
  std::size_t compared = 0;  // true buildings in the survey area
  std::size_t found = 0;     // of which the inventory holds
  double median_iou = 0.0;   // missing buildings count as IoU 0
  double median_height_error = 0.0;  // |height - true height| of the found ones
  double median_volume_error = 0.0;  // relative
  double roof_type_agreement = 0.0;  // share of the found ones
  double lod22_share = 0.0;          // share of the found ones with an LoD2.2 mesh
};

CityFigures compareWithTruth(const BuildingInventory& inventory, const std::vector<TrueBuilding>& truth);
std::string describe(const CityFigures& figures);

}  // namespace aerial_lift::testing
