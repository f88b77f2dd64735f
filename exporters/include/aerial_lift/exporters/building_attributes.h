#pragma once
// The per-building attributes every building format carries, with 3DBAG-like names (DESIGN.md §5),
// and their values for one building with the heights in the output CRS's vertical.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/geo/crs_transform.h"

namespace aerial_lift {

enum class AttributeType { Integer, Real, Text };

struct BuildingAttribute {
  std::string name;
  AttributeType type;
  std::string description;  // with the unit
};

// building_id, ground_z, roof_z_min, roof_z_50p, roof_z_70p, roof_z_max, height, height_70p,
// footprint_area_m2, roof_area_m2, volume_m3, n_points, point_density_per_m2, n_roof_planes,
// centroid_lat, centroid_lon, roof_type, then the quality figures (building.h BuildingQuality):
// rmse_lod12, rmse_lod22, validity_lod12, validity_lod22, roof_nodata_fraction, mean_confidence,
// n_photos, walls_seen_fraction, in_survey_area, quality, quality_notes; in this order.
const std::vector<BuildingAttribute>& buildingAttributes();

// std::monostate: no value (a figure that is NaN or infinite, an empty text).
using AttributeValue = std::variant<std::monostate, std::int64_t, double, std::string>;

// The values in the order of buildingAttributes(). ground_z and roof_z_* become heights of the
// output CRS (ellipsoidal for UTM) at the footprint centroid `centroid_enu`; height, height_70p,
// areas and volume stay true ground metres. Lengths rounded to the millimetre.
std::vector<AttributeValue> buildingAttributeValues(const Building& building,
                                                    const CrsTransform& transform,
                                                    const Eigen::Vector2d& centroid_enu);

// {name: value}; no value is null.
nlohmann::json attributesJson(const std::vector<AttributeValue>& values);

}  // namespace aerial_lift
