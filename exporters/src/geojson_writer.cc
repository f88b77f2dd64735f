#include "aerial_lift/exporters/geojson_writer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/exporters/projected_building.h"
#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {
namespace {

constexpr double kDegreeStep = 1e-8;

double roundDegrees(double value) { return std::round(value / kDegreeStep) * kDegreeStep; }

// A closed ring of [lon, lat] positions with the requested orientation.
// z: the ENU height the footprint lies at (ground_z).
nlohmann::json ringJson(const Ring& ring, double z, bool counter_clockwise,
                        const Georeference& georeference, Eigen::AlignedBox2d& bounds) {
  Ring geographic;
  for (const Eigen::Vector2d& p : ring.points) {
    const GeodeticPoint g = georeference.enuToGeodetic(Eigen::Vector3d(p.x(), p.y(), z));
    geographic.points.emplace_back(roundDegrees(g.lon), roundDegrees(g.lat));
    bounds.extend(geographic.points.back());
  }
  if ((signedArea(geographic) > 0.0) != counter_clockwise)
    std::reverse(geographic.points.begin(), geographic.points.end());
  nlohmann::json positions = nlohmann::json::array();
  for (const Eigen::Vector2d& p : geographic.points) positions.push_back({p.x(), p.y()});
  positions.push_back(positions.front());
  return positions;
}

nlohmann::json geometryJson(const Building& building, const Georeference& georeference,
                            Eigen::AlignedBox2d& bounds) {
  const double z = building.ground_z;
  nlohmann::json polygons = nlohmann::json::array();
  for (const Polygon& polygon : building.footprint) {
    nlohmann::json rings =
        nlohmann::json::array({ringJson(polygon.outer, z, true, georeference, bounds)});
    for (const Ring& hole : polygon.holes)
      rings.push_back(ringJson(hole, z, false, georeference, bounds));
    polygons.push_back(rings);
  }
  if (polygons.size() == 1) return {{"type", "Polygon"}, {"coordinates", polygons.front()}};
  return {{"type", "MultiPolygon"}, {"coordinates", polygons}};
}

}  // namespace

void writeGeoJson(const std::filesystem::path& path, const BuildingExportContext& context) {
  const std::vector<ProjectedBuilding> buildings = projectBuildings(context, path.string());
  Eigen::AlignedBox2d bounds;
  nlohmann::json features = nlohmann::json::array();
  for (const ProjectedBuilding& building : buildings) {
    features.push_back(
        {{"type", "Feature"},
         {"id", building.source->id},
         {"geometry", geometryJson(*building.source, context.georeference, bounds)},
         {"properties", attributesJson(building.attributes)}});
  }
  nlohmann::json collection = {{"type", "FeatureCollection"}, {"name", "buildings"}};
  if (!bounds.isEmpty())
    collection["bbox"] = {bounds.min().x(), bounds.min().y(), bounds.max().x(), bounds.max().y()};
  collection["features"] = features;
  writeTextFileAtomically(path, collection.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace aerial_lift
