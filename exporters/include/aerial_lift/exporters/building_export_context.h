#pragma once
// What every building exporter receives: the inventory (local ENU), the georeference that places it,
// the output CRS, and the run's identity and optional evaluation figures.

#include <nlohmann/json.hpp>
#include <string>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/geo/crs.h"
#include "aerial_lift/geo/georeference.h"

namespace aerial_lift {

struct BuildingExportContext {
  const BuildingInventory& inventory;
  const Georeference& georeference;
  Crs crs;             // output CRS: a UTM zone or local ENU (GeoJSON is always EPSG:4326)
  std::string run_id;  // PostGIS rows, CityJSON metadata.identifier, the report's title
  nlohmann::json metrics = nlohmann::json::object();  // evaluation figures shown by the report
  std::string software;                                // "aerial_lift 0.1.0"
};

}  // namespace aerial_lift
