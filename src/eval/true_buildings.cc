#include "aerial_lift/eval/true_buildings.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"

namespace aerial_lift {

std::vector<TrueBuilding> readTrueBuildings(const std::filesystem::path& geojson, const Georeference& georeference) {
  const nlohmann::json collection = readJsonFile(geojson);
  std::vector<TrueBuilding> buildings;
  try {
    for (const auto& feature : collection.at("features")) {
      const auto& properties = feature.at("properties");
      TrueBuilding b;
      b.id = properties.at("building_id").get<std::uint32_t>();
      b.ground_z = properties.at("ground_z").get<double>();
      b.roof_z_max = properties.at("roof_z_max").get<double>();
      b.height = properties.at("height").get<double>();
      b.footprint_area_m2 = properties.at("footprint_area_m2").get<double>();
      b.volume_m3 = properties.at("volume_m3").get<double>();
      b.roof_type = properties.at("roof_type").get<std::string>();
      b.in_survey_area = properties.at("in_survey_area").get<bool>();
      Polygon polygon;
      bool outer = true;
      for (const auto& ring_json : feature.at("geometry").at("coordinates")) {
        Ring ring;
        for (const auto& position : ring_json) {
          const GeodeticPoint g{position.at(1).get<double>(), position.at(0).get<double>(), b.ground_z};
          ring.points.push_back(georeference.geodeticToEnu(g).head<2>());
        }
        if (ring.points.size() < 4) throw Error("building " + std::to_string(b.id) + " has a ring of under 4 positions");
        ring.points.pop_back();  // RFC 7946 rings repeat their first position
        (outer ? polygon.outer : polygon.holes.emplace_back()) = std::move(ring);
        outer = false;
      }
      orient(polygon);
      b.footprint = {polygon};
      buildings.push_back(std::move(b));
    }
  } catch (const nlohmann::json::exception& e) {
    throw fileError(geojson, std::string("malformed building: ") + e.what());
  } catch (const Error& e) {
    throw fileError(geojson, e.what());
  }
  return buildings;
}

}  // namespace aerial_lift
