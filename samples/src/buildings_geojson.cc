#include "aerial_lift/synth/buildings_geojson.h"

#include <cmath>

#include "aerial_lift/core/atomic_file.h"

namespace aerial_lift {
namespace {

double rounded(double value, double step) { return std::round(value / step) * step; }

}  // namespace

nlohmann::json buildingsGeoJson(const City& city, const Georeference& georeference) {
  using nlohmann::json;
  json features = json::array();
  for (const CityBuilding& b : city.buildings) {
    json rings = json::array();
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    const auto footprint = b.footprintRings();
    for (const auto& ring : footprint) {
      json coordinates = json::array();
      for (std::size_t k = 0; k <= ring.size(); ++k) {
        const Eigen::Vector2d& v = ring[k % ring.size()];
        const GeodeticPoint g = georeference.enuToGeodetic({v.x(), v.y(), b.ground_z});
        coordinates.push_back({rounded(g.lon, 1e-9), rounded(g.lat, 1e-9)});
      }
      rings.push_back(coordinates);
    }
    for (const auto& v : footprint.front()) centroid += v;
    centroid /= static_cast<double>(footprint.front().size());
    const bool in_survey = (centroid.array() >= city.survey_min.array()).all() &&
                           (centroid.array() <= city.survey_max.array()).all();
    features.push_back({{"type", "Feature"},
                        {"id", b.id},
                        {"geometry", {{"type", "Polygon"}, {"coordinates", rings}}},
                        {"properties",
                         {{"building_id", b.id},
                          {"ground_z", rounded(b.ground_z, 1e-4)},
                          {"eave_z", rounded(b.eaveZ(), 1e-4)},
                          {"roof_z_max", rounded(b.roofZMax(), 1e-4)},
                          {"height", rounded(b.roofZMax() - b.ground_z, 1e-4)},
                          {"footprint_area_m2", rounded(b.footprintArea(), 1e-3)},
                          {"roof_area_m2", rounded(b.roofArea(), 1e-3)},
                          {"volume_m3", rounded(b.volume(), 1e-2)},
                          {"roof_type", b.roofType()},
                          {"in_survey_area", in_survey}}}});
  }
  return {{"type", "FeatureCollection"}, {"features", features}};
}

void writeBuildingsGeoJson(const std::filesystem::path& path, const City& city, const Georeference& georeference) {
  writeTextFileAtomically(path, buildingsGeoJson(city, georeference).dump(1) + "\n");
}

}  // namespace aerial_lift
