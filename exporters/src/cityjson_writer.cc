#include "aerial_lift/exporters/cityjson_writer.h"

#include <array>
#include <cmath>
#include <ctime>
#include <map>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/exporters/projected_building.h"

namespace aerial_lift {
namespace {

constexpr double kScale = 0.001;

// The shared, de-duplicated vertex list of the file, in integer units of the transform.
class VertexPool {
 public:
  explicit VertexPool(const Eigen::Vector3d& translate) : translate_(translate) {}

  std::size_t index(const Eigen::Vector3d& point) {
    const Eigen::Vector3d units = ((point - translate_) / kScale).array().round();
    const std::array<std::int64_t, 3> key = {static_cast<std::int64_t>(units.x()),
                                             static_cast<std::int64_t>(units.y()),
                                             static_cast<std::int64_t>(units.z())};
    const auto [at, inserted] = indices_.emplace(key, vertices_.size());
    if (inserted) vertices_.push_back(key);
    return at->second;
  }

  nlohmann::json json() const {
    nlohmann::json vertices = nlohmann::json::array();
    for (const auto& v : vertices_) vertices.push_back({v[0], v[1], v[2]});
    return vertices;
  }

 private:
  Eigen::Vector3d translate_;
  std::map<std::array<std::int64_t, 3>, std::size_t> indices_;
  std::vector<std::array<std::int64_t, 3>> vertices_;
};

const char* semanticName(SurfaceType type) {
  switch (type) {
    case SurfaceType::Ground: return "GroundSurface";
    case SurfaceType::Wall: return "WallSurface";
    case SurfaceType::Roof: return "RoofSurface";
  }
  return "WallSurface";
}

// A Solid of one outer shell, one triangle per surface; triangles that collapse when rounded to
// the millimetre are dropped.
nlohmann::json solidJson(const BuildingMesh& mesh, const char* lod, VertexPool& pool) {
  // Only the vertices the triangles use enter the pool.
  const std::size_t unset = static_cast<std::size_t>(-1);
  std::vector<std::size_t> pooled(mesh.vertices.size(), unset);
  const auto vertex = [&](std::uint32_t i) {
    if (pooled[i] == unset) pooled[i] = pool.index(mesh.vertices[i]);
    return pooled[i];
  };

  std::map<SurfaceType, std::size_t> surface_index;
  nlohmann::json surfaces = nlohmann::json::array();
  nlohmann::json shell = nlohmann::json::array();
  nlohmann::json values = nlohmann::json::array();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& triangle = mesh.triangles[t];
    const std::size_t a = vertex(triangle[0]), b = vertex(triangle[1]), c = vertex(triangle[2]);
    if (a == b || b == c || a == c) continue;
    shell.push_back(nlohmann::json::array({nlohmann::json::array({a, b, c})}));
    const auto [at, inserted] = surface_index.emplace(mesh.surfaces[t], surfaces.size());
    if (inserted) surfaces.push_back({{"type", semanticName(mesh.surfaces[t])}});
    values.push_back(at->second);
  }
  return {{"type", "Solid"},
          {"lod", lod},
          {"boundaries", nlohmann::json::array({shell})},
          {"semantics", {{"surfaces", surfaces}, {"values", nlohmann::json::array({values})}}}};
}

nlohmann::json extentJson(const Eigen::AlignedBox3d& box) {
  const auto round = [](double v) { return std::round(v / kScale) * kScale; };
  return {round(box.min().x()), round(box.min().y()), round(box.min().z()),
          round(box.max().x()), round(box.max().y()), round(box.max().z())};
}

std::string todayUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", &utc);
  return text;
}

nlohmann::json metadataJson(const BuildingExportContext& context, const Eigen::AlignedBox3d& bounds) {
  nlohmann::json metadata = {{"title", "Building inventory" + (context.run_id.empty()
                                                                   ? std::string()
                                                                   : " of run " + context.run_id)},
                             {"referenceDate", todayUtc()}};
  if (!context.run_id.empty()) metadata["identifier"] = context.run_id;
  if (context.crs.projected()) metadata["referenceSystem"] = context.crs.ogcUrl();
  if (!bounds.isEmpty()) metadata["geographicalExtent"] = extentJson(bounds);
  return metadata;
}

}  // namespace

void writeCityJson(const std::filesystem::path& path, const BuildingExportContext& context) {
  const std::vector<ProjectedBuilding> buildings = projectBuildings(context, path.string());
  const Eigen::AlignedBox3d bounds = projectedBounds(buildings);
  const Eigen::Vector3d translate =
      bounds.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(bounds.min().array().floor());

  VertexPool pool(translate);
  nlohmann::json city_objects = nlohmann::json::object();
  for (const ProjectedBuilding& building : buildings) {
    nlohmann::json geometry = nlohmann::json::array({solidJson(building.lod12, "1.2", pool)});
    if (building.lod22) geometry.push_back(solidJson(*building.lod22, "2.2", pool));
    Eigen::AlignedBox3d extent;
    for (const Eigen::Vector3d& v : building.lod12.vertices) extent.extend(v);
    if (building.lod22)
      for (const Eigen::Vector3d& v : building.lod22->vertices) extent.extend(v);
    city_objects["building_" + std::to_string(building.source->id)] = {
        {"type", "Building"},
        {"attributes", attributesJson(building.attributes)},
        {"geographicalExtent", extentJson(extent)},
        {"geometry", geometry}};
  }

  const nlohmann::json document = {
      {"type", "CityJSON"},
      {"version", "2.0"},
      {"transform", {{"scale", {kScale, kScale, kScale}}, {"translate", {translate.x(), translate.y(), translate.z()}}}},
      {"metadata", metadataJson(context, bounds)},
      {"CityObjects", city_objects},
      {"vertices", pool.json()}};
  writeTextFileAtomically(path, document.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace aerial_lift
