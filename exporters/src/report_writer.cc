#include "aerial_lift/exporters/report_writer.h"

#include <cmath>
#include <ctime>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/exporters/projected_building.h"
#include "report_page.h"

namespace aerial_lift {
namespace {

const char* columnType(AttributeType type) {
  switch (type) {
    case AttributeType::Integer: return "integer";
    case AttributeType::Real: return "real";
    case AttributeType::Text: return "text";
  }
  return "text";
}

std::string nowUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

// Rings in CRS metres relative to `origin`, to the centimetre (the map needs no more).
nlohmann::json ringJson(const std::vector<Eigen::Vector3d>& ring, const Eigen::Vector2d& origin) {
  nlohmann::json points = nlohmann::json::array();
  for (const Eigen::Vector3d& p : ring)
    points.push_back({std::round((p.x() - origin.x()) * 100.0) / 100.0,
                      std::round((p.y() - origin.y()) * 100.0) / 100.0});
  return points;
}

// The JSON text with '<', '>' and '&' as \u escapes, safe inside a <script> element.
std::string scriptSafe(const std::string& json) {
  std::string safe;
  safe.reserve(json.size());
  for (char c : json) {
    if (c == '<')
      safe += "\\u003c";
    else if (c == '>')
      safe += "\\u003e";
    else if (c == '&')
      safe += "\\u0026";
    else
      safe += c;
  }
  return safe;
}

nlohmann::json skippedFootprints(const BuildingInventory& inventory) {
  nlohmann::json skipped = nlohmann::json::array();
  for (const SkippedFootprint& s : inventory.skipped)
    skipped.push_back({{"footprint_id", s.footprint_id}, {"points", s.points}, {"reason", s.reason}});
  return skipped;
}

// The survey area in the output CRS relative to `origin` (its outline only: the map draws it).
nlohmann::json surveyJson(const BuildingExportContext& context, const Eigen::Vector2d& origin) {
  const SurveyEdge& survey = context.inventory.survey;
  const CrsTransform transform(context.georeference, context.crs);
  const auto projected = [&](const Ring& ring) {
    std::vector<Eigen::Vector3d> points;
    for (const Eigen::Vector2d& p : ring.points) points.emplace_back(p.x(), p.y(), 0.0);
    transform.fromEnu(points);
    return ringJson(points, origin);
  };
  nlohmann::json area = nlohmann::json::array();
  for (const Polygon& part : survey.area) {
    nlohmann::json rings = nlohmann::json::array({projected(part.outer)});
    for (const Ring& hole : part.holes) rings.push_back(projected(hole));
    area.push_back(rings);
  }
  return {{"area", area}, {"source", survey.source}, {"within", survey.within}, {"left_out", survey.left_out}};
}

}  // namespace

void writeReport(const std::filesystem::path& path, const BuildingExportContext& context) {
  const std::vector<ProjectedBuilding> buildings = projectBuildings(context, path.string());
  const Eigen::AlignedBox3d bounds = projectedBounds(buildings);
  const Eigen::Vector2d origin =
      bounds.isEmpty() ? Eigen::Vector2d::Zero() : Eigen::Vector2d(bounds.min().head<2>().array().floor());

  nlohmann::json columns = nlohmann::json::array();
  for (const BuildingAttribute& attribute : buildingAttributes())
    columns.push_back({{"name", attribute.name},
                       {"type", columnType(attribute.type)},
                       {"description", attribute.description}});
  nlohmann::json features = nlohmann::json::array();
  for (const ProjectedBuilding& building : buildings) {
    nlohmann::json footprint = nlohmann::json::array();
    for (const ProjectedPolygon& part : building.footprint) {
      nlohmann::json rings = nlohmann::json::array({ringJson(part.outer, origin)});
      for (const auto& hole : part.holes) rings.push_back(ringJson(hole, origin));
      footprint.push_back(rings);
    }
    const std::string mesh = "meshes/building_" + std::to_string(building.source->id) + ".obj";
    features.push_back({{"attributes", attributesJson(building.attributes)},
                        {"lod22", building.lod22.has_value()},
                        {"footprint", footprint},
                        {"mesh", std::filesystem::exists(path.parent_path() / mesh) ? nlohmann::json(mesh) : nlohmann::json()}});
  }
  const nlohmann::json data = {
      {"run_id", context.run_id},
      {"software", context.software},
      {"generated", nowUtc()},
      {"crs", {{"code", context.crs.code()}, {"name", context.crs.name}}},
      {"origin", {origin.x(), origin.y()}},
      {"columns", columns},
      {"buildings", features},
      {"skipped_footprints", skippedFootprints(context.inventory)},
      {"survey", surveyJson(context, origin)},
      {"metrics", context.metrics.is_object() ? context.metrics : nlohmann::json::object()}};
  const std::string title =
      "Building inventory" + (context.run_id.empty() ? std::string() : " \u2014 " + context.run_id);
  writeTextFileAtomically(
      path, reportPage(title, scriptSafe(data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))));
}

}  // namespace aerial_lift
