#pragma once
// gt/buildings.geojson: the true buildings of a synthetic city as an RFC 7946 FeatureCollection —
// footprint Polygons in WGS 84 lon/lat (outer ring counter-clockwise, courtyards as clockwise
// holes) with building_id, ground_z, eave_z, roof_z_max, height, footprint_area_m2, roof_area_m2,
// volume_m3, roof_type and in_survey_area (ENU metres, heights above the origin's ellipsoid
// height).

#include <filesystem>

#include <nlohmann/json.hpp>

#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/synth/city.h"

namespace aerial_lift {

nlohmann::json buildingsGeoJson(const City& city, const Georeference& georeference);
void writeBuildingsGeoJson(const std::filesystem::path& path, const City& city, const Georeference& georeference);

}  // namespace aerial_lift
