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
      {"rmse_lod12", AttributeType::Real, "RMS distance of the roof points to the LoD1.2 solid (m)"},
      {"rmse_lod22", AttributeType::Real, "RMS distance of the roof points to the LoD2.2 solid (m; none: no LoD2.2)"},
      {"validity_lod12", AttributeType::Text, "valid, or the first problem of the LoD1.2 solid (closed, manifold, oriented, not self-intersecting)"},
      {"validity_lod22", AttributeType::Text, "the same for the LoD2.2 solid (none: no LoD2.2)"},
      {"roof_nodata_fraction", AttributeType::Real, "share of the footprint without roof points (0-1)"},
      {"mean_confidence", AttributeType::Real, "mean confidence of its points' labels (0-1)"},
      {"n_photos", AttributeType::Integer, "photos that see at least half its roof (none: not a photo survey)"},
      {"walls_seen_fraction", AttributeType::Real, "share of its wall area seen in at least two photos (0-1; none: not a photo survey)"},
      {"in_survey_area", AttributeType::Integer, "1 inside the survey area, 0 outside (none: no survey area)"},
      {"quality", AttributeType::Text, "complete, partial or unreliable"},
      {"quality_notes", AttributeType::Text, "why it is not complete"},
  };
  return attributes;
}

std::vector<AttributeValue> buildingAttributeValues(const Building& building,
                                                    const CrsTransform& transform,
                                                    const Eigen::Vector2d& centroid_enu) {
  constexpr double kMillimetre = 0.001, kThousandth = 0.001, kNanodegree = 1e-9;
  const BuildingQuality& q = building.quality;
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
      real(q.rmse_lod12_m, kMillimetre),
      real(q.rmse_lod22_m, kMillimetre),
      text(q.lod12_validity),
      text(q.lod22_validity),
      real(q.roof_nodata_fraction, kThousandth),
      real(q.mean_confidence, kThousandth),
      q.photos ? AttributeValue{static_cast<std::int64_t>(*q.photos)} : AttributeValue{},
      q.walls_seen_fraction ? real(*q.walls_seen_fraction, kThousandth) : AttributeValue{},
      q.in_survey_area ? AttributeValue{static_cast<std::int64_t>(*q.in_survey_area ? 1 : 0)} : AttributeValue{},
      text(q.grade),
      text(q.notes),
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
