#include "aerial_lift/exporters/building_attributes.h"

#include <cmath>

namespace aerial_lift {
namespace {

// Rounded to a decimal step (0.001, 1e-9): dividing by the exact power of ten gives the double
// nearest the decimal, so that text formats print 11.825, not 11.825000000000001.
double roundTo(double value, double step) {
  const double scale = std::round(1.0 / step);
  return std::round(value * scale) / scale;
}

AttributeValue real(double value, double step) {
  if (!std::isfinite(value)) return std::monostate{};
  return roundTo(value, step);
}

AttributeValue text(const std::string& value) {
  if (value.empty()) return std::monostate{};
  return value;
}

}  // namespace

const std::vector<BuildingAttribute>& buildingAttributes() {
  static const std::vector<BuildingAttribute> attributes = {
      {"building_id", AttributeType::Integer, "building instance id"},
      {"footprint_id", AttributeType::Text, "id of the official footprint that gave the outline (none: outline from the points)"},
      {"ground_z", AttributeType::Real,
       "ground height, 5th percentile of the ground points within 4 m of the footprint (m, CRS vertical)"},
      {"roof_z_min", AttributeType::Real, "lowest roof point (m, CRS vertical)"},
      {"roof_z_50p", AttributeType::Real, "median roof height (m, CRS vertical)"},
      {"roof_z_70p", AttributeType::Real, "70th percentile of the roof heights (m, CRS vertical)"},
      {"roof_z_max", AttributeType::Real, "highest roof point (m, CRS vertical)"},
      {"height", AttributeType::Real, "roof_z_max - ground_z (m)"},
      {"height_70p", AttributeType::Real, "roof_z_70p - ground_z (m)"},
      {"footprint_area_m2", AttributeType::Real, "footprint area, true ground metres (m2)"},
      {"roof_area_m2", AttributeType::Real, "roof area along the slopes, true ground metres (m2)"},
      {"volume_m3", AttributeType::Real, "volume above ground_z, true ground metres (m3)"},
      {"n_points", AttributeType::Integer, "dense points labelled with the building"},
      {"point_density_per_m2", AttributeType::Real, "labelled points per m2 of footprint"},
      {"n_roof_planes", AttributeType::Integer, "roof planes found"},
      {"centroid_lat", AttributeType::Real, "WGS 84 latitude of the footprint centroid (degrees)"},
      {"centroid_lon", AttributeType::Real, "WGS 84 longitude of the footprint centroid (degrees)"},
      {"roof_type", AttributeType::Text, "flat, slanted or multiple"},
  };
  return attributes;
}

std::vector<AttributeValue> buildingAttributeValues(const Building& building,
                                                    const CrsTransform& transform,
                                                    const Eigen::Vector2d& centroid_enu) {
  constexpr double kMillimetre = 0.001, kNanodegree = 1e-9;
  const auto vertical = [&](double z) {
    if (!std::isfinite(z)) return AttributeValue{};
    return real(transform.fromEnu(Eigen::Vector3d(centroid_enu.x(), centroid_enu.y(), z)).z(),
                kMillimetre);
  };
  return {
      static_cast<std::int64_t>(building.id),
      text(building.footprint_id),
      vertical(building.ground_z),
      vertical(building.roof_z_min),
      vertical(building.roof_z_50p),
      vertical(building.roof_z_70p),
      vertical(building.roof_z_max),
      real(building.height, kMillimetre),
      real(building.height_70p, kMillimetre),
      real(building.footprint_area_m2, kMillimetre),
      real(building.roof_area_m2, kMillimetre),
      real(building.volume_m3, kMillimetre),
      static_cast<std::int64_t>(building.n_points),
      real(building.point_density_per_m2, kMillimetre),
      static_cast<std::int64_t>(building.roof_planes.size()),
      real(building.centroid.lat, kNanodegree),
      real(building.centroid.lon, kNanodegree),
      text(building.roof_type),
  };
}

nlohmann::json attributesJson(const std::vector<AttributeValue>& values) {
  nlohmann::json json = nlohmann::json::object();
  const auto& attributes = buildingAttributes();
  for (std::size_t i = 0; i < values.size() && i < attributes.size(); ++i) {
    std::visit(
        [&](const auto& value) {
          using T = std::decay_t<decltype(value)>;
          if constexpr (std::is_same_v<T, std::monostate>)
            json[attributes[i].name] = nullptr;
          else
            json[attributes[i].name] = value;
        },
        values[i]);
  }
  return json;
}

}  // namespace aerial_lift
