#pragma once
// The ground truth of a synthetic scene's buildings, gt/buildings.geojson (RFC 7946, WGS 84), read
// back into the scene's ENU frame for comparison with an inventory.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {

struct TrueBuilding {
  std::uint32_t id = 0;
  MultiPolygon footprint;  // ENU metres, oriented
  double ground_z = 0.0, roof_z_max = 0.0, height = 0.0, footprint_area_m2 = 0.0, volume_m3 = 0.0;
  std::string roof_type;
  bool in_survey_area = false;  // seen well enough by the survey to be evaluated
};

// Error naming the file and the feature when a property or ring is missing or malformed.
std::vector<TrueBuilding> readTrueBuildings(const std::filesystem::path& geojson, const Georeference& georeference);

}  // namespace aerial_lift
