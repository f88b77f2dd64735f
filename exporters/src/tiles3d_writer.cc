#include "aerial_lift/exporters/tiles3d_writer.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <GeographicLib/Geocentric.hpp>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/exporters/gltf_writer.h"
#include "aerial_lift/exporters/projected_building.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kBuildingsPerCell = 32;
constexpr int kMaxDepth = 8;
constexpr double kMinimumLod12Error = 0.1;  // metres

constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) { return degrees * kPi / 180.0; }

// The tile's region: [west, south, east, north, minimum height, maximum height].
struct Region {
  double west = INFINITY, south = INFINITY, east = -INFINITY, north = -INFINITY;
  double low = INFINITY, high = -INFINITY;

  void extend(const GeodeticPoint& p) {
    west = std::min(west, radians(p.lon)), east = std::max(east, radians(p.lon));
    south = std::min(south, radians(p.lat)), north = std::max(north, radians(p.lat));
    low = std::min(low, p.height), high = std::max(high, p.height);
  }
  void extend(const Region& r) {
    west = std::min(west, r.west), east = std::max(east, r.east), south = std::min(south, r.south);
    north = std::max(north, r.north), low = std::min(low, r.low), high = std::max(high, r.high);
  }
  nlohmann::json json() const { return {{"region", {west, south, east, north, low, high}}}; }
  static Region of(const nlohmann::json& region) {
    const auto at = [&](int k) { return region[k].get<double>(); };
    return {at(0), at(1), at(2), at(3), at(4), at(5)};
  }
};

// ENU at the georeference's origin -> ECEF, column-major as tileset.json wants it.
std::vector<double> enuToEcef(const GeodeticPoint& origin) {
  double x, y, z;
  GeographicLib::Geocentric::WGS84().Forward(origin.lat, origin.lon, origin.height, x, y, z);
  const double lat = radians(origin.lat), lon = radians(origin.lon);
  const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
  const Eigen::Vector3d north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat));
  const Eigen::Vector3d up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  return {east.x(), east.y(), east.z(), 0.0, north.x(), north.y(), north.z(), 0.0,
          up.x(),   up.y(),   up.z(),   0.0, x,         y,         z,         1.0};
}

const BuildingMesh& mostDetailed(const Building& building) { return building.lod22 ? *building.lod22 : building.lod12; }

class TilesetBuilder {
 public:
  TilesetBuilder(const BuildingExportContext& context, const std::vector<ProjectedBuilding>& buildings,
                 const fs::path& folder)
      : context_(context), buildings_(buildings), folder_(folder) {}

  // The tile of `members` (indices into buildings) in the ground-plan cell `cell`.
  nlohmann::json tile(std::vector<std::size_t> members, const Eigen::AlignedBox2d& cell, const std::string& name,
                      int depth) {
    if (members.size() <= kBuildingsPerCell || depth + 1 >= kMaxDepth) {
      summary_.depth = std::max(summary_.depth, depth + 2);  // the leaf and its detailed child
      return leaf(members, name);
    }
    const Eigen::Vector2d middle = cell.center();
    nlohmann::json children = nlohmann::json::array();
    Region region;
    double error = 0.0;
    for (int quadrant = 0; quadrant < 4; ++quadrant) {
      const Eigen::Vector2d low((quadrant & 1) ? middle.x() : cell.min().x(), (quadrant & 2) ? middle.y() : cell.min().y());
      const Eigen::Vector2d high((quadrant & 1) ? cell.max().x() : middle.x(), (quadrant & 2) ? cell.max().y() : middle.y());
      std::vector<std::size_t> inside;
      for (const std::size_t m : members) {
        const Eigen::Vector2d c = centroid(m);
        const bool right = c.x() >= middle.x(), top = c.y() >= middle.y();
        if (right == bool(quadrant & 1) && top == bool(quadrant & 2)) inside.push_back(m);
      }
      if (inside.empty()) continue;
      nlohmann::json child = tile(inside, Eigen::AlignedBox2d(low, high), name + std::to_string(quadrant), depth + 1);
      error = std::max(error, child["geometricError"].get<double>());
      region.extend(Region::of(child["boundingVolume"]["region"]));
      children.push_back(std::move(child));
    }
    for (const std::size_t m : members) error = std::max(error, buildings_[m].source->height);
    return {{"boundingVolume", region.json()}, {"geometricError", error}, {"refine", "REPLACE"}, {"children", children}};
  }

  const TilesetSummary& summary() const { return summary_; }

 private:
  Eigen::Vector2d centroid(std::size_t m) const { return aerial_lift::centroid(buildings_[m].source->footprint); }

  Region regionOf(const std::vector<std::size_t>& members) const {
    Region region;
    for (const std::size_t m : members)
      for (const BuildingMesh* mesh : {&buildings_[m].source->lod12, &mostDetailed(*buildings_[m].source)})
        for (const Eigen::Vector3d& v : mesh->vertices) region.extend(context_.georeference.enuToGeodetic(v));
    return region;
  }

  // The content glb of `members` with the LoD 1.2 solids or their most detailed meshes.
  std::string content(const std::vector<std::size_t>& members, bool detailed, const std::string& file) {
    std::vector<GltfBuilding> gltf;
    Eigen::AlignedBox3d bounds;
    for (const std::size_t m : members) {
      const Building& building = *buildings_[m].source;
      const BuildingMesh& mesh = detailed ? mostDetailed(building) : building.lod12;
      gltf.push_back({building.id, &mesh, buildings_[m].attributes});
      for (const Eigen::Vector3d& v : mesh.vertices) bounds.extend(v);
    }
    GltfPlacement placement;
    placement.origin = bounds.center().array().round();
    placement.translate_root = true;
    const nlohmann::json extras = {{"frame", "ENU of the tileset's root transform"}};
    writeTextFileAtomically(folder_ / "tiles" / file, buildingsGlb(gltf, placement, extras));
    ++summary_.tiles;
    return "tiles/" + file;
  }

  nlohmann::json leaf(const std::vector<std::size_t>& members, const std::string& name) {
    double lod12_error = kMinimumLod12Error;
    for (const std::size_t m : members) {
      const Building& building = *buildings_[m].source;
      lod12_error = std::max(lod12_error, building.roof_z_max - building.roof_z_70p);
    }
    const Region region = regionOf(members);
    nlohmann::json detailed = {{"boundingVolume", region.json()},
                               {"geometricError", 0.0},
                               {"content", {{"uri", content(members, true, name + "_detailed.glb")}}}};
    return {{"boundingVolume", region.json()},
            {"geometricError", lod12_error},
            {"refine", "REPLACE"},
            {"content", {{"uri", content(members, false, name + "_lod12.glb")}}},
            {"children", nlohmann::json::array({detailed})}};
  }

  const BuildingExportContext& context_;
  const std::vector<ProjectedBuilding>& buildings_;
  fs::path folder_;
  TilesetSummary summary_;
};

}  // namespace

TilesetSummary writeTileset(const fs::path& folder, const BuildingExportContext& context) {
  const std::vector<ProjectedBuilding> buildings = projectBuildings(context, folder.string());
  if (buildings.empty()) throw fileError(folder, "the inventory has no building to write as 3D Tiles");
  std::vector<std::size_t> members(buildings.size());
  Eigen::AlignedBox2d plan;
  for (std::size_t m = 0; m < buildings.size(); ++m) {
    members[m] = m;
    for (const Eigen::Vector3d& v : buildings[m].source->lod12.vertices) plan.extend(v.head<2>());
  }
  TilesetSummary summary;
  writeDirectoryAtomically(folder, [&](const fs::path& temporary) {
    fs::create_directories(temporary / "tiles");
    TilesetBuilder builder(context, buildings, temporary);
    nlohmann::json root = builder.tile(members, plan, "r", 0);
    root["transform"] = enuToEcef(context.georeference.origin());
    const std::string software = context.software.empty() ? "aerial_lift " AERIAL_LIFT_VERSION : context.software;
    const nlohmann::json tileset = {
        {"asset", {{"version", "1.1"}, {"generator", software}}},
        {"geometricError", root["geometricError"]},
        {"root", root},
    };
    writeTextFileAtomically(temporary / "tileset.json", tileset.dump(1));
    summary = builder.summary();
  });
  summary.buildings = buildings.size();
  return summary;
}

}  // namespace aerial_lift
